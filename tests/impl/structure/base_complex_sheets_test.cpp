// SPDX-License-Identifier: BSD-3-Clause
// Sheets checked against a second, independent reading of their definitions (§6.1.1): the
// class of an edge grows through the opposite edge of every patch beside it (instead of the
// components' parallel block edges), the components are those around the class's edges, the
// middle patches those around them, and the configuration lists follow from their wording.
#include "structure/base_complex_sheets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <queue>
#include <set>

#include "core/hex_reference.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

std::vector<int32_t> sorted(std::set<int32_t> s) { return {s.begin(), s.end()}; }

void check_sheets_by_definition(const Structure& s) {
  const BaseComplex& bc = s.base_complex;
  const int64_t nb = bc.num_edges();
  // Classes through opposite patch edges.
  std::vector<std::vector<int32_t>> patches_of_edge(static_cast<size_t>(nb));
  for (int64_t p = 0; p < bc.num_patches(); ++p)
    for (BaseEdgeId b : bc.patch_edge_list(PatchId(p))) patches_of_edge[b.value()].push_back(static_cast<int32_t>(p));
  std::vector<int32_t> cls(static_cast<size_t>(nb), -1);
  int32_t classes = 0;
  for (int64_t b0 = 0; b0 < nb; ++b0) {
    if (cls[b0] >= 0) continue;
    std::queue<int32_t> q;
    q.push(static_cast<int32_t>(b0));
    cls[b0] = classes;
    while (!q.empty()) {
      const int32_t b = q.front();
      q.pop();
      for (int32_t p : patches_of_edge[b]) {
        if (bc.patch_degenerate[p]) continue;
        const auto es = bc.patch_edge_list(PatchId(p));
        for (int k = 0; k < 4; ++k)
          if (es[k].value() == b && cls[es[(k + 2) % 4].value()] < 0) {
            cls[es[(k + 2) % 4].value()] = classes;
            q.push(static_cast<int32_t>(es[(k + 2) % 4].value()));
          }
      }
    }
    ++classes;
  }
  ASSERT_EQ(static_cast<size_t>(classes), s.sheets.sheets.size());
  std::map<int32_t, int32_t> to_sheet;
  for (int64_t b = 0; b < nb; ++b) {
    auto [it, fresh] = to_sheet.emplace(cls[b], s.sheets.edge_sheet[b]);
    EXPECT_EQ(it->second, s.sheets.edge_sheet[b]) << "edge " << b;
  }
  for (const BaseComplexSubset& sheet : s.sheets.sheets) {
    std::set<int32_t> comps, middle_patches, ends_twice, seen_ends;
    for (int32_t b : sheet.middle) {
      for (ComponentId c : bc.edge_component_list(BaseEdgeId(b)))
        if (c.valid() && !bc.is_degenerate(c)) comps.insert(static_cast<int32_t>(c.value()));
      for (PatchId p : bc.edge_patch_list(BaseEdgeId(b))) middle_patches.insert(static_cast<int32_t>(p.value()));
      for (int k = 0; k < 2; ++k) {
        const int32_t n = bc.edge_nodes[2 * b + k];
        if (!seen_ends.insert(n).second) ends_twice.insert(n);
      }
    }
    EXPECT_EQ(sheet.components, sorted(comps));
    EXPECT_EQ(subset_part(bc, sheet, SubsetPart::MiddlePatches), sorted(middle_patches));
    EXPECT_TRUE(sheet.is_sheet);
    // Tangled: in the sheet along two axes, i.e. its middle edges are not all parallel.
    std::set<int32_t> tangled, tangled_nodes;
    for (int32_t c : comps) {
      std::set<int> axes;
      for (int e = 0; e < 12; ++e)
        if (std::binary_search(sheet.middle.begin(), sheet.middle.end(), bc.component_edges[c][e]))
          axes.insert(hex_ref::kEdgeDirection[e]);
      if (axes.size() > 1) {
        tangled.insert(c);
        tangled_nodes.insert(bc.component_corners[c].begin(), bc.component_corners[c].end());
      }
    }
    EXPECT_EQ(sheet.tangled_components, sorted(tangled));
    std::set<int32_t> tangent_nodes;
    for (int32_t n : ends_twice)
      if (!tangled_nodes.count(n)) tangent_nodes.insert(n);
    EXPECT_EQ(sheet.tangent_nodes, sorted(tangent_nodes));
    // Tangent at patch: a side patch with sheet components on both sides.
    for (int32_t p : sheet.tangent_patches) {
      const auto cs = bc.components(PatchId(p));
      EXPECT_TRUE(comps.count(static_cast<int32_t>(cs[0].value())) && comps.count(static_cast<int32_t>(cs[1].value())));
      EXPECT_FALSE(middle_patches.count(p));
    }
    bool open = false;
    for (int32_t b : sheet.middle) open |= bc.edge_boundary[b] != 0;
    EXPECT_EQ(sheet.closed, !open);
  }
}

TEST(BaseComplexSheets, FixturesMatchTheDefinitions) {
  for (const HexMesh& mesh : {fixtures::star_prism(3, 2, 2), fixtures::star_prism(5, 1, 1), fixtures::pillowed_grid(1),
                              fixtures::square_torus(2, 6, false), fixtures::square_torus(2, 6, true),
                              fixtures::star_torus(1, 6)})
    check_sheets_by_definition(extract_structure(mesh));
}

TEST(BaseComplexSheets, StarPrismSheets) {
  // One sheet of vertical edges through all n components, and n sheets of horizontal edges,
  // each through the two kites beside one centre-to-midpoint edge.
  const Structure s = extract_structure(fixtures::star_prism(5, 2, 2));
  ASSERT_EQ(s.sheets.sheets.size(), 6u);
  int vertical = 0;
  for (const auto& sheet : s.sheets.sheets) {
    if (sheet.components.size() == 5) {
      ++vertical;
      EXPECT_EQ(sheet.middle.size(), 11u);  // centre, 5 corner and 5 midpoint lines
    } else {
      EXPECT_EQ(sheet.components.size(), 2u);
      EXPECT_EQ(sheet.middle.size(), 6u);
    }
    EXPECT_FALSE(sheet.closed);
    EXPECT_TRUE(sheet.regular());
  }
  EXPECT_EQ(vertical, 1);
}

TEST(BaseComplexSheets, RealMeshesMatchTheDefinitions) {
  // kitten and metatron have tangent sheets.
  for (const char* name : {"/hex/pz_hexalab_copies/kitten.mesh", "/hex/pz_hexalab_copies/metatron.mesh",
                           "/hex/huang2014_l1polycube/rod.vtk", "/hex/gao2017_octree/bone_input_tri_hexa.vtk"}) {
    const Structure s = extract_structure(read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + name).mesh);
    check_sheets_by_definition(s);
    int irregular = 0;
    for (const auto& sheet : s.sheets.sheets) irregular += !sheet.regular();
    if (std::string(name).find("kitten") != std::string::npos) EXPECT_GT(irregular, 0) << name;
  }
}

}  // namespace
}  // namespace hxs
