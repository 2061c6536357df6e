// SPDX-License-Identifier: BSD-3-Clause
#include "generate/generate_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/validate_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "generate/surface_tree.hpp"
#include "fixtures/surface_fixtures.hpp"
#include "impl/generate/branching_surfaces.hpp"

namespace hxs {
namespace {

SweepExtremum cap_at(double x, double y, double z, double radius) {
  SweepExtremum e;
  e.points.push_back({{x, y, z}});
  e.radius = radius;
  return e;
}

void print_report(const SweepReport& rep, const char* name) {
  std::printf("%s: hexes %lld components %lld junctions %lld padded %d SJ min %.3f avg %.3f hausdorff %.4f total %.1fs\n",
              name, (long long)rep.hexes, (long long)rep.components, (long long)rep.junctions, int(rep.padded),
              rep.min_scaled_jacobian, rep.avg_scaled_jacobian, rep.hausdorff_relative, rep.seconds_total);
}

// Valid, one closed boundary close to the input, and the quality goal of issue 12.
void expect_valid_close_mesh(const SweepResult& r) {
  const ValidationReport v = validate_mesh(r.mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.boundary_components, 1);
  EXPECT_EQ(r.report.hexes, r.mesh.num_hexes());
  EXPECT_GT(r.report.min_scaled_jacobian, 0.2);
  EXPECT_GT(r.report.avg_scaled_jacobian, 0.85);
  EXPECT_LT(r.report.hausdorff_relative, 0.01);
}

void expect_good_sweep(const SweepResult& r, const char* name) {
  const SweepReport& rep = r.report;
  std::printf("%s: hexes %lld components %lld SJ min %.3f avg %.3f hausdorff %.4f  tet %.2fs harmonic %.2fs "
              "slicing %.2fs corners %.2fs param %.2fs smooth %.2fs checks %.2fs total %.2fs\n",
              name, (long long)rep.hexes, (long long)rep.components, rep.min_scaled_jacobian, rep.avg_scaled_jacobian,
              rep.hausdorff_relative, rep.seconds_tetrahedralize, rep.seconds_harmonic, rep.seconds_slicing,
              rep.seconds_corners, rep.seconds_parameterize, rep.seconds_smoothing, rep.seconds_checks,
              rep.seconds_total);
  const ValidationReport v = validate_mesh(r.mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.boundary_components, 1);
  EXPECT_EQ(v.genus, 0);
  EXPECT_EQ(rep.components, 5);
  EXPECT_GT(rep.min_scaled_jacobian, 0.2);
  EXPECT_GT(rep.avg_scaled_jacobian, 0.85);
  EXPECT_LT(rep.hausdorff_relative, 0.01);
  EXPECT_EQ(rep.hexes, r.mesh.num_hexes());
}

TEST(GenerateSweep, CylinderDefaultExtremaGivesFiveComponents) {
  SweepOptions o;
  o.edge_fraction = 0.02;
  o.target_hexes = 3000;  // the CI budget: smoothing time grows with the hex count
  const SweepResult r = generate_sweep(fixtures::cylinder(6.0), o);
  expect_good_sweep(r, "cylinder");
}

TEST(GenerateSweep, UTubeWithUserExtremaGivesFiveComponents) {
  SweepOptions o;
  o.edge_fraction = 0.015;
  o.target_hexes = 3000;  // the CI budget: smoothing time grows with the hex count
  o.minimum = cap_at(-1.5, 0, 2.0, 0.505);
  o.maximum = cap_at(1.5, 0, 2.0, 0.505);
  const SweepResult r = generate_sweep(fixtures::u_tube(), o);
  expect_good_sweep(r, "u_tube");
}

TEST(GenerateSweep, OpenTorusGivesFiveComponents) {
  SweepOptions o;
  o.edge_fraction = 0.015;
  o.target_hexes = 3000;  // the CI budget: smoothing time grows with the hex count
  const double end = 300.0 * M_PI / 180.0;
  o.minimum = cap_at(2.0, 0, 0, 0.605);
  o.maximum = cap_at(2.0 * std::cos(end), 2.0 * std::sin(end), 0, 0.605);
  const SweepResult r = generate_sweep(fixtures::open_torus(), o);
  expect_good_sweep(r, "open_torus");
}

TEST(GenerateSweep, YTubeSplitsOnceAtItsSaddle) {
  // A stem from z = -2.5 forking into two arms: one split (§4.3.1), three tubes, the wall
  // between the arms. The rounded ends' rims are smooth, but unpadded the minimum scaled
  // Jacobian already reaches 0.2, so padding "auto" leaves it off (padded, 50 components).
  SweepOptions o;
  o.edge_fraction = 0.02;
  o.target_hexes = 3000;  // the CI budget: smoothing time grows with the hex count
  o.minimum = cap_at(0, 0, -2.5, 0.3);
  const double tip = 1 + 0.45 / std::hypot(1.5, 1.8);
  o.maximum = cap_at(-1.5 * tip, 0, 1.8 * tip, 0.3);
  o.maximum.points.push_back({{1.5 * tip, 0, 1.8 * tip}});
  const SweepResult r = generate_sweep(fixtures::y_tube(), o);
  print_report(r.report, "y_tube");
  expect_valid_close_mesh(r);
  EXPECT_EQ(r.report.junctions, 1);
  EXPECT_FALSE(r.report.padded);
  EXPECT_EQ(validate_mesh(r.mesh).genus, 0);
  // More than a single sweep's 5 components, no more than Table 4.1's bunny (one split, 18).
  EXPECT_GT(r.report.components, 5);
  EXPECT_LE(r.report.components, 18);
}

TEST(GenerateSweep, YTubeWithResolutionIsRefused) {
  SweepOptions o;
  o.edge_fraction = 0.04;
  o.resolution = {{4, 4, 8}};
  o.minimum = cap_at(0, 0, -2.5, 0.3);
  const double tip = 1 + 0.45 / std::hypot(1.5, 1.8);
  o.maximum = cap_at(-1.5 * tip, 0, 1.8 * tip, 0.3);
  o.maximum.points.push_back({{1.5 * tip, 0, 1.8 * tip}});
  try {
    generate_sweep(fixtures::y_tube(0.1), o);
    FAIL() << "an explicit resolution was accepted for a branching sweep";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("junctions"), std::string::npos) << e.what();
  }
}

// The closed surfaces of ../shared/data: skipped when the data is absent.
bool shared_surface(const char* name, TriangleSurface& out) {
  const std::string path = std::string(HXS_SHARED_DATA_DIR) + "/surf/" + name;
  if (!std::ifstream(path).good()) return false;
  out = read_triangle_surface(path);
  return true;
}

TEST(GenerateSweep, SharedSphereIsPaddedAndMeetsTheQualityGoal) {
  // Stage 1 left min SJ 0.039 here: the end regions' rims lie on the smooth sphere.
  TriangleSurface sphere;
  if (!shared_surface("cinolib_sphere_coarse.obj", sphere)) GTEST_SKIP() << "shared data absent";
  SweepOptions o;
  o.edge_fraction = 0.02;
  const SweepResult r = generate_sweep(sphere, o);
  print_report(r.report, "sphere");
  expect_valid_close_mesh(r);
  EXPECT_TRUE(r.report.padded);
  EXPECT_EQ(r.report.junctions, 0);
  // Five sweep components and one padding component per base-complex patch of the boundary.
  EXPECT_EQ(r.report.components, 19);
}

TEST(GenerateSweep, SharedTorusSplitsAndMerges) {
  // Default extrema on the flat torus: the ends of its principal axis; the level sets split at
  // one inner saddle and merge at the other.
  TriangleSurface torus;
  if (!shared_surface("cinolib_torus.obj", torus)) GTEST_SKIP() << "shared data absent";
  SweepOptions o;
  o.edge_fraction = 0.02;
  const SweepResult r = generate_sweep(torus, o);
  print_report(r.report, "torus");
  expect_valid_close_mesh(r);
  EXPECT_EQ(r.report.junctions, 2);
  EXPECT_EQ(validate_mesh(r.mesh).genus, 1);
}

// §4.5's bunny design, the whole base to both ear tips, under the default 5 % distance limit.
// The base region is wide and curved and its first layer thin: with its smooth rim free on the
// surface, smoothing slid the rim and the cap across the base, the boundary cut the base's far
// end (x ≈ -0.07) by 7 % of the diagonal and hexes inverted there (refused).
TEST(GenerateSweep, SharedBunnyBaseToEarsCoversItsBase) {
  TriangleSurface bunny;
  if (!shared_surface("libigl_bunny.off", bunny)) GTEST_SKIP() << "shared data absent";
  SweepOptions o;
  o.edge_fraction = 0.01;
  o.target_hexes = 4000;
  o.minimum.use_plane = true, o.minimum.plane_point = {{0, 0.04, 0}}, o.minimum.plane_normal = {{0, -1, 0}};
  o.maximum = cap_at(-0.0167, 0.1874, -0.0212, 0.008);
  o.maximum.points.push_back({{-0.0616, 0.1711, -0.062}});
  const SweepResult r = generate_sweep(bunny, o);
  print_report(r.report, "bunny base to ears");
  const ValidationReport v = validate_mesh(r.mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.boundary_components, 1);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.2);
  // The tail and the front paws' tips, bumps narrower than a cell, left it 3.2 % away before
  // cover_surface pulled boundary vertices onto them (1.8 % here).
  EXPECT_LT(r.report.hausdorff_relative, 0.025);
  EXPECT_EQ(r.report.junctions, 1);
  // Every surface vertex of the base region near the mesh's boundary.
  const HexTopology& t = r.mesh.topology();
  std::vector<int64_t> triangles;
  for (const QuadId q : t.boundary_quads()) {
    const auto c = t.quad_vertices(q);
    triangles.insert(triangles.end(), {c[0].value(), c[1].value(), c[2].value(), c[0].value(), c[2].value(), c[3].value()});
  }
  const SurfaceTree boundary(r.mesh.coordinates(), triangles);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int64_t i = 0; i < bunny.num_vertices(); ++i)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], bunny.coordinates[3 * i + d]), hi[d] = std::max(hi[d], bunny.coordinates[3 * i + d]);
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  double farthest = 0;
  for (int64_t i = 0; i < bunny.num_vertices(); ++i) {
    const Eigen::Vector3d p(bunny.coordinates[3 * i], bunny.coordinates[3 * i + 1], bunny.coordinates[3 * i + 2]);
    if (p.y() <= 0.04) farthest = std::max(farthest, boundary.distance(p));
  }
  std::printf("base region to the mesh boundary: %.4f of the diagonal\n", farthest / diagonal);
  EXPECT_LT(farthest / diagonal, 0.02);  // 2.2 % before cover_surface
}

