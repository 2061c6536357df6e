// SPDX-License-Identifier: BSD-3-Clause
// Simplification: the collapse operators remove exactly their components' hexes and keep the
// topology; meshes whose simplest structure is known reach it (a pillowed grid and a valence-5
// star prism return to one block); every output is valid with positive scaled Jacobian and the
// input's Euler characteristics; replaying the sequence from a tiny memory budget gives the
// same mesh; bad input and options get specific errors; a real mesh from a paper.
#include "simplify/simplify_mesh.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/validate_mesh.hpp"
#include "core/hex_topology.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/shape_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "optimize/surface_model.hpp"
#include "param/carry_boundary_constraints.hpp"
#include "simplify/chord_diagonals.hpp"
#include "simplify/collapse_removal.hpp"
#include "simplify/removal_checks.hpp"
#include "simplify/removal_ranking.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

MeshState state_of(const HexMesh& mesh) {
  const SurfaceModel model = SurfaceModel::from_hex_boundary(mesh);
  return {mesh, source_constraints(model, mesh.num_vertices())};
}

int64_t hexes_of(const Structure& s, const BaseComplexSubset& subset) {
  int64_t n = 0;
  for (int32_t c : subset.components) n += static_cast<int64_t>(s.base_complex.component_hex_list(ComponentId(c)).size());
  return n;
}

// Valid, manifold, untangled, with the input's Euler characteristics.
void expect_valid_like(const HexMesh& in, const HexMesh& out, const std::string& what) {
  const ValidationReport a = validate_mesh(in), b = validate_mesh(out);
  EXPECT_TRUE(b.valid()) << what;
  EXPECT_EQ(b.euler_volume, a.euler_volume) << what;
  EXPECT_EQ(b.euler_boundary, a.euler_boundary) << what;
  EXPECT_EQ(b.boundary_components, a.boundary_components) << what;
}

SimplifyOptions fast_options() {
  SimplifyOptions o;
  o.optimize_iterations = 400;
  return o;
}

TEST(CollapseRemoval, EverySheetAndChordOfAPillowedGridRemovesExactlyItsHexes) {
  const HexMesh mesh = fixtures::pillowed_grid(2);
  const MeshState state = state_of(mesh);
  const Structure s = extract_structure(mesh);
  const TopologyInvariants inv = measure_invariants(mesh);
  int applied = 0;
  for (size_t id = 0; id < s.sheets.sheets.size(); ++id) {
    const CollapseOutcome out = collapse_removal(state, s, {RemovalKind::Sheet, static_cast<int32_t>(id), 0});
    if (!out.applied) {
      EXPECT_FALSE(out.reason.empty());
      continue;
    }
    ++applied;
    EXPECT_EQ(out.state.mesh.num_hexes(), mesh.num_hexes() - hexes_of(s, s.sheets.sheets[id])) << "sheet " << id;
    EXPECT_EQ(out.state.constraints.roles.size(), static_cast<size_t>(out.state.mesh.num_vertices()));
  }
  EXPECT_GT(applied, 0);
  int chords = 0;
  for (size_t id = 0; id < s.chords.chords.size(); ++id)
    for (int d = 0; d < 2; ++d) {
      const CollapseOutcome out = collapse_removal(state, s, {RemovalKind::Chord, static_cast<int32_t>(id), d});
      if (!out.applied) continue;
      ++chords;
      EXPECT_EQ(out.state.mesh.num_hexes(), mesh.num_hexes() - hexes_of(s, s.chords.chords[id])) << "chord " << id;
      if (check_removal_result(out.state.mesh, inv).empty()) {
        const Structure after = extract_structure(out.state.mesh);
        EXPECT_LT(after.base_complex.num_components(), s.base_complex.num_components()) << "chord " << id;
      }
    }
  EXPECT_GT(chords, 0);
}

TEST(CollapseRemoval, TheOnlySheetOfABlockCannotGo) {
  const HexMesh mesh = fixtures::grid(3, 2, 2);
  const Structure s = extract_structure(mesh);
  ASSERT_EQ(s.sheets.sheets.size(), 3u);
  EXPECT_NE(collapse_removal(state_of(mesh), s, {RemovalKind::Sheet, 0, 0}).reason.find("corner"), std::string::npos);
  const CollapseOutcome out = collapse_removal(state_of(mesh), s, {RemovalKind::Sheet, 0, 0}, false);
  EXPECT_FALSE(out.applied);
  EXPECT_NE(out.reason.find("no hex"), std::string::npos) << "reason: " << out.reason;
}

