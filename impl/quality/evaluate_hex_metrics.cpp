// SPDX-License-Identifier: BSD-3-Clause
#include "quality/evaluate_hex_metrics.hpp"

#include <cmath>

#include "quality/hex_metric_kernel.hpp"
#include "quality/metric_scale.hpp"

namespace hxs {

HexMetricValues evaluate_hex_metrics(const HexCorners& corners, double reference_volume) {
  HexCornerBlock block;
  for (int l = 0; l < kHexBlockLanes; ++l)
    for (int c = 0; c < 8; ++c) {
      block.x[c][l] = corners[c][0];
      block.y[c][l] = corners[c][1];
      block.z[c][l] = corners[c][2];
    }
  // Scaled by the hex's own extent when that is outside Verdict's safe window.
  double xyz[24];
  for (int c = 0; c < 8; ++c)
    for (int k = 0; k < 3; ++k) xyz[3 * c + k] = corners[c][k];
  const int exponent = metric_scale_exponent(xyz, 8);
  if (exponent != 0) scale_hex_block(block, exponent);
  HexValueBlock out;
  evaluate_hex_block(block, verdict_reference_determinant(std::ldexp(reference_volume, 3 * exponent)), out);
  unscale_hex_block(out, exponent);
  HexMetricValues result;
  for (int m = 0; m < kNumHexMetrics; ++m) result.value[static_cast<size_t>(m)] = out.value[m][0];
  result.frobenius_sentinel = out.frobenius_sentinel[0] != 0.0;
  return result;
}

bool is_degenerate_value(HexMetric metric, double value, bool frobenius_sentinel) {
  if (!std::isfinite(value) || std::fabs(value) >= kVerdictHuge) return true;
  return frobenius_sentinel && (metric == HexMetric::AspectFrobenius || metric == HexMetric::MeanAspectFrobenius);
}

}  // namespace hxs
