// SPDX-License-Identifier: BSD-3-Clause
#include "generate/inner_quad_layout.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <utility>

namespace hxs {
namespace {

using Vec2 = Eigen::Vector2d;

Vec2 flat_point(const std::vector<double>& flat, int64_t v) { return Vec2(flat[2 * v], flat[2 * v + 1]); }

// Distance from p to segment ab and the fraction of the nearest point along it.
std::pair<double, double> segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {(a + t * ab - p).norm(), t};
}

struct ContourPoint {
  Vec2 flat, uv;
  double foot = 0;  // boundary parameter (loop position + fraction)
};

}  // namespace

BoundaryDistance boundary_distance(const Slice& slice, const std::vector<double>& flat) {
  const int64_t n = slice.num_vertices();
  const auto& loop = slice.boundary();
  const int64_t m = static_cast<int64_t>(loop.size());
  BoundaryDistance out;
  out.distance.assign(static_cast<size_t>(n), std::numeric_limits<double>::infinity());
  out.segment.assign(static_cast<size_t>(n), -1);
  std::vector<std::vector<int64_t>> neighbours(static_cast<size_t>(n));
  for (int64_t t = 0; t < slice.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int64_t a = slice.triangles[3 * t + k], b = slice.triangles[3 * t + (k + 1) % 3];
      neighbours[a].push_back(b), neighbours[b].push_back(a);
    }
  for (auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  auto seg_dist = [&](int64_t v, int64_t s) {
    return segment_distance(flat_point(flat, v), flat_point(flat, loop[s]), flat_point(flat, loop[(s + 1) % m])).first;
  };
  using Item = std::pair<double, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int64_t k = 0; k < m; ++k) out.distance[loop[k]] = 0, out.segment[loop[k]] = k, queue.push({0.0, loop[k]});
  // Each vertex settles once; every push follows a strict decrease, so the loop is bounded by
  // the number of (vertex, neighbour) improvements.
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > out.distance[v]) continue;
    for (int64_t w : neighbours[v]) {
      const double candidate = seg_dist(w, out.segment[v]);
      if (candidate < out.distance[w] * (1 - 1e-12)) {
        out.distance[w] = candidate, out.segment[w] = out.segment[v];
        queue.push({candidate, w});
      }
    }
  }
  for (double d : out.distance)
    if (std::isfinite(d)) out.max_distance = std::max(out.max_distance, d);
  return out;
}