TEST(GenerateSweep, ResolutionIsHonoured) {
  SweepOptions o;
  o.edge_fraction = 0.03;
  o.resolution = {{4, 6, 10}};
  const SweepResult r = generate_sweep(fixtures::cylinder(4.0), o);
  // nR = round((4 + 6) / 8) = 1: per layer 4·6 + 2·1·(4 + 6) quads.
  EXPECT_EQ(r.report.hexes, 10 * (4 * 6 + 2 * (4 + 6)));
  EXPECT_EQ(r.report.components, 5);
  EXPECT_GT(r.report.min_scaled_jacobian, 0.2);
}

TEST(GenerateSweep, RefusesAResultFartherThanTheDistanceLimit) {
  SweepOptions o;
  o.edge_fraction = 0.03;
  o.resolution = {{4, 4, 6}};
  o.max_hausdorff_relative = 1e-9;  // no faceted mesh is this close to a cylinder
  try {
    generate_sweep(fixtures::cylinder(4.0), o);
    FAIL() << "the distance limit was not applied";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotConverged);
    EXPECT_NE(std::string(e.what()).find("of the diagonal away"), std::string::npos) << e.what();
  }
}

TEST(GenerateSweep, RefusesOpenSurface) {
  TriangleSurface s = fixtures::cylinder(3.0, 16, 10);
  s.triangles.resize(s.triangles.size() - 3);
  try {
    generate_sweep(s, SweepOptions{});
    FAIL() << "an open surface was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("open surface"), std::string::npos) << e.what();
  }
}

