// SPDX-License-Identifier: BSD-3-Clause
// The last step of §4.4 on a freshly stacked swept mesh: Laplacian smoothing with the boundary
// on the surface, optional padding (pad_boundary) and smoothing again, the local minimum
// scaled Jacobian polish (impl/optimize raise_min_scaled_jacobian), and where a corner is still
// below 0.5 the project optimiser (foldover-free energy, boundary on the input surface, fixed
// rims on their feature curves; once more with its surface coverage term when it had to
// untangle), whose result is kept only when it is at least as good; last, where the boundary
// misses the input by more than 1 % of the diagonal, cover_surface.
#pragma once
#include <cstdint>
#include <vector>

#include "core/triangle_surface.hpp"
#include "generate/smooth_swept_mesh.hpp"
#include "generate/sweep_options.hpp"

namespace hxs {

/// coordinates (#vertices × 3), hexes (#hexes × 8) and kinds (per vertex) are updated in place
/// (padding adds vertices and hexes; `rims` keeps its loops, the new vertices on none). `surface` is the input surface, `diagonal` its bounding
/// box diagonal. Returns whether the mesh was padded.
bool improve_swept_mesh(std::vector<double>& coordinates, std::vector<int64_t>& hexes, std::vector<SmoothKind>& kinds,
                        RimCurves& rims, const TriangleSurface& surface, double diagonal, bool pad, const SweepOptions& options);

}  // namespace hxs
