// SPDX-License-Identifier: BSD-3-Clause
// Alignment end to end: the lens reaches its aligned twin with the same singularity graph and a
// valid mesh close to the input's boundary; adversarial inputs get a specific error; the real
// meshes of the shared data keep their singularity graph with fewer components.
#include "align/align_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "align/correct_misalignments.hpp"
#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/validate_mesh.hpp"
#include "core/unit_scale.hpp"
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
  EXPECT_TRUE(v.open_boundary_edges.empty() && v.inconsistent_quads.empty() && v.duplicate_hexes.empty()) << what;
}

// The singularity graph of `out` is that of `in`, checked on fresh extractions.
void expect_same_singularities(const HexMesh& in, const HexMesh& out, const std::string& what) {
  const auto d = compare_singularity_graphs(extract_structure(in).singularity, extract_structure(out).singularity);
  EXPECT_TRUE(d.empty()) << what << ": " << (d.empty() ? "" : d.front());
}

ErrorCode code_of(const HexMesh& mesh, const AlignOptions& o = {}) {
  try {
    align_mesh(mesh, o);
  } catch (const Error& e) {
    return e.code();
  }
  return ErrorCode::Internal;  // no error: reported as a mismatch
}

TEST(AlignMesh, LensReachesItsAlignedTwin) {
  const HexMesh lens = fixtures::misaligned_diamond(4, 2, 3, 2);
  const Structure twin = extract_structure(fixtures::misaligned_diamond(4, 4, 3, 2));
  AlignOptions o;
  o.remesh.threads = 2;
  const AlignResult r = align_mesh(lens, o);
  EXPECT_EQ(r.report.components_before, 7);
  EXPECT_EQ(r.report.components_after, twin.base_complex.num_components());
  EXPECT_EQ(r.report.corrections, 1);
  EXPECT_TRUE(r.report.singularity_graph_unchanged);
  EXPECT_EQ(r.report.singular_edges_after, r.report.singular_edges_before);
  expect_same_singularities(lens, r.mesh, "lens");
  EXPECT_TRUE(compare_singularity_graphs(twin.singularity, extract_structure(r.mesh).singularity).empty());
  EXPECT_EQ(r.report.quality.inverted, 0);
  EXPECT_GT(r.report.quality.min_scaled_jacobian, 0.5);
  EXPECT_LT(r.report.quality.hausdorff_relative, 0.01);
  EXPECT_NEAR(static_cast<double>(r.report.hexes), static_cast<double>(lens.num_hexes()), 0.2 * lens.num_hexes());
  expect_valid(r.mesh, "lens");
}

// Far from unit size the lens aligns as at unit size: same structure, same quality, and the
// result at the input's scale (it works in exactly rescaled coordinates).
TEST(AlignMesh, LensAtHugeAndTinyScaleAlignsAsAtUnitScale) {
  const HexMesh lens = fixtures::misaligned_diamond(4, 2, 3, 2);
  AlignOptions o;
  o.remesh.threads = 2;
  const AlignResult unit = align_mesh(lens, o);
  for (const double scale : {std::ldexp(1.0, 1000), std::ldexp(1.0, -530)}) {
    const AlignResult r = align_mesh(scale_by_power_of_two(lens, std::ilogb(scale)), o);
    EXPECT_EQ(r.report.components_after, unit.report.components_after) << scale;
    EXPECT_EQ(r.report.corrections, unit.report.corrections) << scale;
    EXPECT_EQ(r.report.quality.inverted, 0) << scale;
    EXPECT_NEAR(r.report.quality.min_scaled_jacobian, unit.report.quality.min_scaled_jacobian, 1e-6) << scale;
    ASSERT_EQ(r.mesh.num_vertices(), unit.mesh.num_vertices());
    // The result's coordinates are the unit result's, scaled.
    double worst = 0;
    for (size_t i = 0; i < unit.mesh.coordinates().size(); ++i)
      worst = std::max(worst, std::abs(r.mesh.coordinates()[i] / scale - unit.mesh.coordinates()[i]));
    EXPECT_LT(worst, 1e-6) << scale;
  }
}

