// SPDX-License-Identifier: BSD-3-Clause
// Checks every structure must satisfy, whatever the mesh: shared by the fixture and the
// real-mesh tests.
#pragma once
#include <gtest/gtest.h>

#include <set>

#include "core/hex_mesh.hpp"
#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "structure/structure.hpp"

namespace hxs::testing {

inline void expect_structure_invariants(const HexMesh& mesh, const Structure& s) {
  const BaseComplex& bc = s.base_complex;
  const HexTopology& t = mesh.topology();
  // Each base-complex edge in exactly one sheet's SEm, each patch in exactly one chord's CPm.
  std::vector<int> edge_hits(static_cast<size_t>(bc.num_edges()), 0), patch_hits(static_cast<size_t>(bc.num_patches()), 0);
  for (size_t i = 0; i < s.sheets.sheets.size(); ++i)
    for (int32_t b : s.sheets.sheets[i].middle) {
      ++edge_hits[b];
      EXPECT_EQ(s.sheets.edge_sheet[b], static_cast<int32_t>(i));
    }
  for (size_t i = 0; i < s.chords.chords.size(); ++i)
    for (int32_t p : s.chords.chords[i].middle) {
      ++patch_hits[p];
      EXPECT_EQ(s.chords.patch_chord[p], static_cast<int32_t>(i));
    }
  for (int h : edge_hits) EXPECT_EQ(h, 1);
  for (int h : patch_hits) EXPECT_EQ(h, 1);
  // Every hex in exactly one component; components partition the hexes.
  int64_t total = 0;
  for (int64_t c = 0; c < bc.num_components(); ++c) total += static_cast<int64_t>(bc.component_hex_list(ComponentId(c)).size());
  EXPECT_EQ(total, mesh.num_hexes());
  // Edge chains are connected mesh-edge paths between their nodes.
  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    const auto vs = bc.edge_vertices(BaseEdgeId(b));
    const auto es = bc.edge_mesh_edges(BaseEdgeId(b));
    ASSERT_EQ(vs.size(), es.size() + 1);
    EXPECT_EQ(vs[0], bc.vertex(bc.nodes(BaseEdgeId(b))[0]));
    EXPECT_EQ(vs[vs.size() - 1], bc.vertex(bc.nodes(BaseEdgeId(b))[1]));
    for (size_t j = 0; j < es.size(); ++j) {
      const auto ends = t.edge_vertices(es[j]);
      EXPECT_TRUE((ends[0] == vs[j] && ends[1] == vs[j + 1]) || (ends[1] == vs[j] && ends[0] == vs[j + 1]));
    }
  }
  // Non-degenerate components: structured blocks whose corners, edges and sides fit.
  for (int64_t c = 0; c < bc.num_components(); ++c) {
    const ComponentId id(c);
    if (bc.is_degenerate(id)) continue;
    const auto dims = bc.component_dims[c];
    const auto hexes = bc.component_hex_list(id);
    EXPECT_EQ(int64_t(dims[0]) * dims[1] * dims[2], static_cast<int64_t>(hexes.size()));
    std::set<uint64_t> seen;
    for (HexId h : hexes) {
      const auto ijk = bc.ijk(h);
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(ijk[a], 0);
        EXPECT_LT(ijk[a], dims[a]);
      }
      EXPECT_TRUE(seen.insert(bc.hex_ijk[h.value()]).second);
    }
    for (int e = 0; e < 12; ++e) {
      const BaseEdgeId b(bc.component_edges[c][e]);
      const auto ends = bc.nodes(b);
      const int32_t c0 = bc.component_corners[c][hex_ref::kEdgeCorners[e][0]];
      const int32_t c1 = bc.component_corners[c][hex_ref::kEdgeCorners[e][1]];
      EXPECT_TRUE((ends[0].value() == c0 && ends[1].value() == c1) || (ends[0].value() == c1 && ends[1].value() == c0))
          << "component " << c << " block edge " << e;
    }
    for (int f = 0; f < 6; ++f) {
      const PatchId p(bc.component_sides[c][f]);
      const auto cs = bc.components(p);
      EXPECT_TRUE(cs[0] == id || cs[1] == id);
    }
  }
  // Patches: proper ones have 4 edges in a cycle through their 4 nodes.
  for (int64_t p = 0; p < bc.num_patches(); ++p) {
    if (bc.patch_degenerate[p]) continue;
    const auto es = bc.patch_edge_list(PatchId(p));
    ASSERT_EQ(es.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      const auto ends = bc.nodes(es[k]);
      const int32_t a = bc.patch_nodes[4 * p + k], b = bc.patch_nodes[4 * p + (k + 1) % 4];
      EXPECT_TRUE((ends[0].value() == a && ends[1].value() == b) || (ends[0].value() == b && ends[1].value() == a));
    }
  }
}

}  // namespace hxs::testing
