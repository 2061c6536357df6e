// SPDX-License-Identifier: BSD-3-Clause
// The sweep hex-mesher of dissertation ch. 4, stage 1 (shapes whose level sets are single
// disks): TetGen tet mesh → harmonic field between the two Dirichlet sets → uniform level sets
// by marching tetrahedra (the end caps are the Dirichlet regions themselves) → LSCM flattening
// and four PCA-box corners per slice → corner chains matched and SVDSA-smoothed → per-slice
// mean-value map to the unit square carrying the five-patch skeletal structure → quads stacked
// into hexes between layers chosen at uniform arc length → constrained Laplacian smoothing and,
// where a corner is poor, the project optimiser (impl/optimize) → checks.
// Result: five base-complex components for a sweep without branching.
#pragma once
#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "core/triangle_surface.hpp"
#include "generate/sweep_options.hpp"

namespace hxs {

struct SweepResult {
  HexMesh mesh;
  SweepReport report;
};

/// Throws Error: InvalidMesh (open, non-manifold, self-intersecting surface, naming which),
/// InvalidArgument (bad options, extrema whose slices are not disks — the message suggests
/// other extrema), Unsupported (a level set that branches: bifurcations are stage 2),
/// NotConverged (the result would be invalid or inverted, or its boundary farther from the
/// surface than options.max_hausdorff_relative; never returned as success),
/// Cancelled (progress).
SweepResult generate_sweep(const TriangleSurface& surface, const SweepOptions& options, const Progress& progress = {});

}  // namespace hxs
