// SPDX-License-Identifier: BSD-3-Clause
// Untangling and optimisation against closed forms: a tangled grid whose optimum is the
// regular grid, a box whose corners and edges must stay put, a cylinder whose boundary must
// stay on the analytic surface; a published input of Livesu et al. 2015 against its published
// output; determinism, cancellation, bad input.
#include "optimize/optimize_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/shape_fixtures.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "quality/hex_metric.hpp"

namespace hxs {
namespace {

double min_sj(const HexMesh& mesh) {
  double m = 1e300;
  for (double v : evaluate_per_hex_metrics(mesh, {HexMetric::ScaledJacobian})) m = std::min(m, v);
  return m;
}

TEST(OptimizeMesh, UntanglesARandomlyTangledGrid) {
  const HexMesh tangled = fixtures::perturb_interior(fixtures::grid(6, 6, 6), 0.9, 3);
  ASSERT_LT(min_sj(tangled), 0.0) << "the fixture must be tangled";
  const OptimizeResult r = optimize_mesh(tangled);
  EXPECT_GT(r.report.inverted_before, 0);
  EXPECT_EQ(r.report.inverted, 0);
  // With the boundary of a box, the optimum is the regular grid.
  EXPECT_GT(r.report.min_scaled_jacobian, 0.95);
  EXPECT_NEAR(r.report.min_scaled_jacobian, min_sj(r.mesh), 1e-12);
  EXPECT_LT(r.report.hausdorff_relative, 1e-9);
  EXPECT_EQ(r.mesh.hexes(), tangled.hexes());
}

TEST(OptimizeMesh, BoxCornersAndEdgesStayOnTheirFeatures) {
  // A 2 × 3 × 4 box of 4 × 6 × 8 hexes, stretched and with a tangled interior.
  HexMesh g = fixtures::perturb_interior(fixtures::grid(4, 6, 8), 0.7, 5);
  std::vector<double> xyz = g.coordinates();
  for (double& c : xyz) c *= 0.5;
  const HexMesh box(xyz, g.hexes());
  const OptimizeResult r = optimize_mesh(box);
  EXPECT_EQ(r.report.inverted, 0);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.9);
  EXPECT_LT(r.report.hausdorff_relative, 1e-9);
  const HexTopology& t = box.topology();
  const double ext[3] = {2.0, 3.0, 4.0};
  for (VertexId v : t.boundary_vertices()) {
    const auto p = box.point(v), q = r.mesh.point(v);
    int on_sides = 0;
    for (int a = 0; a < 3; ++a) {
      const bool on = std::abs(p[a]) < 1e-12 || std::abs(p[a] - ext[a]) < 1e-12;
      on_sides += on;
      if (on) EXPECT_NEAR(q[a], p[a], 1e-9) << "vertex " << v.value() << " left its side";
    }
    if (on_sides == 3)
      for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(q[a], p[a]) << "corner " << v.value() << " moved";
  }
}

TEST(OptimizeMesh, CylinderBoundaryStaysOnTheAnalyticSurface) {
  const HexMesh input = fixtures::perturb_interior(fixtures::cylinder(8, 6, 1.5), 0.12, 11);
  const OptimizeResult r = optimize_mesh(input);
  EXPECT_EQ(r.report.inverted, 0);
  EXPECT_GT(r.report.min_scaled_jacobian, r.report.min_scaled_jacobian_before);
  const HexTopology& t = input.topology();
  // The input surface is the polyhedral boundary; its facets sag below the circle by at most
  // 1 - cos(π/16) for 32 boundary edges around.
  const double sag = 1.0 - std::cos(M_PI / 16.0);
  for (VertexId v : t.boundary_vertices()) {
    const auto p = input.point(v), q = r.mesh.point(v);
    const double rin = std::hypot(p[0], p[1]);
    if (std::abs(rin - 1.0) < 1e-12) {  // on the mantle
      EXPECT_LE(std::abs(std::hypot(q[0], q[1]) - 1.0), sag + 1e-9) << "vertex " << v.value();
    } else {  // on a cap
      EXPECT_NEAR(q[2], p[2], 1e-9) << "vertex " << v.value();
    }
  }
}

TEST(OptimizeMesh, PublishedLivesuInputReachesThePublishedMinimum) {
  const std::string dir = std::string(HXS_SHARED_DATA_DIR) + "/hex/livesu2015_edgecone/";
  const HexMesh in = read_hex_mesh(dir + "block_in.mesh").mesh;
  const HexMesh published = read_hex_mesh(dir + "block_out.mesh").mesh;
  const OptimizeResult r = optimize_mesh(in);
  EXPECT_EQ(r.report.inverted, 0);
  EXPECT_GE(r.report.min_scaled_jacobian, min_sj(published));
  EXPECT_LT(r.report.hausdorff_relative, 0.02);
}

TEST(OptimizeMesh, SameResultForAnyThreadCount) {
  const HexMesh tangled = fixtures::perturb_interior(fixtures::grid(5, 5, 5), 0.8, 7);
  OptimizeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  EXPECT_EQ(optimize_mesh(tangled, one).mesh.coordinates(), optimize_mesh(tangled, two).mesh.coordinates());
}

TEST(OptimizeMesh, CancelledByTheProgressCallback) {
  const HexMesh tangled = fixtures::perturb_interior(fixtures::grid(5, 5, 5), 0.8, 7);
  OptimizeOptions o;
  int calls = 0;
  o.progress = Progress([&calls](double, const char*) { return ++calls > 3; });
  try {
    optimize_mesh(tangled, o);
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
}

TEST(OptimizeMesh, RefusesBadInput) {
  auto code_of = [](const HexMesh& m, const OptimizeOptions& o) {
    try {
      optimize_mesh(m, o);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::Internal;
  };
  EXPECT_EQ(code_of(HexMesh(), {}), ErrorCode::InvalidMesh);
  // Two cubes sharing only an edge: a non-manifold edge.
  const HexMesh cube = fixtures::unit_cube();
  const std::vector<double>& c = cube.coordinates();
  std::vector<double> xyz = c;
  for (int v = 0; v < 8; ++v) {
    xyz.insert(xyz.end(), {c[3 * v] + 1.0, c[3 * v + 1] + 1.0, c[3 * v + 2]});
  }
  // Second cube's vertices 8..15; make it share the first cube's edge 2-6 (x=1, y=1).
  std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7};
  std::vector<int64_t> second = {8, 9, 10, 11, 12, 13, 14, 15};
  second[0] = 2;  // (1,1,0)
  second[4] = 6;  // (1,1,1)
  hexes.insert(hexes.end(), second.begin(), second.end());
  EXPECT_EQ(code_of(HexMesh(xyz, hexes), {}), ErrorCode::InvalidMesh);
  OptimizeOptions bad;
  bad.max_iterations = 0;
  EXPECT_EQ(code_of(fixtures::grid(2, 2, 2), bad), ErrorCode::InvalidArgument);
  bad = {};
  bad.feature_angle_degrees = 0;
  EXPECT_EQ(code_of(fixtures::grid(2, 2, 2), bad), ErrorCode::InvalidArgument);
}

TEST(OptimizeMesh, InputIsNotModified) {
  const HexMesh tangled = fixtures::perturb_interior(fixtures::grid(4, 4, 4), 0.8, 9);
  const std::vector<double> before = tangled.coordinates();
  optimize_mesh(tangled);
  EXPECT_EQ(tangled.coordinates(), before);
}

// Boundary vertices on the surface are not enough: a mesh squeezed onto 70 % of a box (its
// vertices projected onto the box, the far end bare) is pulled back over the whole surface by
// the coverage term (OptimizeOptions::coverage) while it slides; without it the far end stays bare.
TEST(OptimizeMesh, SlidingBoundaryCoversTheWholeSurface) {
  const HexMesh box = fixtures::grid(6, 6, 6);
  SurfaceModelOptions plain;
  plain.detect_features = false;
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(box, plain);
  std::vector<double> xyz = box.coordinates();
  for (size_t v = 0; v < xyz.size(); v += 3) xyz[v] *= 0.7;
  const HexMesh squeezed(std::move(xyz), box.hexes());
  BoundaryConstraints c{std::vector<SurfaceRole>(static_cast<size_t>(squeezed.num_vertices()), SurfaceRole::Interior),
                        std::vector<int32_t>(static_cast<size_t>(squeezed.num_vertices()), -1)};
  for (VertexId v : squeezed.topology().boundary_vertices()) c.roles[static_cast<size_t>(v.value())] = SurfaceRole::Surface;
  const double before = relative_boundary_distance(squeezed, surface);
  ASSERT_GT(before, 0.1);
  // The squeezed grid is untangled, so the default (WhenUntangled) covers too; Never does not.
  for (const CoverageMode mode : {CoverageMode::Always, CoverageMode::WhenUntangled, CoverageMode::Never}) {
    OptimizeOptions o;
    o.boundary = BoundaryMode::Surface;
    o.coverage = mode;
    const OptimizeResult r = optimize_mesh(squeezed, surface, c, o);
    EXPECT_EQ(r.report.inverted, 0);
    if (mode == CoverageMode::Never)
      EXPECT_GT(r.report.hausdorff_relative, 0.5 * before) << "before " << before;
    else
      EXPECT_LT(r.report.hausdorff_relative, 0.5 * before) << "before " << before << " mode " << static_cast<int>(mode);
  }
}

// A hex with a zero-length edge has no scaled Jacobian (Verdict reports 1e30): it is counted
// as inverted, and the mean stays a mean.
TEST(OptimizeMesh, MeasureCountsADegenerateHexAsInverted) {
  const HexMesh degenerate = fixtures::collapsed_cube();
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(fixtures::unit_cube());
  const OptimizeReport r = measure_mesh(degenerate, surface);
  EXPECT_GE(r.inverted, 1);
  EXPECT_LE(r.avg_scaled_jacobian, 1.0);
  EXPECT_LE(r.min_scaled_jacobian, 0.0);
}

TEST(OptimizeMesh, ProgressNeverRunsBackwards) {
  const HexMesh tangled = fixtures::perturb_interior(fixtures::cylinder(6, 4, 2.0), 0.3, 3);
  OptimizeOptions o;
  std::vector<double> seen;
  o.progress = Progress([&seen](double f, const char*) {
    seen.push_back(f);
    return false;
  });
  optimize_mesh(tangled, o);
  ASSERT_FALSE(seen.empty());
  for (size_t i = 1; i < seen.size(); ++i) ASSERT_GE(seen[i], seen[i - 1]) << "report " << i;
  EXPECT_EQ(seen.back(), 1.0);
}

// The final min-SJ polish slides boundary vertices along the surface. With polish_max_distance
// below what the free polish reaches, it is redone with each boundary vertex of an untangled
// hex kept within a tenth of an edge of where the polish found it (raise_min_scaled_jacobian's
// own test checks that bound): the boundary moves less, and the mesh stays untangled.
TEST(OptimizeMesh, PolishSlidesTheBoundaryLessWhenTheDistanceIsBounded) {
  // A 4×4×4 grid of unit edges whose top face has one inner vertex pushed 0.45 along the face:
  // skewed hexes, none inverted; the free polish slides it a good part of the way back.
  std::vector<double> xyz = fixtures::grid(4, 4, 4).coordinates();
  for (size_t v = 0; v < xyz.size(); v += 3)
    if (xyz[v] == 2 && xyz[v + 1] == 2 && xyz[v + 2] == 4) xyz[v] += 0.45;
  const HexMesh input(std::move(xyz), fixtures::grid(4, 4, 4).hexes());
  auto largest_boundary_move = [&](const HexMesh& out) {
    double worst = 0;
    for (VertexId v : input.topology().boundary_vertices()) {
      const auto p = input.point(v), q = out.point(v);
      worst = std::max(worst, std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
    }
    return worst;
  };
  OptimizeOptions o;
  o.boundary = BoundaryMode::Surface;
  o.max_iterations = 1;
  const OptimizeResult free_polish = optimize_mesh(input, o);
  o.polish_max_distance = 1e-9;  // below anything the polish reaches: always redone
  const OptimizeResult bounded = optimize_mesh(input, o);
  const double edge = 1;
  ASSERT_EQ(free_polish.report.inverted_before, 0);
  EXPECT_GT(largest_boundary_move(free_polish.mesh), 0.2 * edge);
  EXPECT_LT(largest_boundary_move(bounded.mesh), largest_boundary_move(free_polish.mesh) - 0.02 * edge);
  EXPECT_EQ(bounded.report.inverted, 0);
  EXPECT_GT(bounded.report.min_scaled_jacobian, free_polish.report.min_scaled_jacobian_before);
}

}  // namespace
}  // namespace hxs
