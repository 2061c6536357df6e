// SPDX-License-Identifier: BSD-3-Clause
// Closed surfaces of branching shapes for the sweep tests and benchmark: the zero set of an
// implicit function by marching tetrahedra on a grid (each cube split into six tets around its
// main diagonal, the same for every cube, so the surface is watertight and manifold). Crossing
// points stay at least 10 % of an edge from its ends so that no triangle degenerates.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

#include "core/triangle_surface.hpp"

namespace hxs::fixtures {

/// {f < 0} on [lo, hi] with cells of size `cell` (f must be positive on the box's boundary).
inline TriangleSurface implicit_surface(const std::function<double(const Eigen::Vector3d&)>& f,
                                        const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell) {
  const Eigen::Vector3i n = ((hi - lo) / cell).array().ceil().cast<int>();
  auto index = [&](int i, int j, int k) { return (int64_t(k) * (n.y() + 1) + j) * (n.x() + 1) + i; };
  auto position = [&](int64_t id) {
    const int64_t i = id % (n.x() + 1), j = (id / (n.x() + 1)) % (n.y() + 1), k = id / ((n.x() + 1) * int64_t(n.y() + 1));
    return Eigen::Vector3d(lo.x() + i * cell, lo.y() + j * cell, lo.z() + k * cell);
  };
  std::vector<double> value(static_cast<size_t>((n.x() + 1) * int64_t(n.y() + 1) * (n.z() + 1)));
  for (size_t id = 0; id < value.size(); ++id) value[id] = f(position(static_cast<int64_t>(id)));
  TriangleSurface s;
  std::map<std::pair<int64_t, int64_t>, int64_t> crossing;
  auto point = [&](int64_t a, int64_t b) {  // a inside, b outside
    const auto key = std::minmax(a, b);
    auto it = crossing.find(key);
    if (it != crossing.end()) return it->second;
    const double t = std::clamp(value[a] / (value[a] - value[b]), 0.1, 0.9);
    const Eigen::Vector3d p = (1 - t) * position(a) + t * position(b);
    const int64_t id = s.num_vertices();
    s.coordinates.insert(s.coordinates.end(), {p.x(), p.y(), p.z()});
    crossing.emplace(key, id);
    return id;
  };
  auto emit = [&](int64_t a, int64_t b, int64_t c, const Eigen::Vector3d& outward) {
    const Eigen::Vector3d pa(&s.coordinates[3 * a]), pb(&s.coordinates[3 * b]), pc(&s.coordinates[3 * c]);
    if ((pb - pa).cross(pc - pa).dot(outward) < 0) std::swap(b, c);
    s.triangles.insert(s.triangles.end(), {a, b, c});
  };
  // Cube corners (x, y, z bits) and the six tets around the diagonal 0-7.
  static const int kTets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i)
        for (const auto& tet : kTets) {
          int64_t v[4];
          for (int c = 0; c < 4; ++c) v[c] = index(i + (tet[c] & 1), j + ((tet[c] >> 1) & 1), k + ((tet[c] >> 2) & 1));
          int64_t in[4], out[4];
          int ni = 0, no = 0;
          for (int64_t x : v) (value[x] < 0 ? in[ni++] : out[no++]) = x;
          if (ni == 0 || no == 0) continue;
          Eigen::Vector3d cin = Eigen::Vector3d::Zero(), cout = Eigen::Vector3d::Zero();
          for (int c = 0; c < ni; ++c) cin += position(in[c]) / ni;
          for (int c = 0; c < no; ++c) cout += position(out[c]) / no;
          const Eigen::Vector3d outward = cout - cin;
          if (ni == 1) emit(point(in[0], out[0]), point(in[0], out[1]), point(in[0], out[2]), outward);
          else if (ni == 3) emit(point(in[0], out[0]), point(in[1], out[0]), point(in[2], out[0]), outward);
          else {
            const int64_t a = point(in[0], out[0]), b = point(in[0], out[1]), c = point(in[1], out[1]), d = point(in[1], out[0]);
            emit(a, b, c, outward), emit(a, c, d, outward);
          }
        }
  return s;
}

/// A Y: a stem of radius 0.5 along z from z = -2 to the fork at the origin, and two arms of
/// radius 0.45 from the fork to (±1.5, 0, 1.8), smoothly joined, each end rounded.
inline TriangleSurface y_tube(double cell = 0.06) {
  // A capsule around segment a-b.
  auto branch = [](const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    const Eigen::Vector3d axis = (b - a).normalized();
    const double t = std::clamp((p - a).dot(axis), 0.0, (b - a).norm());
    return (p - a - t * axis).norm() - r;
  };
  auto smooth_min = [](double a, double b, double k) {
    const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return b * (1 - h) + a * h - k * h * (1 - h);
  };
  const Eigen::Vector3d fork(0, 0, 0), base(0, 0, -2), left(-1.5, 0, 1.8), right(1.5, 0, 1.8);
  auto f = [&](const Eigen::Vector3d& p) {
    return smooth_min(branch(p, fork, base, 0.5), std::min(branch(p, fork, left, 0.45), branch(p, fork, right, 0.45)), 0.2);
  };
  return implicit_surface(f, Eigen::Vector3d(-2.2, -0.8, -2.7), Eigen::Vector3d(2.2, 0.8, 2.4), cell);
}

}  // namespace hxs::fixtures
