// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/progress.hpp"
#include "optimize/surface_model.hpp"

namespace hxs {

/// Scaled Jacobian of one hex as Verdict defines it: the minimum over the 8 corner tripods and
/// the centre's principal axes of det[a, b, c] / (|a||b||c|). corners: 8 points, VTK order.
double hex_scaled_jacobian(const Point3 (&corners)[8]);

struct RaiseMinOptions {
  int max_sweeps = 40;         ///< passes over the worst region
  double band = 0.05;          ///< a sweep works on hexes within `band` of the current minimum
  int max_worst_hexes = 2000;  ///< at most this many hexes per sweep (the worst first)
  /// When > 0, a surface or curve vertex of untangled hexes stays within this many local edge
  /// lengths of where it was when the polish began (untangling moves are not limited): sliding
  /// keeps every vertex on the surface, but a vertex sliding off a bump leaves it uncovered.
  double max_boundary_slide = 0;
  /// When > 0 (a distance, in the coordinates' units): a surface vertex of a hex that is still
  /// inverted may also move along the normal and leave the surface by up to this much. A hex
  /// pinned inverted by its surface vertices (simplify's re-laid candidates: one boundary quad,
  /// SJ −0.02) is freed at a bounded cost in boundary distance.
  double max_off_surface = 0;
  /// When > 0: a surface vertex whose hexes' minimum is still below `lift_below` (but
  /// positive) may leave the surface along the normal by up to `lift_share` of its local edge
  /// length. A hex with three boundary quads on a smooth part of the surface has a corner
  /// whose three edges all lie in the tangent plane (scaled Jacobian 0 while on the surface);
  /// lifting that corner by a few percent of an edge gives it ≈ 2.6 × that share.
  double lift_below = 0;
  double lift_share = 0;
  Progress progress;
};

/// Local min–max polish after global optimisation, in the spirit of Livesu et al. 2015's
/// per-vertex rectification: vertices of the worst hexes move (free ones in 3D, surface ones in
/// their tangent plane, curve ones along their curve, then projected back; corners never) by
/// pattern search with shrinking steps, a move kept only when it raises the minimum scaled
/// Jacobian of the hexes around the vertex. Gauss–Seidel in ascending vertex order, so the
/// result is deterministic. Never lowers the mesh's minimum. coordinates: #vertices × 3, in
/// place; hexes: #hexes × 8.
void raise_min_scaled_jacobian(std::vector<double>& coordinates, const std::vector<int64_t>& hexes,
                               const std::vector<SurfaceRole>& roles, const std::vector<int32_t>& curves,
                               const SurfaceModel& surface, const RaiseMinOptions& options);

}  // namespace hxs
