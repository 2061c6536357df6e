// SPDX-License-Identifier: BSD-3-Clause
#include "generate/cover_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/hex_topology.hpp"
#include "fixtures/mesh_fixtures.hpp"

namespace hxs {
namespace {

// The closed boundary of the box [0, 4] × [0, 4] × [0, 2], each face a grid of 0.5-squares cut
// into triangles, the top face's vertex (2, 2) raised by `bump`: a tent narrower than the
// hexes' unit cells, which a grid of those cells' boundary misses.
TriangleSurface bumped_box(double bump) {
  TriangleSurface s;
  const double size[3] = {4, 4, 2};
  // Faces as (fixed axis, its value, the two running axes in counter-clockwise order from outside).
  const int faces[6][4] = {{2, 1, 0, 1}, {2, 0, 1, 0}, {0, 1, 1, 2}, {0, 0, 2, 1}, {1, 1, 2, 0}, {1, 0, 0, 2}};
  for (const auto& f : faces) {
    const int axis = f[0], a = f[2], b = f[3];
    const int na = static_cast<int>(2 * size[a]), nb = static_cast<int>(2 * size[b]);
    const int64_t first = s.num_vertices();
    for (int j = 0; j <= nb; ++j)
      for (int i = 0; i <= na; ++i) {
        double p[3];
        p[axis] = f[1] ? size[axis] : 0.0, p[a] = 0.5 * i, p[b] = 0.5 * j;
        if (axis == 2 && f[1] && p[0] == 2 && p[1] == 2) p[2] += bump;
        s.coordinates.insert(s.coordinates.end(), p, p + 3);
      }
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < na; ++i) {
        const int64_t v = first + j * (na + 1) + i;
        s.triangles.insert(s.triangles.end(), {v, v + 1, v + na + 2, v, v + na + 2, v + na + 1});
      }
  }
  // Vertices on the box's edges are repeated per face: merge them (the surface is closed).
  std::vector<int64_t> id(static_cast<size_t>(s.num_vertices()));
  TriangleSurface merged;
  for (int64_t v = 0; v < s.num_vertices(); ++v) {
    id[v] = -1;
    for (int64_t w = 0; w < merged.num_vertices() && id[v] < 0; ++w)
      if (merged.coordinates[3 * w] == s.coordinates[3 * v] && merged.coordinates[3 * w + 1] == s.coordinates[3 * v + 1] &&
          merged.coordinates[3 * w + 2] == s.coordinates[3 * v + 2])
        id[v] = w;
    if (id[v] < 0) {
      id[v] = merged.num_vertices();
      merged.coordinates.insert(merged.coordinates.end(), &s.coordinates[3 * v], &s.coordinates[3 * v] + 3);
    }
  }
  for (int64_t t : s.triangles) merged.triangles.push_back(id[t]);
  return merged;
}

double farthest_input_vertex(const std::vector<double>& c, const HexMesh& mesh, const TriangleSurface& surface) {
  const HexTopology& topo = mesh.topology();
  std::vector<int64_t> t;
  for (QuadId q : topo.boundary_quads()) {
    const auto v = topo.quad_vertices(q);
    t.insert(t.end(), {v[0].value(), v[1].value(), v[2].value(), v[0].value(), v[2].value(), v[3].value()});
  }
  const SurfaceTree boundary(c, t);
  double d = 0;
  for (int64_t v = 0; v < surface.num_vertices(); ++v)
    d = std::max(d, boundary.distance(Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * v])));
  return d;
}

TEST(CoverSurface, PullsTheBoundaryOntoABumpItMissed) {
  const TriangleSurface surface = bumped_box(0.4);
  const SurfaceTree tree(surface.coordinates, surface.triangles);
  const HexMesh grid = fixtures::grid(4, 4, 2);
  std::vector<double> c = grid.coordinates();
  std::vector<SmoothKind> kinds(static_cast<size_t>(grid.num_vertices()), SmoothKind::Interior);
  for (VertexId v : grid.topology().boundary_vertices()) kinds[v.value()] = SmoothKind::Surface;
  const double missed = farthest_input_vertex(c, grid, surface);
  ASSERT_NEAR(missed, 0.4, 1e-12);  // the premise: the tent's tip, straight above a grid vertex
  const CoverResult r = cover_surface(c, grid.hexes(), kinds, surface, tree, 0.1, 0.3, 8);
  EXPECT_NEAR(r.before, missed, 1e-12);
  EXPECT_GT(r.moved, 0);
  const double now = farthest_input_vertex(c, grid, surface);
  EXPECT_NEAR(r.after, now, 1e-12);
  EXPECT_LT(now, 0.5 * missed);
  for (size_t h = 0; h < grid.hexes().size() / 8; ++h) EXPECT_GE(min_corner_scaled_jacobian(c, &grid.hexes()[8 * h]), 0.3);
}

TEST(CoverSurface, FixedVerticesAndCoveredSurfacesStay) {
  for (const bool fixed : {false, true}) {
    const TriangleSurface surface = bumped_box(fixed ? 0.4 : 0.0);
    const SurfaceTree tree(surface.coordinates, surface.triangles);
    const HexMesh grid = fixtures::grid(4, 4, 2);
    std::vector<double> c = grid.coordinates();
    // With the bump, every boundary vertex Fixed: nothing may move; without it nothing needs to.
    std::vector<SmoothKind> kinds(static_cast<size_t>(grid.num_vertices()), SmoothKind::Interior);
    for (VertexId v : grid.topology().boundary_vertices()) kinds[v.value()] = fixed ? SmoothKind::Fixed : SmoothKind::Surface;
    const CoverResult r = cover_surface(c, grid.hexes(), kinds, surface, tree, 0.1, 0.3, 8);
    EXPECT_EQ(r.moved, 0);
    EXPECT_EQ(c, grid.coordinates());
  }
}

}  // namespace
}  // namespace hxs
