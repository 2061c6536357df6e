// SPDX-License-Identifier: BSD-3-Clause
// Constrained Laplacian smoothing of a hex mesh (§4.4, "Laplacian smoothing on both the
// interior and exterior vertices"): interior vertices move to the mean of their edge
// neighbours, surface vertices to the mean of their surface neighbours projected back onto the
// input surface, fixed vertices (feature curves) stay. A move is kept only if the smallest
// corner scaled Jacobian of the vertex's hexes stays at least min(its old value, 0.5), so the
// mesh's minimum never drops below min(initial minimum, 0.5). It is the cheap first pass;
// generate_sweep() follows it with the project optimiser (optimize_mesh) where needed.
#pragma once
#include <cstdint>
#include <vector>

#include "generate/surface_tree.hpp"

namespace hxs {

enum class SmoothKind : uint8_t { Interior = 0, Surface = 1, Fixed = 2 };

/// coordinates: #vertices × 3 (updated); hexes: #hexes × 8 (VTK order); kinds: per vertex.
/// Gauss–Seidel sweeps in vertex order, at most `iterations`, fewer when nothing moves.
void smooth_swept_mesh(std::vector<double>& coordinates, const std::vector<int64_t>& hexes,
                       const std::vector<SmoothKind>& kinds, const SurfaceTree& surface, int64_t iterations);

/// The smallest of the 8 corner scaled Jacobians of hex h (Verdict's corner terms).
double min_corner_scaled_jacobian(const std::vector<double>& coordinates, const int64_t* hex);

}  // namespace hxs
