// SPDX-License-Identifier: BSD-3-Clause
#include "generate/smooth_swept_mesh.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/hex_reference.hpp"

namespace hxs {

double RimCurves::length(int32_t loop) const {
  const std::vector<double>& c = loops[static_cast<size_t>(loop)];
  const size_t n = c.size() / 3;
  double total = 0;
  for (size_t i = 0; i < n; ++i)
    total += (Eigen::Map<const Eigen::Vector3d>(&c[3 * ((i + 1) % n)]) - Eigen::Map<const Eigen::Vector3d>(&c[3 * i])).norm();
  return total;
}

double RimCurves::parameter(int32_t loop, const Eigen::Vector3d& p) const {
  const std::vector<double>& c = loops[static_cast<size_t>(loop)];
  const size_t n = c.size() / 3;
  double best_d = 1e300, best_t = 0, start = 0;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = Eigen::Map<const Eigen::Vector3d>(&c[3 * i]), b = Eigen::Map<const Eigen::Vector3d>(&c[3 * ((i + 1) % n)]);
    const double len = (b - a).norm();
    const double t = len > 0 ? std::clamp((p - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
    const double d = (a + t * (b - a) - p).squaredNorm();
    if (d < best_d) best_d = d, best_t = start + t * len;
    start += len;
  }
  return best_t;
}

Eigen::Vector3d RimCurves::at(int32_t loop, double t) const {
  const std::vector<double>& c = loops[static_cast<size_t>(loop)];
  const size_t n = c.size() / 3;
  const double total = length(loop);
  if (n == 0) return Eigen::Vector3d::Zero();
  if (!(total > 0)) return Eigen::Map<const Eigen::Vector3d>(&c[0]);
  t = std::fmod(t, total);
  if (t < 0) t += total;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = Eigen::Map<const Eigen::Vector3d>(&c[3 * i]), b = Eigen::Map<const Eigen::Vector3d>(&c[3 * ((i + 1) % n)]);
    const double len = (b - a).norm();
    if (t <= len || i + 1 == n) return len > 0 ? Eigen::Vector3d(a + std::min(t / len, 1.0) * (b - a)) : Eigen::Vector3d(a);
    t -= len;
  }
  return Eigen::Map<const Eigen::Vector3d>(&c[0]);
}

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
                       const std::vector<SmoothKind>& kinds, const SurfaceTree& surface, int64_t iterations,
                       const RimCurves& rims, double max_slide, const std::vector<double>& anchor) {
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
  auto point = [&](int64_t v) { return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(&coordinates[3 * v])); };
  const std::vector<double> initial = max_slide > 0 && anchor.empty() ? coordinates : std::vector<double>();
  const std::vector<double>& from_positions = anchor.empty() ? initial : anchor;
  std::vector<double> reach(max_slide > 0 ? static_cast<size_t>(nv) : 0, 0.0);  // mean edge length at the start
  for (size_t v = 0; v < reach.size(); ++v) {
    for (int64_t w : neighbours[v]) reach[v] += (point(w) - point(static_cast<int64_t>(v))).norm();
    if (!neighbours[v].empty()) reach[v] /= static_cast<double>(neighbours[v].size());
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
      const bool rim = kinds[v] == SmoothKind::Rim && static_cast<size_t>(v) < rims.of_vertex.size() &&
                       rims.of_vertex[v] >= 0;
      auto project = [&](const Eigen::Vector3d& x) {
        return rim ? rims.closest_point(rims.of_vertex[v], x) : kinds[v] != SmoothKind::Interior ? surface.closest_point(x) : x;
      };
      if (rim) {  // the mean of the rim neighbours' signed arc-length offsets
        const int32_t loop = rims.of_vertex[v];
        const double total = rims.length(loop), t = rims.parameter(loop, point(v));
        double offset = 0;
        for (int64_t w : neighbours[v])
          if (kinds[w] == SmoothKind::Rim && static_cast<size_t>(w) < rims.of_vertex.size() && rims.of_vertex[w] == loop) {
            double d = std::fmod(rims.parameter(loop, point(w)) - t, total);
            if (d > 0.5 * total) d -= total;
            if (d < -0.5 * total) d += total;
            offset += d, ++count;
          }
        if (count == 0 || !(total > 0)) continue;
        target = rims.at(loop, t + offset / static_cast<double>(count));
      } else {
        for (int64_t w : neighbours[v])
          if (kinds[v] == SmoothKind::Interior || kinds[w] != SmoothKind::Interior) target += point(w), ++count;
        if (count == 0) continue;
        target = project(target / static_cast<double>(count));
      }
      const Eigen::Vector3d old = Eigen::Map<const Eigen::Vector3d>(&coordinates[3 * v]);
      if ((target - old).norm() < 1e-12) continue;
      const double before = local_quality(v);
      // A boundary vertex of untangled hexes stays near where the sweep put it: sliding on the
      // surface, vertices leave a protrusion off the sweep (the bunny's tail) bare.
      if (max_slide > 0 && kinds[v] != SmoothKind::Interior && before > 0 && static_cast<size_t>(3 * v) < from_positions.size()) {
        const Eigen::Vector3d from = Eigen::Map<const Eigen::Vector3d>(&from_positions[3 * v]);
        const double limit = max_slide * reach[v];
        if ((target - from).norm() > limit) target = project(from + limit * (target - from).normalized());
        if ((target - old).norm() < 1e-12) continue;
      }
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
