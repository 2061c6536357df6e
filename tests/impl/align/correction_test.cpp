// SPDX-License-Identifier: BSD-3-Clause
// The zig-zag configuration, the correction of one sheet, the coarse base-complex and the
// ranking, on the lens whose aligned twin is known: 4 components, the same singularity graph.
#include <gtest/gtest.h>

#include <array>
#include <set>

#include "align/coarse_base_complex.hpp"
#include "align/collapse_sheet.hpp"
#include "align/misalignment_candidates.hpp"
#include "align/rank_misalignment_candidates.hpp"
#include "align/zigzag_configuration.hpp"
#include "core/hex_reference.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/alignment_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "optimize/optimize_mesh.hpp"
#include "structure/compare_singularity_graphs.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

// The candidate of the lens that lies between its two singular edges (thickness |k1 - k|).
MisalignmentCandidate lens_candidate(const Structure& s, int64_t thickness) {
  for (const MisalignmentCandidate& c : find_misalignment_candidates(s))
    if (c.thickness == thickness) return c;
  ADD_FAILURE() << "no candidate of thickness " << thickness;
  return {};
}

TEST(ZigzagConfiguration, KeepsSingularEndsAndNeverAlternates) {
  const Structure s = extract_structure(fixtures::misaligned_diamond(4, 2, 3, 2));
  const BaseComplex& bc = s.base_complex;
  const auto on = nodes_on_singularity_graph(s);
  for (const MisalignmentCandidate& c : find_misalignment_candidates(s)) {
    const auto config = choose_zigzag_configuration(s, c.sheet, 1);
    ASSERT_TRUE(config.has_value());
    const BaseComplexSubset& sheet = s.sheets.sheets[static_cast<size_t>(c.sheet)];
    ASSERT_EQ(config->survivor.size(), sheet.middle.size());
    std::vector<int32_t> survivor(static_cast<size_t>(bc.num_edges()), -1);
    for (size_t k = 0; k < sheet.middle.size(); ++k) {
      const auto ends = bc.nodes(BaseEdgeId(sheet.middle[k]));
      const int32_t keep = config->survivor[k];
      ASSERT_TRUE(keep == ends[0].value() || keep == ends[1].value());
      if (bc.edge_singular[static_cast<size_t>(sheet.middle[k])] < 0)
        for (BaseNodeId n : ends)
          if (on[static_cast<size_t>(n.value())]) EXPECT_EQ(keep, n.value());  // constraint 1
      survivor[static_cast<size_t>(sheet.middle[k])] = keep;
    }
    // Every component takes one of the 14 configurations: its 4 middle edges around it never
    // keep low, high, low, high ends (constraint 2).
    static constexpr int kCorner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (size_t k = 0; k < sheet.components.size(); ++k)
      for (int axis = 0; axis < 3; ++axis) {
        if (!(sheet.component_axes[k] & (1u << axis))) continue;
        std::array<int, 4> t{};
        for (int q = 0; q < 4; ++q) {
          const int e = hex_ref::edge_along(axis, kCorner[q][0], kCorner[q][1]);
          const size_t c_id = static_cast<size_t>(sheet.components[k]);
          const int32_t low = bc.component_corners[c_id][static_cast<size_t>(hex_ref::kEdgeCorners[e][0])];
          t[q] = survivor[static_cast<size_t>(bc.component_edges[c_id][static_cast<size_t>(e)])] == low ? 0 : 1;
        }
        EXPECT_FALSE(t[0] == t[2] && t[1] == t[3] && t[0] != t[1]);
      }
    // Deterministic in the seed.
    EXPECT_EQ(choose_zigzag_configuration(s, c.sheet, 1)->survivor, config->survivor);
  }
}

