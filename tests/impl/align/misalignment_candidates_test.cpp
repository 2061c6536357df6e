// SPDX-License-Identifier: BSD-3-Clause
// Misalignment candidates (§5.1.2) on meshes whose answer is known by construction: the lens
// has one sheet between its two valence-3 edges, k1 - k hex layers thick; its aligned twin,
// grids and stars have none; the two conditions reject pillowed and cube sheets.
#include "align/misalignment_candidates.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "fixtures/alignment_fixtures.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

TEST(MisalignmentCandidates, LensSheetHasTheOffsetAsThickness) {
  for (const auto& [k, k1] : {std::pair{4, 2}, {4, 3}, {5, 1}, {4, 6}}) {
    const Structure s = extract_structure(fixtures::misaligned_diamond(k, k1, 3, 2));
    const auto candidates = find_misalignment_candidates(s);
    bool found = false;
    for (const MisalignmentCandidate& c : candidates) {
      const BaseComplexSubset& sheet = s.sheets.sheets[static_cast<size_t>(c.sheet)];
      EXPECT_EQ(c.components, static_cast<int64_t>(sheet.components.size()));
      EXPECT_FALSE(c.entangled);
      found = found || c.thickness == std::abs(k1 - k);
    }
    EXPECT_TRUE(found) << "k " << k << " k1 " << k1;
  }
}

TEST(MisalignmentCandidates, AlignedMeshesHaveNone) {
  EXPECT_TRUE(find_misalignment_candidates(extract_structure(fixtures::misaligned_diamond(4, 4, 3, 2))).empty());
  EXPECT_TRUE(find_misalignment_candidates(extract_structure(fixtures::grid(3, 2, 2))).empty());
  EXPECT_TRUE(find_misalignment_candidates(extract_structure(fixtures::star_prism(5, 2, 2))).empty());
  // A cube's sheets all have whole singular edges (its 4 parallel box edges) in the middle.
  EXPECT_TRUE(find_misalignment_candidates(extract_structure(fixtures::unit_cube())).empty());
}

TEST(MisalignmentCandidates, ConditionsHoldOnEveryCandidate) {
  for (const HexMesh& m : {fixtures::pillowed_grid(2), fixtures::star_torus(2, 6), fixtures::misaligned_diamond(5, 1, 3, 3)}) {
    const Structure s = extract_structure(m);
    const BaseComplex& bc = s.base_complex;
    const auto on = nodes_on_singularity_graph(s);
    for (const MisalignmentCandidate& c : find_misalignment_candidates(s)) {
      for (int32_t b : s.sheets.sheets[static_cast<size_t>(c.sheet)].middle) {
        const auto ends = bc.nodes(BaseEdgeId(b));
        const int32_t sing = bc.edge_singular[static_cast<size_t>(b)];
        if (sing < 0) {
          EXPECT_FALSE(on[static_cast<size_t>(ends[0].value())] && on[static_cast<size_t>(ends[1].value())]);
        } else {
          int64_t pieces = 0;  // the singular edge has base-complex edges outside the sheet
          for (int64_t e = 0; e < bc.num_edges(); ++e) pieces += bc.edge_singular[static_cast<size_t>(e)] == sing;
          EXPECT_GT(pieces, 1);
        }
      }
    }
  }
}

}  // namespace
}  // namespace hxs
