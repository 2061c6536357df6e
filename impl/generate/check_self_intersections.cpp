// SPDX-License-Identifier: BSD-3-Clause
#include "generate/check_self_intersections.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

double orient(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  return (b - a).dot((c - a).cross(d - a));
}

// Sign with a tolerance: volumes below `tol` (round-off of nearly coplanar points) are 0.
int sign(double x, double tol) { return x > tol ? 1 : x < -tol ? -1 : 0; }

bool segment_crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, double tol) {
  const int dp = sign(orient(a, b, c, p), tol), dq = sign(orient(a, b, c, q), tol);
  if (dp * dq > 0 || (dp == 0 && dq == 0)) return false;
  const int s1 = sign(orient(p, q, a, b), tol), s2 = sign(orient(p, q, b, c), tol), s3 = sign(orient(p, q, c, a), tol);
  return s1 != 0 && s1 == s2 && s2 == s3;
}

}  // namespace

void check_self_intersections(const TriangleSurface& s) {
  const int64_t nt = s.num_triangles();
  auto P = [&](int64_t t, int k) { return Eigen::Map<const Eigen::Vector3d>(&s.coordinates[3 * s.triangles[3 * t + k]]); };
  double edge = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int64_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      edge += (P(t, k) - P(t, (k + 1) % 3)).norm();
      lo = lo.cwiseMin(P(t, k)), hi = hi.cwiseMax(P(t, k));
    }
  const double mean_edge = edge / (3.0 * nt);
  const double cell = std::max(2.0 * mean_edge, 1e-12 * (hi - lo).norm());
  const double tol = 1e-10 * mean_edge * mean_edge * mean_edge;
  std::unordered_map<uint64_t, std::vector<int64_t>> grid;
  auto key = [](int64_t x, int64_t y, int64_t z) {
    return (static_cast<uint64_t>(x) * 73856093u) ^ (static_cast<uint64_t>(y) * 19349663u) ^ (static_cast<uint64_t>(z) * 83492791u);
  };
  std::vector<std::array<int64_t, 6>> ranges(static_cast<size_t>(nt));
  for (int64_t t = 0; t < nt; ++t) {
    Eigen::Vector3d a = P(t, 0).cwiseMin(P(t, 1)).cwiseMin(P(t, 2)), b = P(t, 0).cwiseMax(P(t, 1)).cwiseMax(P(t, 2));
    auto& r = ranges[t];
    for (int d = 0; d < 3; ++d) {
      r[d] = static_cast<int64_t>(std::floor((a[d] - lo[d]) / cell));
      r[d + 3] = std::min<int64_t>(r[d] + 64, static_cast<int64_t>(std::floor((b[d] - lo[d]) / cell)));
    }
    for (int64_t x = r[0]; x <= r[3]; ++x)
      for (int64_t y = r[1]; y <= r[4]; ++y)
        for (int64_t z = r[2]; z <= r[5]; ++z) grid[key(x, y, z)].push_back(t);
  }
  std::vector<int64_t> candidates;
  for (int64_t t = 0; t < nt; ++t) {
    candidates.clear();
    const auto& r = ranges[t];
    for (int64_t x = r[0]; x <= r[3]; ++x)
      for (int64_t y = r[1]; y <= r[4]; ++y)
        for (int64_t z = r[2]; z <= r[5]; ++z) {
          auto it = grid.find(key(x, y, z));
          if (it == grid.end()) continue;
          for (int64_t o : it->second)
            if (o > t) candidates.push_back(o);
        }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (int64_t o : candidates) {
      bool shared = false;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) shared |= s.triangles[3 * t + i] == s.triangles[3 * o + j];
      if (shared) continue;
      bool hit = false;
      for (int k = 0; k < 3 && !hit; ++k)
        hit = segment_crosses(P(t, k), P(t, (k + 1) % 3), P(o, 0), P(o, 1), P(o, 2), tol) ||
              segment_crosses(P(o, k), P(o, (k + 1) % 3), P(t, 0), P(t, 1), P(t, 2), tol);
      if (hit)
        throw Error(ErrorCode::InvalidMesh, "self-intersecting surface: triangles " + std::to_string(t) + " and " +
                                                std::to_string(o) + " intersect");
    }
  }
}

}  // namespace hxs
