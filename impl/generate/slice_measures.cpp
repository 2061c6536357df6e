// SPDX-License-Identifier: BSD-3-Clause
#include "generate/slice_measures.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace hxs {
namespace {

Eigen::Vector3d point(const Slice& s, int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&s.coordinates[3 * v]); }

}  // namespace

double slice_area(const Slice& s) {
  double total = 0;
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    const int64_t* f = &s.triangles[3 * t];
    total += 0.5 * (point(s, f[1]) - point(s, f[0])).cross(point(s, f[2]) - point(s, f[0])).norm();
  }
  return total;
}

Eigen::Vector3d slice_centroid(const Slice& s) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0;
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    const int64_t* f = &s.triangles[3 * t];
    const double a = 0.5 * (point(s, f[1]) - point(s, f[0])).cross(point(s, f[2]) - point(s, f[0])).norm();
    c += a * (point(s, f[0]) + point(s, f[1]) + point(s, f[2])) / 3.0;
    area += a;
  }
  return area > 0 ? Eigen::Vector3d(c / area) : Eigen::Vector3d::Zero();
}

std::array<double, 4> slice_side_lengths(const Slice& s, const std::array<int64_t, 4>& corners) {
  const auto& loop = s.boundary();
  const int64_t m = static_cast<int64_t>(loop.size());
  std::array<double, 4> out{};
  for (int j = 0; j < 4; ++j)
    for (int64_t i = corners[j]; i != corners[(j + 1) % 4]; i = (i + 1) % m) out[j] += (point(s, loop[i]) - point(s, loop[(i + 1) % m])).norm();
  return out;
}

double sweep_step(const Slice& a, const Slice& b) {
  const auto& la = a.boundary();
  const auto& lb = b.boundary();
  const size_t stride_a = std::max<size_t>(1, la.size() / 128), stride_b = std::max<size_t>(1, lb.size() / 128);
  double rim = 0;
  int64_t count = 0;
  for (size_t i = 0; i < lb.size(); i += stride_b) {
    const Eigen::Vector3d p = point(b, lb[i]);
    double best = 1e300;
    for (size_t j = 0; j < la.size(); j += stride_a) best = std::min(best, (point(a, la[j]) - p).squaredNorm());
    rim += std::sqrt(best), ++count;
  }
  return std::min((slice_centroid(a) - slice_centroid(b)).norm(), count > 0 ? rim / double(count) : 0.0);
}

}  // namespace hxs
