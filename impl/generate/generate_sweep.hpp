// SPDX-License-Identifier: BSD-3-Clause
// The sweep hex-mesher of dissertation ch. 4: the surface refined to the tet size (0.5 % of the
// diagonal) → TetGen tet mesh → harmonic field between the two Dirichlet sets → uniform level
// sets by marching tetrahedra (the end regions are the Dirichlet regions themselves), each
// level's components linked through the volume into a graph of tubes, 2-way splits and merges
// at saddles, and branch tips where components are born or vanish → LSCM flattening and four
// corners per slice (two-endpoint medial-axis rule, else the PCA box) → corner chains per tube,
// matched and SVDSA-smoothed, the single tube at each junction taking its corners from the two
// branches → integer cell counts per tube that agree at every junction → per layer slice the
// five-patch grid through its mean-value square map, the inner quad from the boundary distance
// field → hexes stacked along tubes and joined at junctions through saddle-patch walls →
// Laplacian smoothing, padding where an end is smooth and the unpadded mesh's minimum scaled
// Jacobian is below 0.2, the local min-SJ polish and the project optimiser → where the boundary
// misses the input by more than 1 %, boundary vertices pulled onto the missed points
// (cover_surface) → checks. A sweep without junctions has five base-complex components (before padding).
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
/// other extrema — or an explicit resolution for a sweep with junctions), Unsupported (an n-way
/// junction in one slab, or junctions whose corners cannot be lined up),
/// NotConverged (the result would be invalid or inverted, or its boundary farther from the
/// surface than options.max_hausdorff_relative; never returned as success),
/// Cancelled (progress).
SweepResult generate_sweep(const TriangleSurface& surface, const SweepOptions& options, const Progress& progress = {});

}  // namespace hxs