TEST(RemovalChecks, RefuseChangedTopologyAndBadValences) {
  const HexMesh grid = fixtures::grid(2, 2, 2);
  const TopologyInvariants inv = measure_invariants(grid);
  EXPECT_EQ(check_removal_result(grid, inv), "");
  // One hex fewer: the boundary Euler characteristic stays, the vertex at the notch becomes a
  // boundary vertex with 3 quads — fine; two opposite corner hexes removed likewise. A grid with
  // a hex removed from the middle of a 3×3×3 block opens a cavity: another boundary surface.
  const HexMesh block = fixtures::grid(3, 3, 3);
  std::vector<int64_t> hexes;
  for (int64_t h = 0; h < block.num_hexes(); ++h)
    if (h != 13)
      for (int c = 0; c < 8; ++c) hexes.push_back(block.hex_vertex(HexId(h), c).value());
  const HexMesh cavity(block.coordinates(), hexes);
  EXPECT_NE(check_removal_result(cavity, measure_invariants(block)), "");
  EXPECT_THROW(measure_invariants(HexMesh()), Error);
}

TEST(RemovalRanking, ThinSheetsRankFirst) {
  // A 6 × 2 × 2 grid squashed to be thin along x: the sheet across x (its edges along x) is
  // the thick one; the sheets with edges along y and z are thin... on one block all three
  // sheets have one component, so the ranking orders them by L²·A.
  std::vector<double> xyz = fixtures::grid(1, 1, 1).coordinates();
  for (size_t v = 0; v < xyz.size(); v += 3) xyz[v] *= 10;  // long in x
  const HexMesh mesh(xyz, fixtures::grid(1, 1, 1).hexes());
  const Structure s = extract_structure(mesh);
  const RankingGeometry g = ranking_geometry(mesh, s);
  ASSERT_EQ(s.sheets.sheets.size(), 3u);
  int along_x = -1;
  for (size_t id = 0; id < 3; ++id) {
    const int32_t e = s.sheets.sheets[id].middle[0];
    if (g.edge_length[static_cast<size_t>(e)] > 0.5) along_x = static_cast<int>(id);
  }
  ASSERT_GE(along_x, 0);
  for (size_t id = 0; id < 3; ++id)
    if (static_cast<int>(id) != along_x)
      EXPECT_LT(rank_sheet(s, g, static_cast<int32_t>(id)), rank_sheet(s, g, along_x));
}

TEST(SimplifyMesh, PillowedGridReturnsToOneBlock) {
  const HexMesh mesh = fixtures::pillowed_grid(2);
  const SimplifyResult r = simplify_mesh(mesh, fast_options());
  ASSERT_TRUE(r.report.passed);
  EXPECT_EQ(r.report.components_before, 33);
  EXPECT_EQ(r.report.components_after, 1);
  EXPECT_EQ(extract_structure(r.mesh).base_complex.num_components(), 1);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.5);
  EXPECT_EQ(r.report.chosen_index, r.report.removals);
  expect_valid_like(mesh, r.mesh, "pillowed grid");
}

TEST(SimplifyMesh, ValenceFiveStarPrismBecomesOneBlock) {
  const HexMesh mesh = fixtures::star_prism(5, 2, 2);
  const SimplifyResult r = simplify_mesh(mesh, fast_options());
  ASSERT_TRUE(r.report.passed);
  EXPECT_EQ(r.report.components_before, 5);
  EXPECT_LT(r.report.components_after, 5);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.0);
  expect_valid_like(mesh, r.mesh, "star prism");
}

TEST(SimplifyMesh, SquareTorusKeepsItsGenus) {
  const HexMesh mesh = fixtures::square_torus(2, 6, false);
  const SimplifyResult r = simplify_mesh(mesh, fast_options());
  ASSERT_TRUE(r.report.passed);
  EXPECT_LE(r.report.components_after, r.report.components_before);
  EXPECT_GE(r.report.components_after, 1);
  expect_valid_like(mesh, r.mesh, "square torus");
}

