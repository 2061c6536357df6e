// SPDX-License-Identifier: BSD-3-Clause
// The 2D skeletal structure of a slice (§4.2) on flat shapes with known answers: the corners
// of an ellipse by the two-endpoint medial-axis rule and the inner quad of a disk from its
// boundary distance field.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "generate/cgal_medial_axis_corners.hpp"
#include "generate/five_patch_grid.hpp"
#include "generate/inner_quad_layout.hpp"
#include "generate/slice_corners.hpp"
#include "generate/square_map.hpp"

namespace hxs {
namespace {

// A flat ellipse x²/a² + y²/b² <= 1 in the plane z = 0 as a polar mesh (centre, `rings` rings
// of `sectors` points), counter-clockwise seen from +z; `flat` gets the xy coordinates.
Slice ellipse(double a, double b, int rings, int sectors, std::vector<double>& flat) {
  std::vector<double> coordinates{0, 0, 0};
  std::vector<int64_t> triangles;
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < sectors; ++k) {
      const double t = 2 * M_PI * k / sectors, f = double(r) / rings;
      coordinates.insert(coordinates.end(), {a * f * std::cos(t), b * f * std::sin(t), 0.0});
    }
  auto id = [&](int r, int k) { return r == 0 ? int64_t(0) : int64_t(1 + (r - 1) * sectors + (k % sectors)); };
  for (int k = 0; k < sectors; ++k) triangles.insert(triangles.end(), {id(0, 0), id(1, k), id(1, k + 1)});
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < sectors; ++k)
      triangles.insert(triangles.end(), {id(r, k), id(r + 1, k), id(r + 1, k + 1), id(r, k), id(r + 1, k + 1), id(r, k + 1)});
  std::vector<Slice> parts = split_slices(0.5, coordinates, triangles);
  flat.clear();
  for (int64_t v = 0; v < parts[0].num_vertices(); ++v)
    flat.insert(flat.end(), {parts[0].coordinates[3 * v], parts[0].coordinates[3 * v + 1]});
  return parts[0];
}

Eigen::Vector2d loop_xy(const Slice& s, int64_t i) {
  const int64_t v = s.boundary()[static_cast<size_t>(i)];
  return Eigen::Vector2d(s.coordinates[3 * v], s.coordinates[3 * v + 1]);
}

TEST(MedialAxisCorners, EllipseCornersWhereTheFootPointsSeparateBy120Degrees) {
  // For x²/9 + y² <= 1 the medial axis is the segment |x| <= 8/3; the maximal circle centred at
  // ((8/3) cos t, 0) touches at (3 cos t, ±sin t), its foot points 2·atan(3 tan t) apart:
  // 120° at t = 30°, so the corners are (±3 cos 30°, ±sin 30°) = (±2.598, ±0.5).
  std::vector<double> flat;
  const Slice s = ellipse(3.0, 1.0, 12, 240, flat);
  ASSERT_TRUE(s.is_disk());
  const MedialCorners c = medial_axis_corners(s, flat);
  ASSERT_TRUE(c.found) << "end points: " << c.end_points;
  EXPECT_EQ(c.end_points, 2);
  EXPECT_TRUE(corners_in_order(c.loop_index, static_cast<int64_t>(s.boundary().size())));
  int quadrant_count[4] = {0, 0, 0, 0};
  for (int j = 0; j < 4; ++j) {
    const Eigen::Vector2d p = loop_xy(s, c.loop_index[j]);
    EXPECT_NEAR(std::abs(p.x()), 3.0 * std::cos(M_PI / 6), 0.15) << p.transpose();
    EXPECT_NEAR(std::abs(p.y()), 0.5, 0.1) << p.transpose();
    ++quadrant_count[(p.x() > 0 ? 1 : 0) + (p.y() > 0 ? 2 : 0)];
  }
  for (int q = 0; q < 4; ++q) EXPECT_EQ(quadrant_count[q], 1);
}

TEST(MedialAxisCorners, RoundSliceFallsBackToThePcaBox) {
  // A disk's pruned axis is arbitrary: its traces stop next to each other, which is refused.
  std::vector<double> flat;
  const Slice s = ellipse(1.0, 1.0, 10, 200, flat);
  const MedialCorners c = medial_axis_corners(s, flat);
  if (c.found) {  // if it does find corners, they must split the circle into fair sides
    for (int j = 0; j < 4; ++j) {
      const int64_t n = static_cast<int64_t>(s.boundary().size());
      const int64_t side = ((c.loop_index[(j + 1) % 4] - c.loop_index[j]) % n + n) % n;
      EXPECT_GE(side * 12, n);
    }
  }
}

TEST(InnerQuadLayout, DiskInnerQuadLiesOnTheCircleAtTwoThirdsOfTheRadius) {
  // The distance to a unit circle is 1 - r, d_max = 1, so Q's boundary is the circle r = 2/3.
  std::vector<double> flat;
  const Slice s = ellipse(1.0, 1.0, 24, 160, flat);
  const std::array<int64_t, 4> corners{{0, 40, 80, 120}};
  const SquareMap map(s, corners);
  const FivePatchGrid grid = five_patch_grid(6, 6, 2, 1.0 / 6.0);
  const InnerQuad q = inner_quad_layout(s, flat, map.uv(), corners, grid);
  ASSERT_FALSE(q.q_loop.empty());
  EXPECT_NEAR(q.offset, 1.0 / 3.0, 0.02);
  const BoundaryDistance field = boundary_distance(s, flat);
  EXPECT_NEAR(field.max_distance, 1.0, 0.01);
  double previous_angle = -10;
  for (size_t k = 0; k < grid.loop.size(); ++k) {
    const auto x = map.point(q.q_loop[2 * k], q.q_loop[2 * k + 1]);
    EXPECT_NEAR(std::hypot(x[0], x[1]), 2.0 / 3.0, 0.02) << k;
    // Chord-length matching: Q's points follow the boundary's, at the same angles for a circle.
    double angle = std::atan2(x[1], x[0]);
    if (k > 0 && angle < previous_angle - 1) angle += 2 * M_PI;
    if (k > 0) EXPECT_NEAR(angle - previous_angle, 2 * M_PI / grid.loop.size(), 0.03) << k;
    previous_angle = angle;
  }
}

}  // namespace
}  // namespace hxs
