// SPDX-License-Identifier: BSD-3-Clause
// Chords checked against their definition (§6.1.2) read another way: from a patch, step to the
// patch of the same component that shares no node with it (the opposite one), on both sides.
#include "structure/base_complex_chords.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/io/mesh_io.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

std::vector<int32_t> sorted(std::set<int32_t> s) { return {s.begin(), s.end()}; }

void check_chords_by_definition(const Structure& s) {
  const BaseComplex& bc = s.base_complex;
  auto nodes_of = [&](int32_t p) {
    return std::set<int32_t>(bc.patch_nodes.begin() + 4 * p, bc.patch_nodes.begin() + 4 * p + 4);
  };
  for (const BaseComplexSubset& chord : s.chords.chords) {
    std::set<int32_t> patches, comps;
    std::vector<int32_t> todo(chord.middle.begin(), chord.middle.begin() + 1);
    while (!todo.empty()) {
      const int32_t p = todo.back();
      todo.pop_back();
      if (!patches.insert(p).second) continue;
      const auto pn = nodes_of(p);
      for (ComponentId c : bc.components(PatchId(p))) {
        if (!c.valid() || bc.is_degenerate(c)) continue;
        comps.insert(static_cast<int32_t>(c.value()));
        for (int32_t q : bc.component_sides[c.value()]) {
          const auto qn = nodes_of(q);
          bool shared = false;
          for (int32_t n : qn) shared |= pn.count(n) > 0;
          if (!shared) todo.push_back(q);
        }
      }
    }
    EXPECT_EQ(chord.middle, sorted(patches));
    EXPECT_FALSE(chord.is_sheet);
    EXPECT_EQ(chord.components, sorted(comps));
    std::set<int32_t> middle_edges;
    for (int32_t p : patches)
      for (BaseEdgeId b : bc.patch_edge_list(PatchId(p))) middle_edges.insert(static_cast<int32_t>(b.value()));
    EXPECT_EQ(subset_part(bc, chord, SubsetPart::MiddleEdges), sorted(middle_edges));
    bool open = false;
    for (int32_t p : patches) open |= bc.is_boundary_patch(PatchId(p));
    EXPECT_EQ(chord.closed, !open);
    for (int32_t p : chord.tangent_patches) {
      const auto cs = bc.components(PatchId(p));
      EXPECT_TRUE(comps.count(static_cast<int32_t>(cs[0].value())) && comps.count(static_cast<int32_t>(cs[1].value())));
    }
  }
}

TEST(BaseComplexChords, FixturesMatchTheDefinition) {
  for (const HexMesh& mesh : {fixtures::star_prism(3, 2, 2), fixtures::pillowed_grid(1), fixtures::square_torus(2, 6, false),
                              fixtures::star_torus(1, 6)})
    check_chords_by_definition(extract_structure(mesh));
}

TEST(BaseComplexChords, PillowChords) {
  // 24 rows of the block grid away from the centre (4 patches, 3 components), 3 rows through
  // it (6 patches, 5 components) and 3 closed rings of 4 frusta.
  const Structure s = extract_structure(fixtures::pillowed_grid(1));
  ASSERT_EQ(s.chords.chords.size(), 30u);
  int rows = 0, centre_rows = 0, rings = 0;
  for (const auto& chord : s.chords.chords) {
    if (chord.closed) {
      ++rings;
      EXPECT_EQ(chord.middle.size(), 4u);
      EXPECT_EQ(chord.components.size(), 4u);
    } else if (chord.middle.size() == 6) {
      ++centre_rows;
      EXPECT_EQ(chord.components.size(), 5u);
    } else {
      ++rows;
      EXPECT_EQ(chord.middle.size(), 4u);
      EXPECT_EQ(chord.components.size(), 3u);
    }
    EXPECT_TRUE(chord.regular());
  }
  EXPECT_EQ(rows, 24);
  EXPECT_EQ(centre_rows, 3);
  EXPECT_EQ(rings, 3);
}

TEST(BaseComplexChords, RealMeshesMatchTheDefinition) {
  for (const char* name : {"/hex/pz_hexalab_copies/kitten.mesh", "/hex/huang2014_l1polycube/rod.vtk"})
    check_chords_by_definition(extract_structure(read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + name).mesh));
}

}  // namespace
}  // namespace hxs
