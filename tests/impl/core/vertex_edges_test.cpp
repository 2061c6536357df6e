// SPDX-License-Identifier: BSD-3-Clause
#include "core/vertex_edges.hpp"

#include <gtest/gtest.h>

#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"

namespace hxs {
namespace {

TEST(VertexEdges, SortedByOtherEndAndComplete) {
  const HexMesh mesh = fixtures::star_prism(3, 2, 2);
  const HexTopology& t = mesh.topology();
  const VertexEdges ve(t);
  int64_t total = 0;
  for (int64_t v = 0; v < t.num_vertices(); ++v) {
    const VertexId id(v);
    int64_t previous = -1;
    for (EdgeId e : ve.edges(id)) {
      const VertexId w = ve.other(e, id);
      EXPECT_GT(w.value(), previous);
      previous = w.value();
      EXPECT_EQ(ve.edge_between(id, w), e);
      EXPECT_EQ(ve.edge_between(w, id), e);
    }
    total += ve.degree(id);
  }
  EXPECT_EQ(total, 2 * t.num_edges());
  EXPECT_FALSE(ve.edge_between(VertexId(0), VertexId(0)).valid());
  // A grid's interior vertex has 6 edges, a corner 3.
  const HexMesh grid = fixtures::grid(2, 2, 2);
  const VertexEdges gve(grid.topology());
  EXPECT_EQ(gve.degree(VertexId(13)), 6);
  EXPECT_EQ(gve.degree(VertexId(0)), 3);
}

}  // namespace
}  // namespace hxs
