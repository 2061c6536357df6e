// SPDX-License-Identifier: BSD-3-Clause
#include "generate/square_map.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace hxs {
namespace {

Eigen::Vector3d vertex(const Slice& s, int64_t v) {
  return Eigen::Vector3d(s.coordinates[3 * v], s.coordinates[3 * v + 1], s.coordinates[3 * v + 2]);
}

}  // namespace

SquareMap::SquareMap(const Slice& slice, const std::array<int64_t, 4>& corners) : slice_(slice) {
  const int64_t n = slice.num_vertices();
  const auto& loop = slice.boundary();
  const int64_t m = static_cast<int64_t>(loop.size());
  uv_.assign(static_cast<size_t>(2 * n), 0.0);
  std::vector<int64_t> boundary_pos(static_cast<size_t>(n), -1);
  for (int64_t i = 0; i < m; ++i) boundary_pos[loop[i]] = i;
  // Boundary by chord length along each side.
  static const double square[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int side = 0; side < 4; ++side) {
    const int64_t from = corners[side], to = corners[(side + 1) % 4];
    const int64_t count = ((to - from) % m + m) % m;
    std::vector<double> arc(static_cast<size_t>(count + 1), 0.0);
    for (int64_t k = 0; k < count; ++k)
      arc[k + 1] = arc[k] + (vertex(slice, loop[(from + k + 1) % m]) - vertex(slice, loop[(from + k) % m])).norm();
    for (int64_t k = 0; k < count; ++k) {
      const double t = arc[count] > 0 ? arc[k] / arc[count] : double(k) / count;
      const int64_t v = loop[(from + k) % m];
      uv_[2 * v] = (1 - t) * square[side][0] + t * square[side + 1][0];
      uv_[2 * v + 1] = (1 - t) * square[side][1] + t * square[side + 1][1];
    }
  }
  // Mean-value weights: w_ij = (tan(α/2) + tan(β/2)) / |x_i - x_j|, α, β the angles at i
  // beside edge ij.
  std::vector<int64_t> index(static_cast<size_t>(n), -1);
  int64_t ni = 0;
  for (int64_t v = 0; v < n; ++v)
    if (boundary_pos[v] < 0) index[v] = ni++;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, 2);
  std::vector<double> diag(static_cast<size_t>(ni), 0.0);
  for (int64_t t = 0; t < slice.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int64_t i = slice.triangles[3 * t + k], j = slice.triangles[3 * t + (k + 1) % 3],
                    l = slice.triangles[3 * t + (k + 2) % 3];
      if (index[i] < 0) continue;
      const Eigen::Vector3d xi = vertex(slice, i), ej = vertex(slice, j) - xi, el = vertex(slice, l) - xi;
      const double rj = ej.norm(), rl = el.norm();
      if (rj == 0 || rl == 0) continue;
      const double angle = std::acos(std::clamp(ej.dot(el) / (rj * rl), -1.0, 1.0));
      const double half = std::tan(0.5 * angle);
      for (const auto& [other, r] : {std::pair<int64_t, double>{j, rj}, std::pair<int64_t, double>{l, rl}}) {
        const double w = half / r;
        diag[index[i]] += w;
        if (index[other] >= 0) trip.emplace_back(index[i], index[other], -w);
        else rhs(index[i], 0) += w * uv_[2 * other], rhs(index[i], 1) += w * uv_[2 * other + 1];
      }
    }
  for (int64_t i = 0; i < ni; ++i) trip.emplace_back(i, i, diag[i] > 0 ? diag[i] : 1.0);
  if (ni > 0) {
    Eigen::SparseMatrix<double> A(ni, ni);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) throw Error(ErrorCode::NotConverged, "mean-value map: factorisation failed");
    const Eigen::MatrixXd x = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !x.allFinite())
      throw Error(ErrorCode::NotConverged, "mean-value map: solve failed");
    for (int64_t v = 0; v < n; ++v)
      if (index[v] >= 0) uv_[2 * v] = x(index[v], 0), uv_[2 * v + 1] = x(index[v], 1);
  }
  // Point location grid over the square.
  bins_ = std::max(1, std::min(256, static_cast<int>(std::sqrt(static_cast<double>(slice.num_triangles())) / 2)));
  bin_triangles_.assign(static_cast<size_t>(bins_ * bins_), {});
  for (int64_t t = 0; t < slice.num_triangles(); ++t) {
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 2; ++d) {
        const double c = uv_[2 * slice.triangles[3 * t + k] + d];
        lo[d] = std::min(lo[d], c), hi[d] = std::max(hi[d], c);
      }
    const int x0 = std::clamp(static_cast<int>(lo[0] * bins_ - 1e-9), 0, bins_ - 1),
              x1 = std::clamp(static_cast<int>(hi[0] * bins_ + 1e-9), 0, bins_ - 1);
    const int y0 = std::clamp(static_cast<int>(lo[1] * bins_ - 1e-9), 0, bins_ - 1),
              y1 = std::clamp(static_cast<int>(hi[1] * bins_ + 1e-9), 0, bins_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) bin_triangles_[static_cast<size_t>(y * bins_ + x)].push_back(t);
  }
}

std::array<double, 3> SquareMap::point(double s, double t) const {
  s = std::clamp(s, 0.0, 1.0), t = std::clamp(t, 0.0, 1.0);
  const int x = std::clamp(static_cast<int>(s * bins_), 0, bins_ - 1), y = std::clamp(static_cast<int>(t * bins_), 0, bins_ - 1);
  double best_score = -1e300;
  std::array<double, 3> best{{0, 0, 0}};
  // The containing triangle maximises the smallest barycentric coordinate (>= 0 inside).
  for (int ring = 0; ring < bins_ && best_score < -1e-12; ++ring) {
    for (int yy = std::max(0, y - ring); yy <= std::min(bins_ - 1, y + ring); ++yy)
      for (int xx = std::max(0, x - ring); xx <= std::min(bins_ - 1, x + ring); ++xx) {
        if (std::max(std::abs(xx - x), std::abs(yy - y)) != ring) continue;
        for (int64_t tri : bin_triangles_[static_cast<size_t>(yy * bins_ + xx)]) {
          const int64_t* f = &slice_.triangles[3 * tri];
          const double ax = uv_[2 * f[0]], ay = uv_[2 * f[0] + 1], bx = uv_[2 * f[1]], by = uv_[2 * f[1] + 1],
                       cx = uv_[2 * f[2]], cy = uv_[2 * f[2] + 1];
          const double det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
          if (std::abs(det) < 1e-300) continue;
          const double l1 = ((s - ax) * (cy - ay) - (cx - ax) * (t - ay)) / det;
          const double l2 = ((bx - ax) * (t - ay) - (s - ax) * (by - ay)) / det;
          const double l0 = 1 - l1 - l2;
          const double score = std::min({l0, l1, l2});
          if (score > best_score) {
            best_score = score;
            const double w[3] = {std::max(l0, 0.0), std::max(l1, 0.0), std::max(l2, 0.0)};
            const double sum = w[0] + w[1] + w[2];
            for (int d = 0; d < 3; ++d)
              best[d] = (w[0] * slice_.coordinates[3 * f[0] + d] + w[1] * slice_.coordinates[3 * f[1] + d] +
                         w[2] * slice_.coordinates[3 * f[2] + d]) / sum;
          }
        }
      }
  }
  return best;
}

}  // namespace hxs
