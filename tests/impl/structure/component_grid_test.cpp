// SPDX-License-Identifier: BSD-3-Clause
#include "structure/component_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/hex_reference.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

TEST(ComponentGrid, WrappingComponentIsDegenerate) {
  const HexMesh mesh = fixtures::torus_shell(6, 8, 2);
  const Structure s = extract_structure(mesh);
  const BaseComplex& bc = s.base_complex;
  EXPECT_EQ(s.singularity.num_edges(), 0);
  EXPECT_EQ(bc.num_nodes(), 0);
  EXPECT_EQ(bc.num_edges(), 0);
  EXPECT_EQ(bc.num_patches(), 0);
  ASSERT_EQ(bc.num_components(), 1);
  EXPECT_TRUE(bc.is_degenerate(ComponentId(0)));
  ASSERT_EQ(bc.problems.size(), 1u);
  EXPECT_NE(bc.problems[0].find("component 0 (96 hexes) is not a topological cube"), std::string::npos) << bc.problems[0];
  EXPECT_EQ(bc.component_dims[0], (std::array<int32_t, 3>{0, 0, 0}));
  for (int32_t c : bc.component_corners[0]) EXPECT_EQ(c, -1);
  for (uint64_t ijk : bc.hex_ijk) EXPECT_EQ(ijk, 0u);
  EXPECT_TRUE(s.sheets.sheets.empty());
  EXPECT_TRUE(s.chords.chords.empty());
}

// Every hex's position is consistent with its face neighbours: neighbours across a quad
// differ by one step along exactly one axis, and the block's corners are the hexes' corners.
TEST(ComponentGrid, NeighboursAreOneStepApart) {
  for (const HexMesh& mesh : {fixtures::star_prism(5, 3, 2), fixtures::pillowed_grid(2), fixtures::star_torus(2, 12)}) {
    const Structure s = extract_structure(mesh);
    const BaseComplex& bc = s.base_complex;
    const HexTopology& t = mesh.topology();
    for (int64_t q = 0; q < t.num_quads(); ++q) {
      const HexId a = t.quad_hex(QuadId(q), 0), b = t.quad_hex(QuadId(q), 1);
      if (!b.valid() || bc.component(a) != bc.component(b)) continue;
      const auto pa = bc.ijk(a), pb = bc.ijk(b);
      int diff = 0;
      for (int k = 0; k < 3; ++k) diff += std::abs(pa[k] - pb[k]);
      EXPECT_EQ(diff, 1) << "quad " << q;
    }
    // The block corner (u,v,w) is a corner of the hex at block position (u(ni-1), v(nj-1), w(nk-1)).
    for (int64_t c = 0; c < bc.num_components(); ++c) {
      const auto dims = bc.component_dims[c];
      for (int corner = 0; corner < 8; ++corner) {
        const auto& uvw = hex_ref::kCornerUvw[corner];
        const std::array<int32_t, 3> want = {uvw[0] * (dims[0] - 1), uvw[1] * (dims[1] - 1), uvw[2] * (dims[2] - 1)};
        bool found = false;
        for (HexId h : bc.component_hex_list(ComponentId(c))) {
          if (bc.ijk(h) != want) continue;
          const VertexId v = bc.vertex(BaseNodeId(bc.component_corners[c][corner]));
          for (int k = 0; k < 8; ++k) found |= mesh.hex_vertex(h, k) == v;
        }
        EXPECT_TRUE(found) << "component " << c << " corner " << corner;
      }
    }
  }
}

// Positive hexes give positively oriented blocks: the corner frame (0→1, 0→3, 0→4) of every
// block of a right-handed grid is right-handed.
TEST(ComponentGrid, BlockFrameFollowsTheFirstHex) {
  const HexMesh mesh = fixtures::grid(4, 2, 3);
  const Structure s = extract_structure(mesh);
  const auto& corners = s.base_complex.component_corners[0];
  auto p = [&](int c) { return mesh.point(s.base_complex.vertex(BaseNodeId(corners[c]))); };
  EXPECT_EQ(p(1)[0] - p(0)[0], 4);
  EXPECT_EQ(p(3)[1] - p(0)[1], 2);
  EXPECT_EQ(p(4)[2] - p(0)[2], 3);
}

}  // namespace
}  // namespace hxs
