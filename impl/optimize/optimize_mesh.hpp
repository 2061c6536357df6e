// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "optimize/surface_model.hpp"

namespace hxs {

/// What may happen to boundary vertices.
enum class BoundaryMode : int {
  Fixed = 0,         ///< they do not move
  Surface = 1,       ///< they slide on the input surface
  SurfaceFeatures = 2,  ///< they slide on the surface; feature-curve vertices on their curve; corners fixed
};

/// When the coverage term is on (OptimizeOptions::coverage).
enum class CoverageMode : int { Never = 0, WhenUntangled = 1, Always = 2 };

struct OptimizeOptions {
  BoundaryMode boundary = BoundaryMode::SurfaceFeatures;
  double feature_angle_degrees = 35.0;  ///< for SurfaceFeatures, see SurfaceModelOptions
  int max_iterations = 4000;            ///< L-BFGS iterations in all (≥ 1)
  double time_limit_seconds = 0;        ///< 0 = none; else stop (keeping the best so far) after this
  int threads = 0;                      ///< 0 = all cores; results do not depend on it
  /// While the boundary slides, also tie the surface to the mesh (optimize/surface_coverage.hpp):
  /// each surface sample pulls its closest boundary point, so sliding cannot leave part of the
  /// shape bare. WhenUntangled (default): for an input without inverted hexes — on a tangled
  /// input the surface may be the folded boundary itself, and its folds would pull the mesh in
  /// (Livesu et al.'s block: 0.96 % → 1.77 %). Always: simplify's re-laid candidates.
  CoverageMode coverage = CoverageMode::WhenUntangled;
  /// When > 0: if the final min-SJ polish (which slides boundary vertices along the surface)
  /// would take the boundary distance past this (relative to the diagonal), it is redone with
  /// boundary vertices of untangled hexes kept within a tenth of an edge of where they were.
  /// Surface vertices of hexes the polish finds still inverted may leave the surface by up to
  /// a quarter of this distance (RaiseMinOptions::max_off_surface).
  double polish_max_distance = 0;
  Progress progress;
};

struct OptimizeReport {
  double min_scaled_jacobian_before = 0, avg_scaled_jacobian_before = 0;
  int64_t inverted_before = 0;  ///< hexes with scaled Jacobian ≤ 0
  double min_scaled_jacobian = 0, avg_scaled_jacobian = 0;
  int64_t inverted = 0;
  double hausdorff_relative = 0;  ///< symmetric boundary distance / input bounding-box diagonal
  int64_t iterations = 0;         ///< L-BFGS iterations done
  double seconds = 0;
  bool stopped_by_limit = false;  ///< the iteration or time limit ended it
};

struct OptimizeResult {
  HexMesh mesh;
  OptimizeReport report;
};

/// How each vertex of the mesh to optimise is held, against `surface` (per vertex: role and,
/// for Curve, the surface model's curve id).
struct BoundaryConstraints {
  std::vector<SurfaceRole> roles;
  std::vector<int32_t> curves;
};

/// The report of a mesh as it is (before = after, no iterations): scaled Jacobian statistics
/// and the boundary distance to `surface`.
OptimizeReport measure_mesh(const HexMesh& mesh, const SurfaceModel& surface, int threads = 0);

/// Untangles and improves a hex mesh with the same connectivity, its boundary kept on its own
/// input surface (options.boundary). Stage 1 minimises the foldover-free energy
/// (HexFoldoverFreeEnergy) with Garanzha et al.'s ε schedule until no corner is inverted and
/// the energy settles; boundary vertices are held on tangent planes / lines of the surface,
/// re-projected between rounds, and snapped exactly at the end (then polished with the
/// boundary fixed). Requires a manifold mesh with a closed boundary (Error(InvalidMesh) names
/// the problem otherwise); inverted input is fine. The result may still have inverted hexes
/// (report.inverted > 0) when the mesh cannot be untangled within the limits: callers decide.
/// Each L-BFGS iteration is O(#hexes + #boundary vertices · log #boundary faces).
OptimizeResult optimize_mesh(const HexMesh& mesh, const OptimizeOptions& options = {});

/// The same for a mesh laid over another mesh's surface (remesh, simplify): constraints per
/// vertex of `mesh` against `surface`. options.boundary == Fixed fixes every non-Interior vertex.
OptimizeResult optimize_mesh(const HexMesh& mesh, const SurfaceModel& surface, const BoundaryConstraints& constraints,
                             const OptimizeOptions& options);

}  // namespace hxs
