// SPDX-License-Identifier: BSD-3-Clause
// The min-SJ polish: it raises the minimum, and with max_boundary_slide it keeps the boundary
// vertices of untangled hexes near where they were (a vertex sliding far along the surface
// leaves part of it uncovered).
#include "optimize/raise_min_scaled_jacobian.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/hex_topology.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "optimize/surface_model.hpp"

namespace hxs {
namespace {

struct Sheared {
  HexMesh grid = fixtures::grid(4, 4, 4);  // unit edges
  std::vector<double> xyz;
  std::vector<SurfaceRole> roles;
  std::vector<int32_t> curves;
  int64_t moved = -1;  // the boundary vertex pushed along its face
};

// A 4×4×4 grid whose top face has one inner vertex pushed 0.45 along the face: its hexes are
// skewed but not inverted, and moving that vertex back along the surface restores them.
Sheared sheared() {
  Sheared s;
  s.xyz = s.grid.coordinates();
  const int64_t nv = s.grid.num_vertices();
  s.roles.assign(static_cast<size_t>(nv), SurfaceRole::Interior);
  s.curves.assign(static_cast<size_t>(nv), -1);
  for (VertexId v : s.grid.topology().boundary_vertices()) s.roles[static_cast<size_t>(v.value())] = SurfaceRole::Surface;
  for (int64_t v = 0; v < nv; ++v)
    if (s.xyz[3 * v] == 2 && s.xyz[3 * v + 1] == 2 && s.xyz[3 * v + 2] == 4) s.moved = v;
  s.xyz[3 * s.moved] += 0.45;
  return s;
}

double min_sj(const std::vector<double>& xyz, const HexMesh& grid) {
  double m = 1;
  for (int64_t h = 0; h < grid.num_hexes(); ++h) {
    Point3 p[8];
    for (int c = 0; c < 8; ++c)
      for (int a = 0; a < 3; ++a) p[c][a] = xyz[3 * grid.hexes()[8 * h + c] + a];
    m = std::min(m, hex_scaled_jacobian(p));
  }
  return m;
}

TEST(RaiseMinScaledJacobian, BoundarySlideIsBoundedWhenAsked) {
  SurfaceModelOptions plain;
  plain.detect_features = false;
  for (const double limit : {0.0, 0.1}) {
    Sheared s = sheared();
    const SurfaceModel surface = SurfaceModel::from_hex_boundary(s.grid, plain);
    const double before = min_sj(s.xyz, s.grid);
    ASSERT_GT(before, 0);
    std::vector<double> x = s.xyz;
    RaiseMinOptions o;
    o.max_boundary_slide = limit;
    raise_min_scaled_jacobian(x, s.grid.hexes(), s.roles, s.curves, surface, o);
    EXPECT_GE(min_sj(x, s.grid), before) << limit;
    const double slide = std::hypot(x[3 * s.moved] - s.xyz[3 * s.moved], x[3 * s.moved + 1] - s.xyz[3 * s.moved + 1]);
    EXPECT_NEAR(x[3 * s.moved + 2], 4.0, 1e-12) << "stays on its face";
    if (limit == 0) {
      EXPECT_GT(slide, 0.3) << "unbounded, the vertex goes most of the way back";
    } else {
      // Local size is the mean of its edges, at most 1.5 here.
      double worst = 0;
      for (int64_t v = 0; v < s.grid.num_vertices(); ++v)
        if (s.roles[static_cast<size_t>(v)] == SurfaceRole::Surface)
          worst = std::max(worst, std::hypot(x[3 * v] - s.xyz[3 * v], x[3 * v + 1] - s.xyz[3 * v + 1], x[3 * v + 2] - s.xyz[3 * v + 2]));
      EXPECT_LE(worst, limit * 1.5) << "bounded slide";
      EXPECT_GT(slide, 0.05) << "but it still slides a little";
    }
  }
}

// A cube folded at its edge x = z = 1: that edge lies on the plane x + z = 1 with the top and
// side quads, so the hex is flat there; pushed a little further in, it is inverted. Every
// vertex is a surface vertex of the folded shape, and sliding on the surface keeps the fold:
// only a move off the surface (max_off_surface) untangles the hex.
TEST(RaiseMinScaledJacobian, OffSurfaceMovesFreeAHexTheSurfacePinsInverted) {
  const HexMesh cube = fixtures::unit_cube();
  std::vector<double> folded = cube.coordinates();
  std::vector<int64_t> fold;
  for (size_t v = 0; v < folded.size() / 3; ++v)
    if (folded[3 * v] == 1.0 && folded[3 * v + 2] == 1.0) folded[3 * v] = folded[3 * v + 2] = 0.5, fold.push_back(static_cast<int64_t>(v));
  ASSERT_EQ(fold.size(), 2u);
  SurfaceModelOptions plain;
  plain.detect_features = false;
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(HexMesh(folded, cube.hexes()), plain);
  std::vector<double> inverted = folded;
  for (int64_t v : fold) inverted[3 * v] -= 0.02, inverted[3 * v + 2] -= 0.02;  // into the volume
  const std::vector<SurfaceRole> roles(8, SurfaceRole::Surface);
  const std::vector<int32_t> curves(8, -1);
  ASSERT_LT(min_sj(inverted, cube), 0.0);
  RaiseMinOptions on_surface;
  std::vector<double> slid = inverted;
  raise_min_scaled_jacobian(slid, cube.hexes(), roles, curves, surface, on_surface);
  EXPECT_LE(min_sj(slid, cube), 1e-9);
  RaiseMinOptions off;
  off.max_off_surface = 0.05;
  std::vector<double> freed = inverted;
  raise_min_scaled_jacobian(freed, cube.hexes(), roles, curves, surface, off);
  EXPECT_GT(min_sj(freed, cube), 0.0);
  for (size_t v = 0; v < 8; ++v)
    EXPECT_LE(surface.distance({freed[3 * v], freed[3 * v + 1], freed[3 * v + 2]}), 0.05 + 1e-12) << "vertex " << v;
}

// A corner whose three edges lie (almost) in the surface's tangent plane, as at a hex with
// three boundary quads on a smooth part of a surface: sliding cannot lift it, a bounded move
// along the normal can. The other vertices are held (as corners), so only the apex can act.
TEST(RaiseMinScaledJacobian, LiftingANearlyFlatSurfaceCornerRaisesItsMinimum) {
  const HexMesh cube = fixtures::unit_cube();
  std::vector<double> flat = cube.coordinates();
  int64_t apex = -1;
  for (size_t v = 0; v < flat.size() / 3; ++v)
    if (flat[3 * v] == 1.0 && flat[3 * v + 1] == 1.0 && flat[3 * v + 2] == 1.0) apex = static_cast<int64_t>(v);
  ASSERT_GE(apex, 0);
  // Onto the plane x + y + z = 2 of its three neighbours, and a little beyond it.
  for (int a = 0; a < 3; ++a) flat[3 * apex + a] = 2.0 / 3.0 + 0.004;
  SurfaceModelOptions plain;
  plain.detect_features = false;
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(HexMesh(flat, cube.hexes()), plain);
  std::vector<SurfaceRole> roles(8, SurfaceRole::Corner);
  roles[static_cast<size_t>(apex)] = SurfaceRole::Surface;
  const std::vector<int32_t> curves(8, -1);
  const double start = min_sj(flat, cube);
  ASSERT_GT(start, 0.0);
  ASSERT_LT(start, 0.05);
  std::vector<double> slid = flat;
  raise_min_scaled_jacobian(slid, cube.hexes(), roles, curves, surface, RaiseMinOptions());
  RaiseMinOptions lift;
  lift.lift_below = 0.15;
  lift.lift_share = 0.1;
  std::vector<double> lifted = flat;
  raise_min_scaled_jacobian(lifted, cube.hexes(), roles, curves, surface, lift);
  EXPECT_GT(min_sj(lifted, cube), min_sj(slid, cube) + 0.05) << "start " << start;
  // Edges here are at most √2 long (the local size a vertex takes is its edges' mean ≤ √2).
  for (size_t v = 0; v < 8; ++v)
    EXPECT_LE(surface.distance({lifted[3 * v], lifted[3 * v + 1], lifted[3 * v + 2]}), 0.1 * std::sqrt(2.0) + 1e-12) << "vertex " << v;
}

}  // namespace
}  // namespace hxs
