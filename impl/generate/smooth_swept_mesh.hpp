// SPDX-License-Identifier: BSD-3-Clause
// Constrained Laplacian smoothing of a hex mesh (§4.4, "Laplacian smoothing on both the
// interior and exterior vertices"): interior vertices move to the mean of their edge
// neighbours, surface vertices to the mean of their surface neighbours projected back onto the
// input surface, rim vertices (the smooth rim of an end region) along that rim to the middle of
// their rim neighbours by arc length (a mean projected back would slide off the rim's bends), fixed vertices (feature curves) stay. A move is kept only if the smallest
// corner scaled Jacobian of the vertex's hexes stays at least min(its old value, 0.5), so the
// mesh's minimum never drops below min(initial minimum, 0.5). It is the cheap first pass;
// generate_sweep() follows it with the project optimiser (optimize_mesh) where needed.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "generate/surface_tree.hpp"

namespace hxs {

enum class SmoothKind : uint8_t { Interior = 0, Surface = 1, Fixed = 2, Rim = 3 };

/// The rims of the end regions (closed polylines on the surface, #points × 3 each) and per
/// vertex the rim a Rim vertex slides on. Left free on the surface, a rim slides off a wide end
/// region's far side (the first layer is much thinner than the cap's quads) and the boundary
/// then cuts the corner there.
struct RimCurves {
  std::vector<std::vector<double>> loops;
  std::vector<int32_t> of_vertex;  ///< per vertex: index into loops, or -1

  /// The point of closed polyline `loop` nearest to p.
  Eigen::Vector3d closest_point(int32_t loop, const Eigen::Vector3d& p) const { return at(loop, parameter(loop, p)); }
  /// Arc length from the loop's first point to its point nearest to p, in [0, length).
  double parameter(int32_t loop, const Eigen::Vector3d& p) const;
  /// The point at arc length t (taken modulo the loop's length).
  Eigen::Vector3d at(int32_t loop, double t) const;
  double length(int32_t loop) const;
};

/// coordinates: #vertices × 3 (updated); hexes: #hexes × 8 (VTK order); kinds: per vertex.
/// Gauss–Seidel sweeps in vertex order, at most `iterations`, fewer when nothing moves.
/// `max_slide` > 0: a boundary vertex of untangled hexes stays within that many of its mean
/// edge lengths (at the start) of its position in `anchor` (the first vertices), or of its
/// start when `anchor` is empty.
void smooth_swept_mesh(std::vector<double>& coordinates, const std::vector<int64_t>& hexes,
                       const std::vector<SmoothKind>& kinds, const SurfaceTree& surface, int64_t iterations,
                       const RimCurves& rims = {}, double max_slide = 0, const std::vector<double>& anchor = {});

/// The smallest of the 8 corner scaled Jacobians of hex h (Verdict's corner terms).
double min_corner_scaled_jacobian(const std::vector<double>& coordinates, const int64_t* hex);

}  // namespace hxs
