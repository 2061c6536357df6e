// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "optimize/optimize_mesh.hpp"
#include "optimize/surface_model.hpp"
#include "structure/structure.hpp"

namespace hxs {

struct CorrectionOptions {
  int64_t max_corrections = -1;  ///< p: at most this many; -1 = until no candidate is left
  uint64_t seed = 1;             ///< for configuration choices left open
  double alpha = 1.0;            ///< Eq. 5.2
  double beta = 6.0;             ///< Eq. 5.1
  /// Put the boundary vertices that a correction moves back onto the input's surface (feature
  /// curve vertices onto their curve), with features found as optimize_mesh finds them.
  bool project_boundary = true;
  double feature_angle_degrees = 35.0;
  bool detect_features = true;
  /// Geometric acceptance, checked on each corrected mesh before it is taken (else the next
  /// candidate is tried): at most this boundary distance to the input's surface, relative to its
  /// bounding-box diagonal (0 = no limit), and no more inverted hexes than before.
  double max_boundary_distance = 0.01;
  bool keep_untangled = false;
  Progress progress;
};

/// One correction: which sheet of the structure it was in (ids of that iteration's structure).
struct AppliedCorrection {
  int32_t sheet = -1;
  int64_t components_before = 0, components_after = 0;
  int64_t face_quads = 0, thickness = 0;
  bool entangled = false;
};

struct CorrectionResult {
  HexMesh mesh;          ///< the corrected mesh, at the input's resolution (less the removed sheets' hexes)
  Structure structure;   ///< its structure
  int64_t candidates = 0;  ///< misalignment candidates of the input
  std::vector<AppliedCorrection> corrections;
  /// With project_boundary: the input's surface, and how each vertex of `mesh` is held on it.
  SurfaceModel surface;
  BoundaryConstraints constraints;
};

/// The alignment loop of dissertation §5.2.1 at the mesh's own resolution: detect the
/// misalignment candidates (find_misalignment_candidates), rank them (W = α·G + N_B',
/// rank_misalignment_candidates), correct the best by its zig-zag face sheet (collapse_sheet),
/// validate the result on the mesh itself (components all cuboids, singularity graph equal to
/// the input's, fewer components; else the next candidate is tried), and repeat until no
/// candidate is left or max_corrections are done. Every correction removes at least one
/// component, so the loop ends after at most |BC| rounds. Throws Error(InvalidMesh) for a mesh
/// that has no hexes or is not manifold; Error(Cancelled) when progress cancels.
CorrectionResult correct_misalignments(const HexMesh& mesh, const CorrectionOptions& options = {});

}  // namespace hxs
