// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/surface_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace hxs