TEST(GenerateSweep, RefusesNonManifoldSurface) {
  TriangleSurface s = fixtures::cylinder(3.0, 16, 10);
  const int64_t n = s.num_vertices();
  // A fin: one extra triangle on an existing edge makes that edge belong to three triangles.
  for (int d = 0; d < 3; ++d) s.coordinates.push_back(5.0);
  s.triangles.insert(s.triangles.end(), {s.triangles[0], s.triangles[1], n});
  try {
    generate_sweep(s, SweepOptions{});
    FAIL() << "a non-manifold surface was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("non-manifold"), std::string::npos) << e.what();
  }
}

TEST(GenerateSweep, RefusesASurfaceInTwoParts) {
  TriangleSurface a = fixtures::cylinder(3.0, 16, 10), b = fixtures::cylinder(3.0, 16, 10);
  const int64_t n = a.num_vertices();
  for (size_t i = 0; i < b.coordinates.size(); i += 3)
    a.coordinates.insert(a.coordinates.end(), {b.coordinates[i] + 5.0, b.coordinates[i + 1], b.coordinates[i + 2]});
  for (int64_t id : b.triangles) a.triangles.push_back(id + n);
  try {
    generate_sweep(a, SweepOptions{});
    FAIL() << "a surface in two parts was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("2 separate parts"), std::string::npos) << e.what();
  }
}

