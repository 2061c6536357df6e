// SPDX-License-Identifier: BSD-3-Clause
#include "generate/smooth_swept_mesh.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>

#include "core/hex_reference.hpp"

namespace hxs {

double min_corner_scaled_jacobian(const std::vector<double>& c, const int64_t* hex) {
  double worst = 1.0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(&c[3 * hex[k]]);
    Eigen::Matrix3d m;
    for (int j = 0; j < 3; ++j) {
      m.col(j) = Eigen::Map<const Eigen::Vector3d>(&c[3 * hex[hex_ref::kCornerTripod[k][j]]]) - p;
      const double len = m.col(j).norm();
      if (len == 0) return -1.0;
      m.col(j) /= len;
    }
    worst = std::min(worst, m.determinant());
  }
  return worst;
}

void smooth_swept_mesh(std::vector<double>& coordinates, const std::vector<int64_t>& hexes,
                       const std::vector<SmoothKind>& kinds, const SurfaceTree& surface, int64_t iterations) {
  const int64_t nv = static_cast<int64_t>(coordinates.size() / 3), nh = static_cast<int64_t>(hexes.size() / 8);
  std::vector<std::vector<int64_t>> neighbours(static_cast<size_t>(nv)), vertex_hexes(static_cast<size_t>(nv));
  for (int64_t h = 0; h < nh; ++h) {
    for (int k = 0; k < 8; ++k) vertex_hexes[hexes[8 * h + k]].push_back(h);
    for (const auto& e : hex_ref::kEdgeCorners) {
      const int64_t a = hexes[8 * h + e[0]], b = hexes[8 * h + e[1]];
      neighbours[a].push_back(b), neighbours[b].push_back(a);
    }
  }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  auto local_quality = [&](int64_t v) {
    double q = 1.0;
    for (int64_t h : vertex_hexes[v]) q = std::min(q, min_corner_scaled_jacobian(coordinates, &hexes[8 * h]));
    return q;
  };
  for (int64_t it = 0; it < iterations; ++it) {
    int64_t moved = 0;
    for (int64_t v = 0; v < nv; ++v) {
      if (kinds[v] == SmoothKind::Fixed || neighbours[v].empty()) continue;
      Eigen::Vector3d target = Eigen::Vector3d::Zero();
      int64_t count = 0;
      for (int64_t w : neighbours[v])
        if (kinds[v] == SmoothKind::Interior || kinds[w] != SmoothKind::Interior) {
          target += Eigen::Map<const Eigen::Vector3d>(&coordinates[3 * w]);
          ++count;
        }
      if (count == 0) continue;
      target /= static_cast<double>(count);
      if (kinds[v] == SmoothKind::Surface) target = surface.closest_point(target);
      const Eigen::Vector3d old = Eigen::Map<const Eigen::Vector3d>(&coordinates[3 * v]);
      if ((target - old).norm() < 1e-12) continue;
      const double before = local_quality(v);
      Eigen::Map<Eigen::Vector3d> position(&coordinates[3 * v]);
      position = target;
      const double after = local_quality(v);
      if (after >= std::min(before, 0.5)) ++moved;
      else position = old;
    }
    if (moved == 0) break;
  }
}

}  // namespace hxs
