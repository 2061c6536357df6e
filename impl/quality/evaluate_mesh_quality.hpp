// SPDX-License-Identifier: BSD-3-Clause
// Mesh quality per dissertation Table 3.1: every Verdict metric's minimum, maximum and average
// over the hexes, with the hexes attaining the extremes, and from them the table's 38
// statistics (quality/quality_statistic.hpp). One fused pass over the hexes (plus a light one
// for the reference volume), multi-threaded, deterministic.
#pragma once
#include <array>
#include <cstdint>

#include "core/hex_mesh.hpp"
#include "core/ids.hpp"
#include "quality/hex_metric.hpp"
#include "quality/quality_options.hpp"

namespace hxs {

struct MetricSummary {
  double min = 0;   ///< smallest value (NaN values are skipped, as vtkMeshQuality does)
  double max = 0;   ///< largest value
  double mean = 0;  ///< plain average over all hexes (NaN if a value is NaN)
  HexId min_hex;    ///< the first hex with the smallest value; invalid if none
  HexId max_hex;    ///< the first hex with the largest value; invalid if none
  int64_t num_degenerate = 0;  ///< hexes whose value is a degenerate outcome (is_degenerate_value)
};

struct QualityReport {
  int64_t num_hexes = 0;
  double reference_volume = 0;  ///< of the size metrics
  std::array<MetricSummary, kNumHexMetrics> metrics;  ///< indexed by HexMetric

  const MetricSummary& summary(HexMetric metric) const { return metrics[static_cast<size_t>(metric)]; }
  /// Statistic `index` (0..37) of Table 3.1, and the hex attaining it (invalid for averages).
  double statistic(int index) const;
  HexId statistic_hex(int index) const;
};

/// Throws Error(Cancelled) when the progress callback cancels.
QualityReport evaluate_mesh_quality(const HexMesh& mesh, const QualityOptions& options = {});

}  // namespace hxs
