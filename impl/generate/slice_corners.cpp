// SPDX-License-Identifier: BSD-3-Clause
#include "generate/slice_corners.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace hxs {

bool corners_in_order(const std::array<int64_t, 4>& c, int64_t n) {
  int64_t prev = 0;
  for (int j = 1; j < 4; ++j) {
    const int64_t d = ((c[j] - c[0]) % n + n) % n;
    if (d <= prev) return false;
    prev = d;
  }
  return true;
}

std::array<int64_t, 4> quarter_corners(const Slice& s, int64_t start) {
  const auto& loop = s.boundary();
  const int64_t n = static_cast<int64_t>(loop.size());
  std::vector<double> arc(static_cast<size_t>(n + 1), 0);
  for (int64_t i = 0; i < n; ++i) {
    const int64_t a = loop[(start + i) % n], b = loop[(start + i + 1) % n];
    double d = 0;
    for (int k = 0; k < 3; ++k) d += std::pow(s.coordinates[3 * b + k] - s.coordinates[3 * a + k], 2);
    arc[i + 1] = arc[i] + std::sqrt(d);
  }
  std::array<int64_t, 4> c{{start % n, 0, 0, 0}};
  int64_t i = 0;
  for (int j = 1; j < 4; ++j) {
    const double target = arc[n] * j / 4.0;
    while (i < n && arc[i] < target) ++i;
    int64_t k = std::max<int64_t>(i, ((c[j - 1] - start) % n + n) % n + 1);
    k = std::min<int64_t>(k, n - 4 + j);
    c[j] = (start + k) % n;
  }
  return c;
}

SliceCorners pca_box_corners(const Slice& s, const std::vector<double>& flat) {
  // Area moments of the flattened triangles (exact for linear triangles).
  double area = 0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    Eigen::Vector2d p[3];
    for (int k = 0; k < 3; ++k) p[k] = Eigen::Vector2d(flat[2 * s.triangles[3 * t + k]], flat[2 * s.triangles[3 * t + k] + 1]);
    const double a = 0.5 * std::abs((p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[2] - p[0]).x() * (p[1] - p[0]).y());
    const Eigen::Vector2d c = (p[0] + p[1] + p[2]) / 3.0;
    area += a;
    first += a * c;
    Eigen::Matrix2d m = 9.0 * c * c.transpose();
    for (int k = 0; k < 3; ++k) m += p[k] * p[k].transpose();
    second += a / 12.0 * m;
  }
  SliceCorners out;
  const auto& loop = s.boundary();
  const int64_t n = static_cast<int64_t>(loop.size());
  if (!(area > 0)) {
    out.loop_index = quarter_corners(s, 0);
    return out;
  }
  const Eigen::Vector2d mean = first / area;
  const Eigen::Matrix2d cov = second / area - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double l1 = std::max(eig.eigenvalues()[1], 0.0), l2 = std::max(eig.eigenvalues()[0], 1e-300);
  out.eigen_ratio = std::sqrt(l1 / l2);
  Eigen::Vector2d e1 = eig.eigenvectors().col(1);
  const Eigen::Vector2d e2(-e1.y(), e1.x());  // right-handed frame
  double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
  for (int64_t v : loop) {
    const Eigen::Vector2d d = Eigen::Vector2d(flat[2 * v], flat[2 * v + 1]) - mean;
    lo1 = std::min(lo1, d.dot(e1)), hi1 = std::max(hi1, d.dot(e1));
    lo2 = std::min(lo2, d.dot(e2)), hi2 = std::max(hi2, d.dot(e2));
  }
  const Eigen::Vector2d box[4] = {mean + lo1 * e1 + lo2 * e2, mean + hi1 * e1 + lo2 * e2, mean + hi1 * e1 + hi2 * e2,
                                  mean + lo1 * e1 + hi2 * e2};
  for (int j = 0; j < 4; ++j) {
    double best = std::numeric_limits<double>::infinity();
    for (int64_t i = 0; i < n; ++i) {
      const double d = (Eigen::Vector2d(flat[2 * loop[i]], flat[2 * loop[i] + 1]) - box[j]).squaredNorm();
      if (d < best) best = d, out.loop_index[j] = i;
    }
  }
  if (!corners_in_order(out.loop_index, n)) out.loop_index = quarter_corners(s, out.loop_index[0]);
  return out;
}

}  // namespace hxs
