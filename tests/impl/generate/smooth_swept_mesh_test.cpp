// SPDX-License-Identifier: BSD-3-Clause
#include "generate/smooth_swept_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/mesh_fixtures.hpp"
#include "generate/surface_tree.hpp"

namespace hxs {
namespace {

// The boundary of the box [0, 4] × [0, 4] × [0, 1] as 12 triangles.
SurfaceTree box_surface() {
  std::vector<double> c;
  for (int k = 0; k < 8; ++k) c.insert(c.end(), {k & 1 ? 4.0 : 0.0, k & 2 ? 4.0 : 0.0, k & 4 ? 1.0 : 0.0});
  const std::vector<int64_t> t = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                  2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return SurfaceTree(c, t);
}

// A 4 × 4 × 1 slab whose bottom face is an end region: its inner cap vertices pulled towards the
// middle, as a stretched cap grid leaves them. Free on the surface, the bottom rim follows them
// off the box's edges; as Rim vertices it stays on the rim loop and the boundary keeps the box.
TEST(SmoothSweptMesh, RimVerticesStayOnTheirRim) {
  for (const bool with_rim : {false, true}) {
    const HexMesh grid = fixtures::grid(4, 4, 1);
    std::vector<double> c = grid.coordinates();
    const int64_t nv = grid.num_vertices();
    std::vector<SmoothKind> kinds(static_cast<size_t>(nv), SmoothKind::Surface);
    RimCurves rims;
    rims.loops.push_back({0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0});
    rims.of_vertex.assign(static_cast<size_t>(nv), -1);
    for (int64_t v = 0; v < nv; ++v) {
      const double x = c[3 * v], y = c[3 * v + 1], z = c[3 * v + 2];
      const bool rim = z == 0 && (x == 0 || x == 4 || y == 0 || y == 4);
      if (rim && with_rim) kinds[v] = SmoothKind::Rim, rims.of_vertex[v] = 0;
      if (z == 0 && !rim) c[3 * v] = 2 + 0.5 * (x - 2), c[3 * v + 1] = 2 + 0.5 * (y - 2);
    }
    smooth_swept_mesh(c, grid.hexes(), kinds, box_surface(), 50, rims);
    double farthest = 0;  // of a bottom rim vertex from the rim loop
    for (int64_t v = 0; v < nv; ++v) {
      const double x = grid.coordinates()[3 * v], y = grid.coordinates()[3 * v + 1], z = grid.coordinates()[3 * v + 2];
      if (z != 0 || !(x == 0 || x == 4 || y == 0 || y == 4)) continue;
      const Eigen::Vector3d p(c[3 * v], c[3 * v + 1], c[3 * v + 2]);
      farthest = std::max(farthest, (rims.closest_point(0, p) - p).norm());
    }
    if (with_rim) EXPECT_LT(farthest, 1e-12);
    else EXPECT_GT(farthest, 0.01);  // the test's premise: a free rim does slide inwards
    for (size_t h = 0; h < grid.hexes().size() / 8; ++h) EXPECT_GT(min_corner_scaled_jacobian(c, &grid.hexes()[8 * h]), 0.0);
  }
}

TEST(SmoothSweptMesh, RimClosestPointIsOnTheClosedLoop) {
  RimCurves rims;
  rims.loops.push_back({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  const Eigen::Vector3d q = rims.closest_point(0, Eigen::Vector3d(-0.5, 0.25, 2.0));  // nearest: the closing edge
  EXPECT_NEAR(q.x(), 0.0, 1e-15);
  EXPECT_NEAR(q.y(), 0.25, 1e-15);
  EXPECT_NEAR(q.z(), 0.0, 1e-15);
}

}  // namespace
}  // namespace hxs
