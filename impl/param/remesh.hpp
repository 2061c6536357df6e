// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "optimize/optimize_mesh.hpp"

namespace hxs {

struct RemeshOptions {
  int64_t target_hexes = 0;  ///< N_H; 0 = the input's hex count
  BoundaryMode boundary = BoundaryMode::SurfaceFeatures;  ///< for the final optimisation
  double feature_angle_degrees = 35.0;
  bool optimize = true;       ///< run the constrained optimiser on the re-sampled mesh
  int max_iterations = 4000;  ///< optimiser budget (L-BFGS iterations)
  double time_limit_seconds = 0;
  int threads = 0;
  Progress progress;
  /// Optional: the surface to hold the boundary on and measure it against instead of the
  /// input's own boundary (align passes the surface of the mesh it started from), with how each
  /// input vertex is held on it (one role and curve per input vertex). Both or neither.
  const SurfaceModel* surface = nullptr;
  const BoundaryConstraints* surface_constraints = nullptr;
};

struct RemeshReport {
  int64_t hexes = 0;
  int64_t components_before = 0, components_after = 0;
  OptimizeReport quality;  ///< before = the re-sampled mesh, after = the result
  double seconds = 0;
};

struct RemeshResult {
  HexMesh mesh;
  RemeshReport report;
};

/// Changes a structured mesh's resolution keeping its base-complex (dissertation §5.3):
/// extract the structure, choose one layer count per base-complex sheet for about N_H hexes
/// (sheet_layer_counts), re-sample every component conformingly (resample_base_complex), then
/// untangle and optimise with the boundary on the input's surface — feature-curve vertices on
/// their curves, corners fixed (optimize_mesh). Needs a manifold mesh whose components are all
/// topological cubes (Error(InvalidMesh) names the first that is not). The result's
/// base-complex has the input's counts (reported as components_after, from a fresh extraction).
RemeshResult remesh(const HexMesh& mesh, const RemeshOptions& options = {});

}  // namespace hxs