TEST(CollapseSheet, LensCorrectionIsItsAlignedTwin) {
  for (const auto& [k, k1] : {std::pair{4, 2}, {3, 1}, {4, 3}, {5, 1}, {4, 6}}) {
    const HexMesh mesh = fixtures::misaligned_diamond(k, k1, 3, 2);
    const Structure s = extract_structure(mesh);
    const Structure twin = extract_structure(fixtures::misaligned_diamond(k, k, 3, 2));
    const MisalignmentCandidate c = lens_candidate(s, std::abs(k1 - k));
    const auto config = choose_zigzag_configuration(s, c.sheet, 1);
    ASSERT_TRUE(config.has_value());
    const CollapsedMesh out = collapse_sheet(mesh, s, *config);
    // Exactly the sheet's hexes go.
    int64_t removed = 0;
    for (int32_t comp : s.sheets.sheets[static_cast<size_t>(c.sheet)].components)
      removed += static_cast<int64_t>(s.base_complex.component_hex_list(ComponentId(comp)).size());
    EXPECT_EQ(out.mesh.num_hexes(), mesh.num_hexes() - removed);
    const Structure after = extract_structure(out.mesh);
    EXPECT_EQ(after.base_complex.num_components(), twin.base_complex.num_components());
    EXPECT_EQ(after.base_complex.num_components(), 4);
    EXPECT_TRUE(compare_singularity_graphs(s.singularity, after.singularity).empty());
    EXPECT_TRUE(keeps_structure(after, s.singularity));
    const ValidationReport v = validate_mesh(out.mesh);
    EXPECT_TRUE(v.non_manifold_quads.empty() && v.non_manifold_edges.empty() && v.inconsistent_quads.empty());
    // Not one hex turned inside out, and the boundary stays on the input's.
    const OptimizeReport q = measure_mesh(out.mesh, SurfaceModel::from_hex_boundary(mesh));
    EXPECT_EQ(q.inverted, 0) << k << " " << k1;
    // Singular vertices stay where they were (constraint 1).
    std::set<std::array<double, 3>> singular_before, singular_after;
    for (int64_t e = 0; e < s.singularity.num_edges(); ++e)
      if (s.singularity.edge(SingularEdgeId(e)).valence == 3)
        for (VertexId v : s.singularity.edge_vertices(SingularEdgeId(e))) singular_before.insert(mesh.point(v));
    for (int64_t e = 0; e < after.singularity.num_edges(); ++e)
      if (after.singularity.edge(SingularEdgeId(e)).valence == 3)
        for (VertexId v : after.singularity.edge_vertices(SingularEdgeId(e))) singular_after.insert(out.mesh.point(v));
    EXPECT_EQ(singular_after, singular_before);
  }
}

TEST(CoarseBaseComplex, OneHexPerComponentWithOneToOneMaps) {
  for (const HexMesh& m : {fixtures::misaligned_diamond(4, 2, 3, 2), fixtures::pillowed_grid(2), fixtures::star_torus(2, 6)}) {
    const Structure s = extract_structure(m);
    const auto coarse = coarse_base_complex(m, s);
    ASSERT_TRUE(coarse.has_value());
    EXPECT_EQ(coarse->mesh.num_hexes(), s.base_complex.num_components() * coarse->layers * coarse->layers * coarse->layers);
    EXPECT_EQ(std::set<int32_t>(coarse->node_map.begin(), coarse->node_map.end()).size(), coarse->node_map.size());
    EXPECT_EQ(std::set<int32_t>(coarse->edge_map.begin(), coarse->edge_map.end()).size(), coarse->edge_map.size());
  }
}

TEST(RankMisalignmentCandidates, WeightIsGeometryPlusComponentsAfter) {
  const HexMesh mesh = fixtures::misaligned_diamond(4, 2, 3, 2);
  const Structure s = extract_structure(mesh);
  const auto ranked = rank_misalignment_candidates(mesh, s, s.singularity, find_misalignment_candidates(s));
  ASSERT_FALSE(ranked.empty());
  for (const RankedCandidate& r : ranked) {
    EXPECT_DOUBLE_EQ(r.geometry, static_cast<double>(r.candidate.face_quads + 6 * r.candidate.thickness * r.candidate.thickness));
    EXPECT_DOUBLE_EQ(r.weight, r.geometry + static_cast<double>(r.components_after));
  }
  EXPECT_EQ(ranked.front().candidate.thickness, 2);
  EXPECT_EQ(ranked.front().components_after, 4);  // learnt on the coarse copy, equals the fine result
  // The pillowed grid's candidates would all change its singularity graph: none is valid.
  const HexMesh pillowed = fixtures::pillowed_grid(2);
  const Structure ps = extract_structure(pillowed);
  EXPECT_FALSE(find_misalignment_candidates(ps).empty());
  EXPECT_TRUE(rank_misalignment_candidates(pillowed, ps, ps.singularity, find_misalignment_candidates(ps)).empty());
}

}  // namespace
}  // namespace hxs
