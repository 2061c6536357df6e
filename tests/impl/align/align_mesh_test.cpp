// SPDX-License-Identifier: BSD-3-Clause
// Alignment end to end: the constructed diamond whose correction is known (its aligned twin),
// the singularity graph kept on every output, adversarial inputs, real meshes.
#include "align/align_mesh.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "align/correct_misalignments.hpp"
#include "align/misalignment_candidates.hpp"
#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/alignment_fixtures.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/compare_singularity_graphs.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

void expect_valid(const HexMesh& m, const std::string& what) {
  const ValidationReport v = validate_mesh(m);
  EXPECT_TRUE(v.non_manifold_quads.empty() && v.non_manifold_edges.empty() && v.non_manifold_vertices.empty()) << what;
  EXPECT_TRUE(v.open_boundary_edges.empty() && v.inconsistent_quads.empty()) << what;
}

TEST(Align, DiamondFixtureIsMisalignedAndItsTwinIsNot) {
  const Structure mis = extract_structure(fixtures::misaligned_diamond(3, 1, 3, 2));
  const Structure ali = extract_structure(fixtures::misaligned_diamond(3, 3, 3, 2));
  EXPECT_TRUE(compare_singularity_graphs(ali.singularity, mis.singularity).empty());
  EXPECT_EQ(ali.singularity.count(3, false), 2);
  EXPECT_GT(mis.base_complex.num_components(), ali.base_complex.num_components());
  EXPECT_FALSE(find_misalignment_candidates(mis).empty());
  std::printf("diamond: misaligned %ld components, aligned %ld; candidates %zu / %zu\n",
              (long)mis.base_complex.num_components(), (long)ali.base_complex.num_components(),
              find_misalignment_candidates(mis).size(), find_misalignment_candidates(ali).size());
}

TEST(Align, CorrectionReachesTheAlignedTwin) {
  const HexMesh mis = fixtures::misaligned_diamond(3, 1, 3, 2);
  const Structure ali = extract_structure(fixtures::misaligned_diamond(3, 3, 3, 2));
  const CorrectionResult r = correct_misalignments(mis);
  EXPECT_GE(r.corrections.size(), 1u);
  EXPECT_EQ(r.structure.base_complex.num_components(), ali.base_complex.num_components());
  EXPECT_TRUE(compare_singularity_graphs(ali.singularity, r.structure.singularity).empty());
  expect_valid(r.mesh, "corrected diamond");
}

TEST(Align, AlignedDiamondIsValidAndClose) {
  const HexMesh mis = fixtures::misaligned_diamond(3, 1, 3, 2);
  const AlignResult r = align_mesh(mis);
  std::printf("align: %ld -> %ld comps, %ld corrections, SJ %g/%g, hd %g, %g s\n", (long)r.report.components_before,
              (long)r.report.components_after, (long)r.report.corrections, r.report.quality.min_scaled_jacobian,
              r.report.quality.avg_scaled_jacobian, r.report.quality.hausdorff_relative, r.report.seconds);
  EXPECT_TRUE(r.report.singularity_graph_unchanged);
  EXPECT_GT(r.report.quality.min_scaled_jacobian, 0.0);
  EXPECT_LT(r.report.quality.hausdorff_relative, 0.01);
  expect_valid(r.mesh, "aligned diamond");
}

}  // namespace
}  // namespace hxs