InnerQuad inner_quad_layout(const Slice& slice, const std::vector<double>& flat, const std::vector<double>& uv,
                            const std::array<int64_t, 4>& corners, const FivePatchGrid& grid) {
  InnerQuad result;
  const auto& loop = slice.boundary();
  const int64_t m = static_cast<int64_t>(loop.size());
  const BoundaryDistance field = boundary_distance(slice, flat);
  if (!(field.max_distance > 0)) return result;
  const double level = field.max_distance / 3.0;
  result.offset = level;
  const auto& d = field.distance;

  // Iso-contour by marching triangles; crossing points keyed by their edge.
  std::map<std::pair<int64_t, int64_t>, int64_t> point_of_edge;
  std::vector<ContourPoint> points;
  std::vector<std::array<int64_t, 2>> point_segments;  // the (up to) two contour segments at each point
  auto crossing = [&](int64_t a, int64_t b) {
    const auto key = std::minmax(a, b);
    auto it = point_of_edge.find(key);
    if (it != point_of_edge.end()) return it->second;
    const double t = (level - d[a]) / (d[b] - d[a]);
    ContourPoint p;
    p.flat = (1 - t) * flat_point(flat, a) + t * flat_point(flat, b);
    p.uv = (1 - t) * flat_point(uv, a) + t * flat_point(uv, b);
    double best = std::numeric_limits<double>::infinity();
    for (int64_t s : {field.segment[a], field.segment[b]}) {
      const auto [dist, frac] = segment_distance(p.flat, flat_point(flat, loop[s]), flat_point(flat, loop[(s + 1) % m]));
      if (dist < best) best = dist, p.foot = double(s) + frac;
    }
    const int64_t id = static_cast<int64_t>(points.size());
    points.push_back(p);
    point_segments.push_back({{-1, -1}});
    point_of_edge.emplace(key, id);
    return id;
  };
  std::vector<std::array<int64_t, 2>> segments;
  for (int64_t t = 0; t < slice.num_triangles(); ++t) {
    const int64_t* f = &slice.triangles[3 * t];
    std::vector<int64_t> cut;
    for (int k = 0; k < 3; ++k) {
      const int64_t a = f[k], b = f[(k + 1) % 3];
      if ((d[a] >= level) != (d[b] >= level)) cut.push_back(crossing(a, b));
    }
    if (cut.size() != 2) continue;
    const int64_t s = static_cast<int64_t>(segments.size());
    segments.push_back({{cut[0], cut[1]}});
    for (int64_t p : cut) {
      auto& slot = point_segments[p];
      if (slot[0] < 0) slot[0] = s;
      else if (slot[1] < 0) slot[1] = s;
      else return result;  // not a manifold contour
    }
  }
  // Chain the segments into closed loops; keep the longest.
  std::vector<uint8_t> used(segments.size(), 0);
  std::vector<int64_t> best_loop;
  double best_length = 0;
  for (size_t s0 = 0; s0 < segments.size(); ++s0) {
    if (used[s0]) continue;
    std::vector<int64_t> chain{segments[s0][0]};
    int64_t s = static_cast<int64_t>(s0), p = segments[s0][1];
    bool closed = false;
    for (size_t guard = 0; guard <= segments.size(); ++guard) {
      used[s] = 1;
      if (p == chain.front()) {
        closed = true;
        break;
      }
      chain.push_back(p);
      const auto& slot = point_segments[p];
      const int64_t next = slot[0] == s ? slot[1] : slot[0];
      if (next < 0 || used[next]) break;
      s = next;
      p = segments[s][0] == p ? segments[s][1] : segments[s][0];
    }
    if (!closed || chain.size() < 8) continue;
    double length = 0;
    for (size_t i = 0; i < chain.size(); ++i) length += (points[chain[(i + 1) % chain.size()]].flat - points[chain[i]].flat).norm();
    if (length > best_length) best_length = length, best_loop = std::move(chain);
  }
  if (best_loop.empty()) return result;
  double area = 0;
  for (size_t i = 0; i < best_loop.size(); ++i) {
    const Vec2& a = points[best_loop[i]].flat;
    const Vec2& b = points[best_loop[(i + 1) % best_loop.size()]].flat;
    area += a.x() * b.y() - a.y() * b.x();
  }
  if (area < 0) std::reverse(best_loop.begin(), best_loop.end());
  const int64_t c = static_cast<int64_t>(best_loop.size());

  // Q's corners: the contour points whose foot is nearest (cyclically) to each boundary corner.
  std::array<int64_t, 4> q_corner{};
  for (int j = 0; j < 4; ++j) {
    double best = std::numeric_limits<double>::infinity();
    for (int64_t i = 0; i < c; ++i) {
      double gap = std::fmod(std::abs(points[best_loop[i]].foot - double(corners[j])), double(m));
      gap = std::min(gap, double(m) - gap);
      if (gap < best) best = gap, q_corner[j] = i;
    }
  }
  int64_t previous = 0;
  for (int j = 1; j < 4; ++j) {
    const int64_t step = ((q_corner[j] - q_corner[0]) % c + c) % c;
    if (step <= previous) return result;
    previous = step;
  }
  // Each side sampled at uniform chord-length fractions, as the square's sides are by SquareMap.
  auto side_samples = [&](int j, int64_t count) {
    std::vector<Vec2> path_flat, path_uv;
    for (int64_t i = q_corner[j];; i = (i + 1) % c) {
      path_flat.push_back(points[best_loop[i]].flat), path_uv.push_back(points[best_loop[i]].uv);
      if (i == q_corner[(j + 1) % 4]) break;
    }
    std::vector<double> arc(path_flat.size(), 0.0);
    for (size_t i = 1; i < path_flat.size(); ++i) arc[i] = arc[i - 1] + (path_flat[i] - path_flat[i - 1]).norm();
    std::vector<Vec2> out;
    size_t seg = 0;
    for (int64_t k = 0; k < count; ++k) {
      const double target = arc.back() * double(k) / double(count);
      while (seg + 2 < arc.size() && arc[seg + 1] < target) ++seg;
      const double span = arc[seg + 1] - arc[seg];
      const double t = span > 0 ? std::clamp((target - arc[seg]) / span, 0.0, 1.0) : 0.0;
      out.push_back((1 - t) * path_uv[seg] + t * path_uv[seg + 1]);
    }
    return out;
  };
  std::vector<Vec2> q;
  for (int j = 0; j < 4; ++j) {
    const auto part = side_samples(j, j % 2 == 0 ? grid.nu : grid.nv);
    q.insert(q.end(), part.begin(), part.end());
  }
  if (q.size() != grid.loop.size()) return result;
  double q_area = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    const Vec2& a = q[i];
    const Vec2& b = q[(i + 1) % q.size()];
    if (!(a.x() > 0 && a.x() < 1 && a.y() > 0 && a.y() < 1)) return result;
    q_area += a.x() * b.y() - a.y() * b.x();
  }
  if (!(q_area > 0)) return result;
  for (const Vec2& p : q) result.q_loop.push_back(p.x()), result.q_loop.push_back(p.y());
  return result;
}

}  // namespace hxs
