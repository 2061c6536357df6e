// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "optimize/optimize_mesh.hpp"

namespace hxs {

struct SimplifyOptions {
  /// The quality test a candidate must pass after optimisation: no inverted hex, min scaled
  /// Jacobian above this, boundary distance at most max_boundary_distance (relative to the
  /// input's bounding-box diagonal).
  double min_scaled_jacobian = 0.0;
  double max_boundary_distance = 0.01;
  /// Stop removing once the base-complex has at most this many components (0: as far as the
  /// constraints allow) or once this fraction of them is gone (0: no ratio target).
  int64_t target_components = 0;
  double target_ratio = 0;
  /// Upper bound on edge valences after a removal; 0 = 1 + the input's largest (§6.2.3). A
  /// larger bound is the relaxation of Fig. 6.17.
  int64_t max_valence = 0;
  int64_t target_hexes = 0;  ///< element count every state is re-parameterised to; 0 = the input's
  bool features = true;      ///< keep sharp edges and corners (§6.2.4)
  /// Never let a removal merge two feature corners or two feature curves (the 2017 reference's
  /// rule; fewer removals). Off: two merged corners (or curves) become one surface vertex at the
  /// first corner's position (the curves' mean), free to slide, and the quality test's boundary
  /// distance bounds what the merge costs.
  bool strict_features = false;
  double feature_angle_degrees = 35.0;
  int64_t max_removals = 0;        ///< 0 = no limit but the structure's size
  int max_candidates_per_step = 256;  ///< removals tried per step before giving up on the step
  int optimize_iterations = 2000;  ///< L-BFGS budget of each candidate's optimisation
  double optimize_time_limit_seconds = 0;  ///< per candidate, 0 = none
  double time_limit_seconds = 0;  ///< the removal phase stops (keeping what it has) after this; 0 = none
  /// Bytes the stored sequence may use; beyond it only some states are kept and the others are
  /// rebuilt by replaying their removals. 0 = 1 GiB.
  int64_t memory_budget_bytes = 0;
  uint64_t seed = 0;  ///< breaks exact ranking ties (a different seed may pick another of equals)
  int threads = 0;
  Progress progress;
};

/// One optimised candidate of the binary search.
struct SimplifyCandidate {
  int64_t index = 0;  ///< position in the removal sequence (0 = the input)
  int64_t components = 0;
  double min_scaled_jacobian = 0, avg_scaled_jacobian = 0, hausdorff_relative = 0;
  int64_t inverted = 0;
  double laid_min_scaled_jacobian = 0, laid_hausdorff_relative = 0;  ///< the state before optimisation
  bool passed = false;
  std::string reason;  ///< why it failed the test
};

struct SimplifyReport {
  int64_t components_before = 0, components_after = 0;
  int64_t hexes_before = 0, hexes = 0;
  int64_t removals = 0;  ///< |∫|: length of the removal sequence
  int64_t sheet_removals = 0, chord_removals = 0;
  int64_t chosen_index = -1;  ///< |I|: the sequence position returned (-1 when none passed)
  std::vector<int64_t> sequence_components;  ///< |BC| after each removal
  std::vector<SimplifyCandidate> candidates;
  double min_scaled_jacobian_before = 0, avg_scaled_jacobian_before = 0;
  double min_scaled_jacobian = 0, avg_scaled_jacobian = 0, hausdorff_relative = 0;
  int64_t rejected_removals = 0;  ///< candidates skipped because a constraint would break
  bool stopped_by_limit = false;  ///< the time limit ended the removal phase
  bool passed = false;            ///< some candidate passed the quality test
  double seconds = 0;
};

struct SimplifyResult {
  HexMesh mesh;  ///< the chosen candidate, optimised (empty when none passed)
  SimplifyReport report;
};

/// Simplifies the base-complex of a hex mesh (dissertation ch. 6, Fig. 6.7): repeatedly ranks
/// the base-complex sheets (Eq. 6.1–6.8), removes the best regular one — for a tangled or
/// tangent one, a chord at the tangled or tangent region first; chords when no sheet is
/// removable — skipping every removal that would break a hard constraint (§6.2.3) or merge
/// features, and re-parameterises the mesh over its simplified base-complex after each one
/// (§5.3, with boundary vertices projected back onto the input's surface model). Then binary-
/// searches the sequence for the simplest state that passes the quality test after optimisation
/// (optimize_mesh with the input's surface and features). Requires a manifold mesh with a closed
/// boundary (Error(InvalidMesh) names the problem); the input is not modified. Each step is
/// linear in the mesh (structure extraction, collapse, checks, re-sampling) times the candidates
/// it tries; the search optimises O(log |∫|) candidates.
SimplifyResult simplify_mesh(const HexMesh& mesh, const SimplifyOptions& options = {});

}  // namespace hxs