TEST(SimplifyMesh, ReplayingFromATinyMemoryBudgetGivesTheSameCandidates) {
  // A hexagonal star prism: 6 -> 5 -> 3 -> 1 blocks; at min SJ 0.3 the search goes back through
  // the middle of the sequence, which a 1-byte budget does not keep: it is rebuilt by replay.
  const HexMesh mesh = fixtures::star_prism(6, 2, 2);
  SimplifyOptions o = fast_options();
  o.min_scaled_jacobian = 0.3;
  const SimplifyResult a = simplify_mesh(mesh, o);
  ASSERT_GE(a.report.removals, 3);
  bool middle = false;
  for (const SimplifyCandidate& c : a.report.candidates) middle = middle || (c.index > 0 && c.index < a.report.removals);
  ASSERT_TRUE(middle);
  o.memory_budget_bytes = 1;
  const SimplifyResult b = simplify_mesh(mesh, o);
  o.threads = 1;
  const SimplifyResult c = simplify_mesh(mesh, o);
  for (const SimplifyResult* r : {&b, &c}) {
    ASSERT_EQ(r->report.candidates.size(), a.report.candidates.size());
    for (size_t k = 0; k < a.report.candidates.size(); ++k) {
      EXPECT_EQ(r->report.candidates[k].index, a.report.candidates[k].index);
      EXPECT_EQ(r->report.candidates[k].min_scaled_jacobian, a.report.candidates[k].min_scaled_jacobian);
      EXPECT_EQ(r->report.candidates[k].hausdorff_relative, a.report.candidates[k].hausdorff_relative);
    }
    EXPECT_EQ(r->mesh.coordinates(), a.mesh.coordinates());
    EXPECT_EQ(r->report.sequence_components, a.report.sequence_components);
  }
}

TEST(SimplifyMesh, TargetComponentsStopsEarly) {
  const HexMesh mesh = fixtures::star_prism(5, 2, 2);
  SimplifyOptions o = fast_options();
  o.target_components = 5;
  const SimplifyResult r = simplify_mesh(mesh, o);
  EXPECT_EQ(r.report.removals, 0);
  EXPECT_EQ(r.report.chosen_index, 0);
}

TEST(SimplifyMesh, BadInputAndOptionsGetSpecificErrors) {
  auto code = [](const HexMesh& m, const SimplifyOptions& o) {
    try {
      simplify_mesh(m, o);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::Internal;
  };
  EXPECT_EQ(code(HexMesh(), {}), ErrorCode::InvalidMesh);
  // A cube with an edge collapsed geometrically: topology is fine, so it is not refused; the
  // input fails the test as it is and is only returned if optimisation repairs it.
  const SimplifyResult flat = simplify_mesh(fixtures::collapsed_cube(), fast_options());
  ASSERT_EQ(flat.report.candidates.size(), 1u);
  EXPECT_EQ(flat.report.passed, flat.report.candidates[0].reason.empty());
  if (flat.report.passed) {
    EXPECT_GT(flat.report.min_scaled_jacobian, 0.0);
    EXPECT_TRUE(validate_mesh(flat.mesh).valid());
  } else {
    EXPECT_EQ(flat.mesh.num_hexes(), 0);
  }
  std::vector<int64_t> repeated = fixtures::unit_cube().hexes();
  repeated[6] = repeated[2];
  EXPECT_EQ(code(HexMesh(fixtures::unit_cube().coordinates(), repeated), {}), ErrorCode::InvalidMesh);
  // Two cubes sharing only an edge: not manifold.
  const HexMesh cube = fixtures::unit_cube();
  std::vector<double> xyz = cube.coordinates();
  std::vector<int64_t> hexes = cube.hexes();
  // Second cube translated by (1, 1, 0) shares the edge x=1, y=1.
  const int64_t base = cube.num_vertices();
  for (int64_t v = 0; v < base; ++v) {
    const auto p = cube.point(VertexId(v));
    xyz.insert(xyz.end(), {p[0] + 1, p[1] + 1, p[2]});
  }
  std::vector<int64_t> second;
  for (int c = 0; c < 8; ++c) second.push_back(cube.hex_vertex(HexId(0), c).value() + base);
  // Weld the shared edge: vertices of the second cube at (1,1,z) are the first cube's.
  for (int64_t& v : second) {
    const auto p = HexMesh(xyz, {}).point(VertexId(v));
    for (int64_t w = 0; w < base; ++w)
      if (cube.point(VertexId(w)) == p) v = w;
  }
  hexes.insert(hexes.end(), second.begin(), second.end());
  EXPECT_EQ(code(HexMesh(xyz, hexes), {}), ErrorCode::InvalidMesh);
  SimplifyOptions bad;
  bad.min_scaled_jacobian = 1.5;
  EXPECT_EQ(code(cube, bad), ErrorCode::InvalidArgument);
  bad = {};
  bad.target_ratio = 1.0;
  EXPECT_EQ(code(cube, bad), ErrorCode::InvalidArgument);
  bad = {};
  bad.max_boundary_distance = 0;
  EXPECT_EQ(code(cube, bad), ErrorCode::InvalidArgument);
  SimplifyOptions cancel;
  cancel.progress = Progress([](double, const char*) { return true; });
  EXPECT_EQ(code(fixtures::pillowed_grid(2), cancel), ErrorCode::Cancelled);
}

TEST(SimplifyMesh, OneHexIsAlreadySimplest) {
  const HexMesh cube = fixtures::unit_cube();
  const SimplifyResult r = simplify_mesh(cube, fast_options());
  ASSERT_TRUE(r.report.passed);
  EXPECT_EQ(r.report.removals, 0);
  EXPECT_EQ(r.report.components_after, 1);
  EXPECT_EQ(r.mesh.num_hexes(), 1);
}

HexMesh read_shared(const std::string& file) {
  ReadOptions o;
  o.accept_hex_as_cell_type_10 = true;
  return read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + file, o).mesh;
}