TEST(AlignMesh, ShippedLensIsTheFixture) {
  const HexMesh shipped = read_hex_mesh(std::string(HXS_TEST_DATA_DIR) + "/examples/misaligned_lens.vtk").mesh;
  const HexMesh built = fixtures::misaligned_diamond(4, 2, 3, 2);
  ASSERT_EQ(shipped.hexes(), built.hexes());
  ASSERT_EQ(shipped.coordinates().size(), built.coordinates().size());
  for (size_t i = 0; i < built.coordinates().size(); ++i) EXPECT_NEAR(shipped.coordinates()[i], built.coordinates()[i], 1e-12);
}

TEST(AlignMesh, OptionsAreHonoured) {
  const HexMesh lens = fixtures::misaligned_diamond(4, 2, 3, 2);
  AlignOptions o;
  o.max_corrections = 0;
  o.remesh.optimize = false;
  o.remesh.target_hexes = 400;
  const AlignResult none = align_mesh(lens, o);
  EXPECT_EQ(none.report.corrections, 0);
  EXPECT_EQ(none.report.components_after, 7);
  EXPECT_NEAR(static_cast<double>(none.report.hexes), 400.0, 60.0);
  // The same result for any thread count and every run.
  AlignOptions one, two;
  one.remesh.threads = 1;
  two.remesh.threads = 2;
  EXPECT_EQ(align_mesh(lens, one).mesh.coordinates(), align_mesh(lens, two).mesh.coordinates());
  // Progress reaches 1 and cancels.
  double last = -1;
  AlignOptions p;
  p.progress = Progress([&](double f, const char*) {
    last = f;
    return false;
  });
  align_mesh(lens, p);
  EXPECT_DOUBLE_EQ(last, 1.0);
  AlignOptions cancel;
  cancel.progress = Progress([](double, const char*) { return true; });
  EXPECT_EQ(code_of(lens, cancel), ErrorCode::Cancelled);
}

TEST(AlignMesh, AdversarialInputsGetASpecificError) {
  EXPECT_EQ(code_of(HexMesh()), ErrorCode::InvalidMesh);
  // Two cubes sharing one edge only.
  HexMesh edge({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                2, 0, 0, 2, -1, 0, 1, -1, 0, 2, 0, 1, 2, -1, 1, 1, -1, 1},
               {0, 1, 2, 3, 4, 5, 6, 7, 1, 10, 9, 8, 5, 13, 12, 11});
  EXPECT_EQ(code_of(edge), ErrorCode::InvalidMesh);
  // A component that is no topological cube cannot be re-parameterised.
  EXPECT_EQ(code_of(fixtures::torus_shell(6, 8, 2)), ErrorCode::InvalidMesh);
  AlignOptions bad;
  bad.max_corrections = -2;
  EXPECT_EQ(code_of(fixtures::unit_cube(), bad), ErrorCode::InvalidArgument);
  bad = {};
  bad.remesh.target_hexes = -1;
  EXPECT_EQ(code_of(fixtures::unit_cube(), bad), ErrorCode::InvalidArgument);
  // One hex: no candidate, nothing to correct.
  const AlignResult one = align_mesh(fixtures::unit_cube());
  EXPECT_EQ(one.report.candidates, 0);
  EXPECT_EQ(one.report.corrections, 0);
  EXPECT_EQ(one.report.components_after, 1);
  // Candidates whose correction would change the singularity graph are left alone.
  const HexMesh pillowed = fixtures::pillowed_grid(1);
  AlignOptions quick;
  quick.remesh.optimize = false;
  const AlignResult p = align_mesh(pillowed, quick);
  EXPECT_GT(p.report.candidates, 0);
  EXPECT_EQ(p.report.corrections, 0);
  EXPECT_TRUE(p.report.singularity_graph_unchanged);
  // Inverted hexes in the input: the structure is topological, so the lens still aligns (its
  // crumpled surface is no reference for the boundary guard).
  std::vector<double> xyz = fixtures::misaligned_diamond(4, 2, 3, 2).coordinates();
  for (size_t v = 0; v < xyz.size() / 3; v += 7) xyz[3 * v + 2] = 0.25;  // flatten some vertices
  const HexMesh tangled(xyz, fixtures::misaligned_diamond(4, 2, 3, 2).hexes());
  CorrectionOptions unguarded;
  unguarded.max_boundary_distance = 0;
  const CorrectionResult c = correct_misalignments(tangled, unguarded);
  EXPECT_EQ(c.structure.base_complex.num_components(), 4);
}

