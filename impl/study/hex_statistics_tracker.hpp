// SPDX-License-Identifier: BSD-3-Clause
// The 38 statistics of Table 3.1 of a mesh whose vertices move, kept up to date per hex:
// Algorithm 4's trials move the 8 vertices of one hex (level 1) or many interior vertices
// (level 2), and only the hexes around moved vertices need the metric kernel again.
//
// Bit for bit the statistics of evaluate_mesh_quality() on the same coordinates: the per-hex
// values come from the same kernel, the averages are summed over the per-hex arrays in the
// order of its fused pass (chunks of kQualityChunkHexes, in each its 8 lane sums, then the
// partial block), the extremes are the first values attaining them in hex order, and the size
// metrics' reference volume is the hex-order mean of the volumes. A sum cannot be updated by
// subtracting an old value and adding the new one with the same bits, so every update still
// sums (and scans) the per-hex arrays: O(#hexes) additions and comparisons instead of
// O(#hexes) kernel evaluations. Coordinates whose extent lies outside the metric scaling window
// (quality/metric_scale.hpp) are evaluated by evaluate_mesh_quality() itself.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "quality/hex_metric.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/quality_statistic.hpp"

namespace hxs {

class HexStatisticsTracker {
 public:
  using Statistics = std::array<double, kNumQualityStatistics>;

  /// `mesh` gives the connectivity and vertex-to-hex incidence (its coordinates are not used
  /// after reset()); it must outlive the tracker. Builds the mesh's topology if not yet built.
  explicit HexStatisticsTracker(const HexMesh& mesh);

  /// Evaluates every hex at `xyz` (#vertices × 3); forgets the undo state.
  void reset(const std::vector<double>& xyz);
  /// `xyz` differs from the coordinates of the last reset() or update() at most at the vertices
  /// `moved`: re-evaluates their hexes and the statistics (all hexes after coordinates outside
  /// the scaling window, whose per-hex values were not kept). One level of undo is kept.
  void update(const std::vector<double>& xyz, const std::vector<int64_t>& moved) {
    begin_update();
    end_update(xyz, moved);
  }
  /// The same in two steps, for a caller that has already run the kernel on some of the hexes
  /// (the level-2 inversion checks): between them set_hex() gives a hex's values at the new
  /// coordinates (evaluate_hex_block() on unscaled corners, any reference determinant: the
  /// size metrics are formed here), forget_hex() withdraws them; end_update() evaluates the
  /// hexes of `moved` that have none.
  /// `most_hexes`: the update will touch most hexes, so the undo state is a copy of all values
  /// (one memcpy instead of a save per hex).
  void begin_update(bool most_hexes = false);
  void set_hex(int64_t hex, const HexValueBlock& values, int lane);
  void forget_hex(int64_t hex);
  void end_update(const std::vector<double>& xyz, const std::vector<int64_t>& moved);
  /// Back to the state before the last update(); only once per update().
  void revert();

  /// The statistics (quality_statistic_info order) of the current coordinates.
  const Statistics& statistics() const { return statistics_; }

 private:
  void evaluate_hexes(const std::vector<double>& xyz, const std::vector<int64_t>& hexes, bool keep_undo);
  void save_undo(size_t hex);
  void summarise();
  // Outside the metric scaling window (or with no hexes) the kernel sees scaled corners: the
  // statistics then come from a full evaluation and the per-hex values go stale. Returns
  // whether it did that.
  bool evaluated_in_full(const std::vector<double>& xyz);

  const HexMesh* mesh_;
  int64_t num_hexes_ = 0;
  // Metric-major per-hex values (value_[m * #hexes + h]) and the corner-Jacobian sums from
  // which the size metrics follow for any reference volume.
  std::vector<double> value_, det_sum_;
  // False while the statistics came from evaluate_mesh_quality() (scaled coordinates): the
  // per-hex arrays are then those of an earlier state and the next update() redoes them all.
  bool per_hex_valid_ = false;
  Statistics statistics_{};

  // The undo state of the last update(): the hexes it overwrote and their earlier values.
  std::vector<int64_t> undo_hexes_;
  std::vector<double> undo_values_;  // kNumHexMetrics + 1 per hex of undo_hexes_
  bool undo_all_ = false;            // begin_update(true): the copies below instead
  std::vector<double> undo_value_all_, undo_det_sum_all_;
  bool undo_valid_ = false, undo_per_hex_valid_ = false;
  Statistics undo_statistics_{};

  // Per hex, the stamp of the last update() that saved its undo values (touched_), that has its
  // values (fresh_), that listed it for evaluation (listed_): no clearing between updates.
  std::vector<uint32_t> touched_, fresh_, listed_;
  uint32_t stamp_ = 0;
};

}  // namespace hxs
