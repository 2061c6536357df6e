// SPDX-License-Identifier: BSD-3-Clause
#include "quality/metric_scale.hpp"

#include <cmath>

namespace hxs {

void scale_hex_block(HexCornerBlock& block, int exponent) {
  for (int c = 0; c < 8; ++c)
    for (int l = 0; l < kHexBlockLanes; ++l) {
      block.x[c][l] = std::ldexp(block.x[c][l], exponent);
      block.y[c][l] = std::ldexp(block.y[c][l], exponent);
      block.z[c][l] = std::ldexp(block.z[c][l], exponent);
    }
}

double unscale_metric(double value, int dimension, int exponent) {
  if (dimension == 0 || exponent == 0) return value;
  const double v = std::ldexp(value, -dimension * exponent);
  return dimension == 3 ? verdict_clamp(v) : v;
}

void unscale_hex_block(HexValueBlock& values, int exponent) {
  if (exponent == 0) return;
  for (int l = 0; l < kHexBlockLanes; ++l) {
    for (HexMetric m : {HexMetric::Volume, HexMetric::Jacobian}) {
      double& v = values.value[static_cast<int>(m)][l];
      v = unscale_metric(v, 3, exponent);
    }
    double& d = values.value[static_cast<int>(HexMetric::Dimension)][l];
    d = unscale_metric(d, 1, exponent);
  }
}

}  // namespace hxs