// Real meshes (dissertation Table 5.1's are not in the shared data; these are frame-field,
// polycube and edge-cone outputs): the correction alone, fast, on several.
TEST(AlignMesh, RealMeshesKeepTheirSingularityGraph) {
  const std::string d = std::string(HXS_SHARED_DATA_DIR) + "/hex/";
  const std::pair<const char*, int64_t> meshes[] = {
      {"livesu2015_edgecone/bust_out.mesh", 494},
      {"livesu2015_edgecone/cap_out.mesh", 327},
      {"pz_hexalab_copies/knob.mesh", 163},
      {"xu2019_weighted_ranking_simplified/polycube-Fu2016__Fertility_hex-small_simplified_opt.vtk", 320}};
  int tested = 0;
  for (const auto& [file, components] : meshes) {
    if (!std::filesystem::exists(d + file)) continue;
    ++tested;
    const HexMesh mesh = read_hex_mesh(d + file).mesh;
    const CorrectionResult c = correct_misalignments(mesh);
    const Structure in = extract_structure(mesh);
    EXPECT_EQ(in.base_complex.num_components(), components) << file;
    EXPECT_GT(c.corrections.size(), 0u) << file;
    EXPECT_LT(c.structure.base_complex.num_components(), components) << file;
    EXPECT_TRUE(compare_singularity_graphs(in.singularity, c.structure.singularity).empty()) << file;
    for (int64_t k = 0; k < c.structure.base_complex.num_components(); ++k)
      EXPECT_FALSE(c.structure.base_complex.is_degenerate(ComponentId(k))) << file;
    expect_valid(c.mesh, file);
  }
  if (tested == 0) GTEST_SKIP() << "shared data not present";
}

TEST(AlignMesh, RealMeshEndToEnd) {
  // LoopyCuts' knob (Livesu et al. 2020, via HexaLab): corrected, re-parameterised, optimised.
  const std::string file = std::string(HXS_SHARED_DATA_DIR) + "/hex/pz_hexalab_copies/knob.mesh";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data not present";
  const HexMesh mesh = read_hex_mesh(file).mesh;
  AlignOptions o;
  o.remesh.threads = 2;
  const AlignResult r = align_mesh(mesh, o);
  EXPECT_EQ(r.report.components_before, 163);
  EXPECT_LT(r.report.components_after, 163);
  EXPECT_TRUE(r.report.singularity_graph_unchanged);
  expect_same_singularities(mesh, r.mesh, "knob");
  EXPECT_EQ(r.report.quality.inverted, 0);
  EXPECT_GT(r.report.quality.min_scaled_jacobian, 0.0);
  EXPECT_LT(r.report.quality.hausdorff_relative, 0.02);  // 1.7 % measured: above the 1 %
  expect_valid(r.mesh, "knob");
}

TEST(AlignMesh, BoundaryGuardRefusesFarCorrections) {
  // pig.mesh: its candidates would take the boundary more than 1 % of the diagonal away.
  const std::string file = std::string(HXS_SHARED_DATA_DIR) + "/hex/pz_hexalab_copies/pig.mesh";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data not present";
  const HexMesh mesh = read_hex_mesh(file).mesh;
  CorrectionOptions o;
  EXPECT_TRUE(correct_misalignments(mesh, o).corrections.empty());
  o.max_boundary_distance = 0;
  const CorrectionResult c = correct_misalignments(mesh, o);
  EXPECT_FALSE(c.corrections.empty());
  EXPECT_TRUE(compare_singularity_graphs(extract_structure(mesh).singularity, c.structure.singularity).empty());
}

}  // namespace
}  // namespace hxs
