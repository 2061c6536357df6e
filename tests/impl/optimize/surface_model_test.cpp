// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/surface_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/shape_fixtures.hpp"

namespace hxs {
namespace {

// The box's 12 edges are creases (the faces beyond are parallel to the faces at the edge):
// kept whatever share a crease must carry.
TEST(SurfaceModel, BoxEdgesAreCreasesForAnyCreaseShare) {
  for (double share : {0.0, 0.45, 0.9}) {
    SurfaceModelOptions o;
    o.min_crease_share = share;
    const SurfaceModel m = SurfaceModel::from_hex_boundary(fixtures::grid(3, 3, 3), o);
    EXPECT_EQ(m.num_curves(), 12) << "share " << share;
    EXPECT_EQ(m.num_corners(), 8) << "share " << share;
    EXPECT_EQ(m.feature_edges().size(), 12u * 3u) << "share " << share;
  }
}

// A cylinder meshed with 8 quads around bends 45° at each edge along its wall, more than the
// feature angle, but evenly: a curved surface, not a crease. Its two rims are creases.
TEST(SurfaceModel, EvenBendOfACoarseCylinderWallIsNoFeature) {
  const HexMesh cylinder = fixtures::cylinder(2, 3, 1.5);
  auto count = [&](double share) {
    SurfaceModelOptions o;
    o.min_crease_share = share;
    const SurfaceModel m = SurfaceModel::from_hex_boundary(cylinder, o);
    int wall = 0, rim = 0;
    for (const auto& e : m.feature_edges()) {
      const auto p = cylinder.point(VertexId(e.a)), q = cylinder.point(VertexId(e.b));
      if (std::abs(p[0] - q[0]) < 1e-12 && std::abs(p[1] - q[1]) < 1e-12) ++wall;
      else if (std::abs(p[2] - q[2]) < 1e-12) ++rim;
    }
    return std::make_pair(wall, rim);
  };
  const auto by_angle = count(0.0), by_crease = count(0.45);
  EXPECT_GT(by_angle.first, 0);  // the angle alone calls the wall's edges sharp
  EXPECT_EQ(by_crease.first, 0);
  EXPECT_EQ(by_angle.second, 16);  // 8 edges around each rim
  EXPECT_EQ(by_crease.second, 16);
}

// The cached projection is the tree's answer bit for bit, for points walking in steps shorter
// and longer than the reach, near the surface, far from it and exactly on its vertices (ties).
TEST(SurfaceModel, NearbyTrianglesProjectExactlyAsTheTree) {
  const HexMesh ball = fixtures::tet_subdivided_ball(2);
  const SurfaceModel m = SurfaceModel::from_hex_boundary(ball);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto& xyz = m.coordinates();
  const double reach = 0.01 * m.diagonal();
  int scanned = 0;
  for (int walk = 0; walk < 40; ++walk) {
    SurfaceModel::NearbyTriangles nearby;
    const int64_t start = static_cast<int64_t>(rng() % (xyz.size() / 3));
    Point3 p = {xyz[3 * start], xyz[3 * start + 1], xyz[3 * start + 2]};
    const double step = (walk % 4 == 0 ? 0.3 : walk % 4 == 1 ? 0.01 : 0.002) * m.diagonal();
    for (int k = 0; k < 200; ++k) {
      const bool within = nearby.reach >= 0 && std::hypot(p[0] - nearby.centre[0], p[1] - nearby.centre[1],
                                                          p[2] - nearby.centre[2]) <= nearby.reach;
      scanned += within;
      const Point3 expected = m.project_to_surface(p);
      const Point3 got = m.project_to_surface(p, nearby, reach);
      ASSERT_EQ(got, expected) << "walk " << walk << " step " << k;
      for (double& c : p) c += step * unit(rng);
    }
  }
  EXPECT_GT(scanned, 2000);  // most short steps were answered from the cache
}

}  // namespace
}  // namespace hxs
