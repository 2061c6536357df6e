// SPDX-License-Identifier: BSD-3-Clause
#include "core/unit_scale.hpp"

#include <algorithm>
#include <cmath>

namespace hxs {

int unit_scale_exponent(const double* xyz, size_t count) {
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

std::vector<double> scale_by_power_of_two(std::vector<double> values, int exponent) {
  if (exponent != 0)
    for (double& v : values) v = std::ldexp(v, exponent);
  return values;
}

HexMesh scale_by_power_of_two(const HexMesh& mesh, int exponent) {
  return HexMesh(scale_by_power_of_two(mesh.coordinates(), exponent), mesh.hexes());
}

}  // namespace hxs
