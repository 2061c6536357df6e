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
  /// `moved`: re-evaluates their hexes and the statistics. One level of undo is kept.
  void update(const std::vector<double>& xyz, const std::vector<int64_t>& moved);
  /// Back to the state before the last update(); only once per update().
  void revert();

  /// The statistics (quality_statistic_info order) of the current coordinates.
  const Statistics& statistics() const { return statistics_; }

 private:
  void evaluate_hexes(const std::vector<double>& xyz, const std::vector<int64_t>& hexes, bool keep_undo);
  void summarise();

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
  bool undo_valid_ = false, undo_per_hex_valid_ = false;
  Statistics undo_statistics_{};

  std::vector<uint32_t> mark_;  // per hex: the stamp of the last update() that listed it
  uint32_t stamp_ = 0;
};

}  // namespace hxs
