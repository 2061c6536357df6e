// SPDX-License-Identifier: BSD-3-Clause
#include "quality/metric_scale.hpp"

#include <algorithm>
#include <cmath>

namespace hxs {

int metric_scale_exponent(const double* xyz, size_t count) {
  if (count == 0) return 0;
  double lo[3] = {xyz[0], xyz[1], xyz[2]}, hi[3] = {xyz[0], xyz[1], xyz[2]};
  for (size_t i = 1; i < count; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], xyz[3 * i + k]);
      hi[k] = std::max(hi[k], xyz[3 * i + k]);
    }
  // Halved, so that an extent between -DBL_MAX and DBL_MAX stays finite.
  double half_extent = 0;
  for (int k = 0; k < 3; ++k) half_extent = std::max(half_extent, 0.5 * hi[k] - 0.5 * lo[k]);
  const double extent = 2 * half_extent;
  if (!(half_extent > 0) || (extent >= std::ldexp(1.0, -30) && extent <= std::ldexp(1.0, 64))) return 0;
  int exponent = 0;
  std::frexp(half_extent, &exponent);  // half_extent = m * 2^exponent, m in [0.5, 1)
  return -exponent - 1;
}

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
