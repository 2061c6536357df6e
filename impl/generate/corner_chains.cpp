// SPDX-License-Identifier: BSD-3-Clause
#include "generate/corner_chains.hpp"

#include <Eigen/Dense>
#include <limits>

namespace hxs {
namespace {

Eigen::Vector3d loop_point(const Slice& s, int64_t i) {
  const int64_t v = s.boundary()[static_cast<size_t>(i)];
  return Eigen::Vector3d(s.coordinates[3 * v], s.coordinates[3 * v + 1], s.coordinates[3 * v + 2]);
}

int64_t nearest_on_loop(const Slice& s, const Eigen::Vector3d& p) {
  int64_t best_i = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int64_t i = 0; i < static_cast<int64_t>(s.boundary().size()); ++i) {
    const double d = (loop_point(s, i) - p).squaredNorm();
    if (d < best) best = d, best_i = i;
  }
  return best_i;
}

}  // namespace

std::vector<std::array<int64_t, 4>> match_corner_chains(const std::vector<const Slice*>& slices,
                                                        const std::vector<SliceCorners>& own, double epsilon,
                                                        int64_t iterations) {
  const size_t n = slices.size();
  std::vector<std::array<int64_t, 4>> corners(n);
  if (n == 0) return corners;
  corners[0] = own[0].loop_index;
  for (size_t i = 1; i < n; ++i) {
    const Slice& s = *slices[i];
    const int64_t m = static_cast<int64_t>(s.boundary().size());
    Eigen::Vector3d prev[4];
    for (int j = 0; j < 4; ++j) prev[j] = loop_point(*slices[i - 1], corners[i - 1][j]);
    std::array<int64_t, 4> pick{};
    bool ok = false;
    if (own[i].eigen_ratio < epsilon) {
      for (int j = 0; j < 4; ++j) pick[j] = nearest_on_loop(s, prev[j]);
      ok = corners_in_order(pick, m);
    }
    if (!ok) {  // the slice's own corners, cyclically shifted to continue the chains
      double best = std::numeric_limits<double>::infinity();
      for (int shift = 0; shift < 4; ++shift) {
        double cost = 0;
        for (int j = 0; j < 4; ++j) cost += (loop_point(s, own[i].loop_index[(j + shift) % 4]) - prev[j]).squaredNorm();
        if (cost < best) {
          best = cost;
          for (int j = 0; j < 4; ++j) pick[j] = own[i].loop_index[(j + shift) % 4];
        }
      }
    }
    corners[i] = pick;
  }
  // SVDSA iterations (Algorithm 3); the end slices keep their corners (a clamped spline
  // interpolates its end control points).
  for (int64_t it = 0; it < iterations; ++it) {
    std::vector<std::array<int64_t, 4>> next = corners;
    bool moved = false;
    for (size_t i = 1; i + 1 < n; ++i) {
      const Slice& s = *slices[i];
      std::array<int64_t, 4> pick{};
      for (int j = 0; j < 4; ++j) {
        const Eigen::Vector3d target = (loop_point(*slices[i - 1], corners[i - 1][j]) + 4.0 * loop_point(s, corners[i][j]) +
                                        loop_point(*slices[i + 1], corners[i + 1][j])) / 6.0;
        pick[j] = nearest_on_loop(s, target);
      }
      if (corners_in_order(pick, static_cast<int64_t>(s.boundary().size())) && pick != corners[i]) {
        next[i] = pick;
        moved = true;
      }
    }
    corners.swap(next);
    if (!moved) break;
  }
  return corners;
}

}  // namespace hxs
