// SPDX-License-Identifier: BSD-3-Clause
#include "generate/improve_swept_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "core/hex_mesh.hpp"
#include "generate/cover_surface.hpp"
#include "generate/pad_boundary.hpp"
#include "generate/surface_tree.hpp"
#include "optimize/optimize_mesh.hpp"
#include "optimize/raise_min_scaled_jacobian.hpp"
#include "optimize/surface_model.hpp"

namespace hxs {
namespace {

struct Quality {
  double min = 1.0, avg = 0.0;
};

Quality quality(const std::vector<double>& coordinates, const std::vector<int64_t>& hexes) {
  Quality q;
  const size_t n = hexes.size() / 8;
  for (size_t h = 0; h < n; ++h) {
    const double sj = min_corner_scaled_jacobian(coordinates, &hexes[8 * h]);
    q.min = std::min(q.min, sj), q.avg += sj / static_cast<double>(n);
  }
  return q;
}

// Smoothing, padding, polish and optimiser (see the header).
bool improve_quality(std::vector<double>& coordinates, std::vector<int64_t>& hexes, std::vector<SmoothKind>& kinds,
                     RimCurves& rims, const TriangleSurface& surface, const SurfaceTree& tree, double diagonal, bool pad,
                     const SweepOptions& options) {
  // Boundary vertices of untangled hexes slide at most half an edge from where the sweep put
  // them, in the smoothing and the polish (see smooth_swept_mesh.hpp).
  double slide = 0.5;
  const std::vector<double> swept = coordinates;
  smooth_swept_mesh(coordinates, hexes, kinds, tree, options.smoothing_iterations, rims, slide, swept);
  if (pad) {
    // Half of the outer layer becomes the padding layer; smoothing then evens the two out.
    PaddedMesh padded = pad_boundary(HexMesh(coordinates, hexes), 0.4);
    coordinates = std::move(padded.coordinates);
    hexes = std::move(padded.hexes);
    kinds.resize(padded.copy_of.size(), SmoothKind::Interior);
    rims.of_vertex.resize(padded.copy_of.size(), -1);
    smooth_swept_mesh(coordinates, hexes, kinds, tree, options.smoothing_iterations, rims, slide, swept);
  }
  if (quality(coordinates, hexes).min >= 0.5) return pad;
  // Roles for the optimiser: fixed rim vertices on the surface model's feature curve they lie on.
  const SurfaceModel model = SurfaceModel::from_triangles(surface);
  std::vector<SurfaceRole> roles(kinds.size(), SurfaceRole::Interior);
  std::vector<int32_t> curves(kinds.size(), -1);
  for (size_t v = 0; v < kinds.size(); ++v) {
    if (kinds[v] == SmoothKind::Interior) continue;
    roles[v] = SurfaceRole::Surface;
    if (kinds[v] != SmoothKind::Fixed || model.num_curves() == 0) continue;
    const Point3 p{{coordinates[3 * v], coordinates[3 * v + 1], coordinates[3 * v + 2]}};
    double best = 1e-6 * diagonal;
    for (int32_t c = 0; c < static_cast<int32_t>(model.num_curves()); ++c) {
      const Point3 q = model.project_to_curve(c, p);
      const double d = std::sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]));
      if (d <= best) best = d, roles[v] = SurfaceRole::Curve, curves[v] = c;
    }
  }
  RaiseMinOptions polish;
  polish.max_boundary_slide = slide;
  // The cheap local polish first: it lifts the few worst hexes a sweep leaves (rims, caps).
  raise_min_scaled_jacobian(coordinates, hexes, roles, curves, model, polish);
  if (options.optimize_seconds <= 0 || options.optimize_iterations <= 0 || quality(coordinates, hexes).min >= 0.5) return pad;
  OptimizeOptions oo;
  oo.boundary = BoundaryMode::SurfaceFeatures;
  oo.max_iterations = static_cast<int>(options.optimize_iterations);
  oo.time_limit_seconds = options.optimize_seconds;
  oo.threads = options.threads;
  OptimizeResult optimized = optimize_mesh(HexMesh(coordinates, hexes), model, BoundaryConstraints{roles, curves}, oo);
  // Untangling a tangled input runs without the surface coverage term (its folds would pull the
  // mesh in), and the sliding boundary may bare a wide end: once untangled, a second pass with
  // the term pulls the boundary back over the surface.
  if (optimized.report.inverted_before > 0 && optimized.report.inverted == 0) {
    OptimizeResult covered = optimize_mesh(optimized.mesh, model, BoundaryConstraints{roles, curves}, oo);
    if (covered.report.inverted == 0) optimized = std::move(covered);
  }
  // The optimiser may trade the minimum for the average and stop at its time limit before its
  // own polish: polish its result here, then keep it if its minimum is no worse, or if it is
  // still at least 0.3 and the average clearly better.
  if (optimized.report.inverted == 0) {
    std::vector<double> candidate = optimized.mesh.coordinates();
    raise_min_scaled_jacobian(candidate, hexes, roles, curves, model, polish);
    const Quality now = quality(coordinates, hexes), next = quality(candidate, hexes);
    if (next.min >= now.min || (next.min >= std::min(now.min, 0.3) && next.avg > now.avg + 0.01))
      coordinates = std::move(candidate);
  }
  return pad;
}

}  // namespace

bool improve_swept_mesh(std::vector<double>& coordinates, std::vector<int64_t>& hexes, std::vector<SmoothKind>& kinds,
                        RimCurves& rims, const TriangleSurface& surface, double diagonal, bool pad, const SweepOptions& options) {
  const SurfaceTree tree(surface.coordinates, surface.triangles);
  const bool padded = improve_quality(coordinates, hexes, kinds, rims, surface, tree, diagonal, pad, options);
  // Bumps between the grid points (cover_surface.hpp), only where the boundary misses the
  // issue's 1 % goal: input points missed by more than 0.4 % of the diagonal pull a boundary
  // vertex, whose hexes may give up quality down to a corner scaled Jacobian of 0.3 (the
  // bunny's tail and paws). A mesh within the goal keeps its quality.
  const double tolerance = 0.004 * diagonal;
  if (cover_surface(coordinates, hexes, kinds, surface, tree, tolerance, 1.0, 0).before > 0.01 * diagonal)
    cover_surface(coordinates, hexes, kinds, surface, tree, tolerance, 0.3, 8);
  return padded;
}

}  // namespace hxs
