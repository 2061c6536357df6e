// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "optimize/optimize_mesh.hpp"
#include "param/remesh.hpp"

namespace hxs {

struct AlignOptions {
  int64_t max_corrections = -1;  ///< p; -1 = until no misalignment candidate is left
  uint64_t seed = 1;             ///< configuration choices left open by the constraints
  /// Corrections that take the boundary further than this from the input's surface (relative
  /// to its diagonal; 0 = no limit) are not made (CorrectionOptions::max_boundary_distance).
  double max_boundary_distance = 0.01;
  /// The re-parameterisation and optimisation that follow (§5.3): target_hexes is N_H, 0 = the
  /// input's hex count; its surface fields are set by align_mesh (the input's surface), and its
  /// progress is not used (`progress` below covers the whole operation).
  RemeshOptions remesh;
  Progress progress;
};

struct AlignReport {
  int64_t candidates = 0;   ///< misalignment candidates detected in the input
  int64_t corrections = 0;  ///< corrected
  int64_t components_before = 0, components_after = 0;      ///< |BC| of the input and of the result
  int64_t singular_edges_before = 0, singular_edges_after = 0;
  bool singularity_graph_unchanged = false;  ///< the result's graph equals the input's
  int64_t hexes = 0;
  /// before = the re-parameterised mesh, after = the result; hausdorff_relative against the
  /// input's boundary.
  OptimizeReport quality;
  double seconds = 0;
};

struct AlignResult {
  HexMesh mesh;
  AlignReport report;
};

/// Aligns the singularities of a hex mesh (dissertation ch. 5): corrects misalignment
/// candidates at the input's resolution (correct_misalignments), then re-parameterises the
/// corrected mesh over its base-complex to about N_H hexes and optimises it with its boundary
/// on the surface (param's remesh, §5.3), and measures the result against the input: its
/// base-complex and singularity graph extracted anew, scaled Jacobian, and the boundary
/// distance to the input's surface. Errors: Error(InvalidMesh) for an empty or non-manifold
/// mesh or one whose components are not all topological cubes (it cannot be re-parameterised),
/// Error(InvalidArgument) for options out of range, Error(Cancelled).
AlignResult align_mesh(const HexMesh& mesh, const AlignOptions& options = {});

}  // namespace hxs
