// SPDX-License-Identifier: BSD-3-Clause
// Fitting a boundary back over its surface: a box whose mesh covers only part of it (every
// boundary vertex on the surface, one end of the box left bare) is covered again, its vertices
// stay on the surface, and the interior follows without leaving the box.
#include "param/fit_boundary_to_surface.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/hex_topology.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "optimize/surface_model.hpp"
#include "param/carry_boundary_constraints.hpp"

namespace hxs {
namespace {

// grid(n, n, n) squeezed along x onto [0, squeeze · n]: its boundary lies on the full grid's
// box surface only where x < squeeze · n; the end at x = n is not covered.
HexMesh squeezed(int64_t n, double squeeze) {
  const HexMesh grid = fixtures::grid(n, n, n);
  std::vector<double> xyz = grid.coordinates();
  for (size_t v = 0; v < xyz.size(); v += 3) xyz[v] *= squeeze;
  return HexMesh(std::move(xyz), grid.hexes());
}

TEST(FitBoundaryToSurface, CoversTheBareEndOfABox) {
  const HexMesh box = fixtures::grid(6, 6, 6);
  SurfaceModelOptions plain;
  plain.detect_features = false;  // every boundary vertex slides on the surface
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(box, plain);
  const HexMesh mesh = squeezed(6, 0.7);
  // Its own boundary vertices, held on the box surface as a collapse would leave them.
  BoundaryConstraints c{std::vector<SurfaceRole>(static_cast<size_t>(mesh.num_vertices()), SurfaceRole::Interior),
                        std::vector<int32_t>(static_cast<size_t>(mesh.num_vertices()), -1)};
  for (VertexId v : mesh.topology().boundary_vertices()) c.roles[static_cast<size_t>(v.value())] = SurfaceRole::Surface;
  const HexMesh laid(project_onto_surface(mesh, c, surface), mesh.hexes());
  const double before = relative_boundary_distance(laid, surface);
  ASSERT_GT(before, 0.1);

  const HexMesh fitted(fit_boundary_to_surface(laid, c, surface), mesh.hexes());
  const double after = relative_boundary_distance(fitted, surface);
  EXPECT_LT(after, 0.25 * before) << "before " << before << " after " << after;
  double largest_off = 0, largest_x = 0;
  for (VertexId v : fitted.topology().boundary_vertices()) {
    const auto p = fitted.point(v);
    largest_off = std::max(largest_off, surface.distance({p[0], p[1], p[2]}));
  }
  for (int64_t v = 0; v < fitted.num_vertices(); ++v) largest_x = std::max(largest_x, fitted.point(VertexId(v))[0]);
  EXPECT_LT(largest_off, 1e-9 * surface.diagonal());
  EXPECT_LE(largest_x, 6.0 + 1e-9);  // the interior followed inside the box
  EXPECT_GT(largest_x, 5.0);         // and the mesh reaches the far end again
}

TEST(FitBoundaryToSurface, LeavesACoveringMeshWhereItIs) {
  const HexMesh box = fixtures::grid(4, 4, 4);
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(box);
  const BoundaryConstraints c = source_constraints(surface, box.num_vertices());
  const std::vector<double> fitted = fit_boundary_to_surface(box, c, surface);
  double largest = 0;
  for (size_t i = 0; i < fitted.size(); ++i) largest = std::max(largest, std::abs(fitted[i] - box.coordinates()[i]));
  EXPECT_LT(largest, 1e-9);
}

TEST(FitBoundaryToSurface, RefusesMismatchedConstraints) {
  const HexMesh box = fixtures::grid(2, 2, 2);
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(box);
  EXPECT_ANY_THROW(fit_boundary_to_surface(box, BoundaryConstraints{}, surface));
}

}  // namespace
}  // namespace hxs
