// SPDX-License-Identifier: BSD-3-Clause
// All 19 Verdict metrics of one hexahedron given by its corners: the pure per-element form of
// the fused kernel (quality/hex_metric_kernel.hpp), with the same bits.
#pragma once
#include <array>

#include "quality/hex_metric.hpp"

namespace hxs {

/// Corners in VTK_HEXAHEDRON order (core/hex_reference.hpp), xyz each.
using HexCorners = std::array<std::array<double, 3>, 8>;

struct HexMetricValues {
  std::array<double, kNumHexMetrics> value;  ///< indexed by HexMetric
  /// Verdict's 1e30 sentinel entered the (mean) aspect Frobenius through a corner Jacobian
  /// <= 1e-30 (hidden in the value by Verdict's division by 3 or 24).
  bool frobenius_sentinel;
};

/// `reference_volume` is the size metrics' reference (for a mesh: mean_hex_volume()); the size
/// metrics are 0 when it is 0, as in Verdict.
HexMetricValues evaluate_hex_metrics(const HexCorners& corners, double reference_volume);

/// True when `value` of `metric` is one of Verdict's degenerate-element outcomes: a +-1e30
/// sentinel or clamp, a value that is not finite (dimension, distortion of a flat hex), or for
/// the aspect Frobenius metrics a sentinel hidden in the mean (`frobenius_sentinel`).
bool is_degenerate_value(HexMetric metric, double value, bool frobenius_sentinel);

}  // namespace hxs
