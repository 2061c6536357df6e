// SPDX-License-Identifier: BSD-3-Clause
#include "core/find_non_manifold_vertices.hpp"

#include <gtest/gtest.h>

#include "core/validate_mesh.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"

namespace hxs {
namespace {

std::vector<int64_t> values(const std::vector<VertexId>& ids) {
  std::vector<int64_t> out;
  for (VertexId v : ids) out.push_back(v.value());
  return out;
}

// Two unit cubes touching at one vertex (vertex 6 of the first is vertex 0 of the second):
// edges and quads are manifold, the vertex is two half-balls.
HexMesh cubes_touching_at_a_vertex() {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 1, 1, 2, 2, 1, 1, 2, 1, 1, 1, 2, 2, 1, 2, 2, 2, 2, 1, 2, 2};
  std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7, 6, 8, 9, 10, 11, 12, 13, 14};
  return HexMesh(std::move(xyz), std::move(hexes));
}

// Two unit cubes sharing only an edge (vertices 2 and 6 of the first): the edge's fan is not
// one half-disc, and both end points are two half-balls glued along a segment.
HexMesh cubes_sharing_an_edge() {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 1, 0, 2, 2, 0, 1, 2, 0, 2, 1, 1, 2, 2, 1, 1, 2, 1};
  std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7, 2, 8, 9, 10, 6, 11, 12, 13};
  return HexMesh(std::move(xyz), std::move(hexes));
}

TEST(FindNonManifoldVertices, GridsAndStructuredFixturesHaveNone) {
  for (const HexMesh& mesh : {fixtures::unit_cube(), fixtures::grid(3, 2, 2), fixtures::pillowed_grid(2),
                              fixtures::star_prism(5, 2, 2), fixtures::square_torus(4, 3, false)}) {
    const VertexEdges ve(mesh.topology());
    EXPECT_TRUE(find_non_manifold_vertices(mesh, ve).empty());
  }
}

TEST(FindNonManifoldVertices, FindsTheVertexWhereTwoCubesTouch) {
  const HexMesh mesh = cubes_touching_at_a_vertex();
  EXPECT_EQ(values(find_non_manifold_vertices(mesh, VertexEdges(mesh.topology()))), std::vector<int64_t>{6});
}

TEST(FindNonManifoldVertices, FindsBothEndsOfAnEdgeTwoCubesShare) {
  const HexMesh mesh = cubes_sharing_an_edge();
  EXPECT_EQ(values(find_non_manifold_vertices(mesh, VertexEdges(mesh.topology()))), (std::vector<int64_t>{2, 6}));
}

TEST(FindNonManifoldVertices, IsWhatValidationReports) {
  // One definition: validation lists exactly these vertices.
  for (const HexMesh& mesh : {cubes_touching_at_a_vertex(), cubes_sharing_an_edge(), fixtures::grid(2, 2, 2)}) {
    EXPECT_EQ(values(validate_mesh(mesh).non_manifold_vertices),
              values(find_non_manifold_vertices(mesh, VertexEdges(mesh.topology()))));
  }
}

}  // namespace
}  // namespace hxs
