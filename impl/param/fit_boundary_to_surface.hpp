// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <vector>

#include "core/hex_mesh.hpp"
#include "optimize/optimize_mesh.hpp"

namespace hxs {

struct SurfaceFitOptions {
  int iterations = 200;     ///< bound on the boundary iterations
  /// Stop once the largest boundary move has not fallen by 1 % for this many iterations (0:
  /// never). Measured with bench_simplify: the octree bone 2520 → 1131 components in 297 s
  /// running all 200, 2520 → 1003 (min SJ 0.318) in 57 s with 25; bone, rod unchanged in count.
  int plateau_iterations = 25;
  double smoothing = 0.1;   ///< share of each boundary step taken towards its neighbours' mean
  double tolerance = 0.05;  ///< surface samples closer than this many local edge lengths do not pull
  int threads = 0;
};

/// Lays a mesh whose boundary vertices sit on the surface model but do not cover it — after a
/// sheet or chord collapse the merged vertices leave a part of the shape (a bone's end) with no
/// boundary over it — back over the whole surface, as §6.2.2's node-domain re-parameterisation
/// does for the collapsed ring: every sample of the surface pulls its closest boundary point
/// towards itself (optimize/surface_coverage.hpp), boundary vertices relax towards their
/// neighbours' mean (curve vertices along their curve, corners fixed) and are projected back as
/// `constraints` hold them; the interior follows by the harmonic extension of the boundary's
/// displacement (uniform-weight graph Laplacian, conjugate gradients). Returns the coordinates.
/// The result may be tangled where the old interior cannot follow; the optimiser untangles.
/// O(iterations · #boundary · log #surface faces + CG on the interior).
std::vector<double> fit_boundary_to_surface(const HexMesh& mesh, const BoundaryConstraints& constraints,
                                            const SurfaceModel& model, const SurfaceFitOptions& options = {});

}  // namespace hxs