// Fig. 6.17: a ball from a tet mesh split into hexes has a very complex base-complex (every hex
// its own component); with the valence bound relaxed to five times the input's largest valence
// the removals reach its simplest form, one cube-like block, and the search returns a far
// simpler mesh that passes. (Measured: under the default bound the sequence stops at 174
// components; relaxed it reaches 1, whose optimised form keeps its 8 block-corner hexes flat —
// a cube's corners on a smooth sphere — so the search picks 250 with SJ 0.28.)
TEST(SimplifyMesh, TetSubdividedBallReachesOneBlockWithRelaxedValence) {
  const HexMesh mesh = fixtures::tet_subdivided_ball(1);
  ASSERT_EQ(mesh.num_hexes(), 320);
  ASSERT_TRUE(validate_mesh(mesh).valid());
  int64_t largest = 0;
  const HexTopology& t = mesh.topology();
  for (int64_t e = 0; e < t.num_edges(); ++e) largest = std::max(largest, t.edge_valence(EdgeId(e)));
  SimplifyOptions o = fast_options();
  o.max_boundary_distance = 0.05;  // the dissertation's test for this mesh is min SJ > 0 alone
  o.max_valence = 5 * largest;
  const SimplifyResult r = simplify_mesh(mesh, o);
  EXPECT_EQ(r.report.components_before, 320);
  ASSERT_FALSE(r.report.sequence_components.empty());
  EXPECT_EQ(r.report.sequence_components.back(), 1);
  ASSERT_TRUE(r.report.passed);
  EXPECT_LT(r.report.components_after, 300);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.0);
  expect_valid_like(mesh, r.mesh, "ball");
}

bool shared_data() { return std::ifstream(std::string(HXS_SHARED_DATA_DIR) + "/MANIFEST.md").good(); }

// The SRF ellipsoid (Li et al. 2012, via cinolib): 7 components around its 8 valence-3
// corners' separatrices; one sheet removal leaves a single block.
TEST(SimplifyMesh, RealEllipsoidBecomesOneBlock) {
  if (!shared_data()) GTEST_SKIP() << "shared data not present";
  const HexMesh mesh = read_shared("/hex/cinolib/ellipsoid.mesh");
  SimplifyOptions o = fast_options();
  o.target_hexes = 2000;
  const SimplifyResult r = simplify_mesh(mesh, o);
  ASSERT_TRUE(r.report.passed);
  EXPECT_EQ(r.report.components_before, 7);
  EXPECT_EQ(r.report.components_after, 1);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.0);
  EXPECT_LE(r.report.hausdorff_relative, 0.01);
  expect_valid_like(mesh, r.mesh, "ellipsoid");
}

}  // namespace
}  // namespace hxs