TEST(GenerateSweep, RefusesSelfIntersectingSurface) {
  // One closed, manifold surface whose side vertex (ring 5, angle 0) is pushed through the
  // opposite wall: its triangles pierce the surface.
  TriangleSurface a = fixtures::cylinder(3.0, 16, 10);
  a.coordinates[3 * (5 * 16)] = -1.5;
  SweepOptions o;
  o.edge_fraction = 0.05;
  try {
    generate_sweep(a, o);
    FAIL() << "a self-intersecting surface was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("self-intersecting"), std::string::npos) << e.what();
  }
}

TEST(GenerateSweep, RefusesNonDiskSlicesWithAMessage) {
  // A torus lying flat, swept bottom to top: the bottom region is an annulus, not a disk.
  SweepOptions o;
  o.edge_fraction = 0.03;
  o.minimum.use_plane = true;
  o.minimum.plane_point = {{0, 0, -0.55}};
  o.minimum.plane_normal = {{0, 0, -1}};
  o.maximum.use_plane = true;
  o.maximum.plane_point = {{0, 0, 0.55}};
  o.maximum.plane_normal = {{0, 0, 1}};
  try {
    generate_sweep(fixtures::torus(), o);
    FAIL() << "non-disk slices were accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a disk"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("other extrema"), std::string::npos) << e.what();
  }
}

TEST(GenerateSweep, RejectsBadOptions) {
  SweepOptions o;
  o.slices = 2;
  EXPECT_THROW(generate_sweep(fixtures::cylinder(3.0, 16, 10), o), Error);
  o = SweepOptions{};
  o.resolution = {{3, 0, 2}};
  EXPECT_THROW(generate_sweep(fixtures::cylinder(3.0, 16, 10), o), Error);
  o = SweepOptions{};
  o.minimum.vertex_ids = {0};
  EXPECT_THROW(generate_sweep(fixtures::cylinder(3.0, 16, 10), o), Error);  // maximum missing
  o.maximum.vertex_ids = {1000000};
  EXPECT_THROW(generate_sweep(fixtures::cylinder(3.0, 16, 10), o), Error);  // out of range
}

}  // namespace
}  // namespace hxs
