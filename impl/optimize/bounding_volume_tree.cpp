// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/bounding_volume_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hxs {
namespace {

constexpr int64_t kLeafSize = 4;

double box_squared_distance(const double* box, const Point3& p) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double below = box[a] - p[a], above = p[a] - box[3 + a];
    const double d = std::max({below, above, 0.0});
    d2 += d * d;
  }
  return d2;
}

Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point3 add_scaled(const Point3& a, const Point3& d, double t) { return {a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]}; }

}  // namespace

BoundingVolumeTree::BoundingVolumeTree(const std::vector<double>& boxes) {
  const int64_t n = static_cast<int64_t>(boxes.size() / 6);
  if (n == 0) return;
  order_.resize(static_cast<size_t>(n));
  std::vector<double> centres(static_cast<size_t>(3 * n));
  for (int64_t i = 0; i < n; ++i) {
    order_[static_cast<size_t>(i)] = i;
    for (int a = 0; a < 3; ++a) centres[static_cast<size_t>(3 * i + a)] = 0.5 * (boxes[6 * i + a] + boxes[6 * i + 3 + a]);
  }
  nodes_.reserve(static_cast<size_t>(2 * n / kLeafSize + 2));
  build(boxes, centres, 0, n);
}

int64_t BoundingVolumeTree::build(const std::vector<double>& boxes, std::vector<double>& centres, int64_t first,
                                  int64_t count) {
  const int64_t id = static_cast<int64_t>(nodes_.size());
  nodes_.push_back(Node{});
  Node node;
  for (int a = 0; a < 3; ++a) {
    node.box[a] = std::numeric_limits<double>::infinity();
    node.box[3 + a] = -std::numeric_limits<double>::infinity();
  }
  double cmin[3], cmax[3];
  for (int a = 0; a < 3; ++a) cmin[a] = std::numeric_limits<double>::infinity(), cmax[a] = -cmin[a];
  for (int64_t k = first; k < first + count; ++k) {
    const int64_t p = order_[static_cast<size_t>(k)];
    for (int a = 0; a < 3; ++a) {
      node.box[a] = std::min(node.box[a], boxes[6 * p + a]);
      node.box[3 + a] = std::max(node.box[3 + a], boxes[6 * p + 3 + a]);
      cmin[a] = std::min(cmin[a], centres[3 * p + a]);
      cmax[a] = std::max(cmax[a], centres[3 * p + a]);
    }
  }
  node.first = first;
  node.count = count;
  if (count > kLeafSize) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (cmax[a] - cmin[a] > cmax[axis] - cmin[axis]) axis = a;
    const int64_t half = count / 2;
    auto begin = order_.begin() + first;
    // Ties broken by primitive id so the tree (and so every query) is deterministic.
    std::nth_element(begin, begin + half, begin + count, [&](int64_t x, int64_t y) {
      const double cx = centres[3 * x + axis], cy = centres[3 * y + axis];
      return cx < cy || (cx == cy && x < y);
    });
    node.count = 0;
    node.left = build(boxes, centres, first, half);
    node.right = build(boxes, centres, first + half, count - half);
  }
  nodes_[static_cast<size_t>(id)] = node;
  return id;
}

BoundingVolumeTree::Hit BoundingVolumeTree::closest(const Point3& query, const ClosestPointFn& closest_point,
                                                    int64_t hint) const {
  Hit best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  if (hint >= 0 && hint < static_cast<int64_t>(order_.size())) {
    best.squared_distance = closest_point(hint, query, best.point);
    best.primitive = hint;
  }
  // Depth-first, nearer child first. Median splits halve every level, so the depth is at most
  // log2(n) + 1 < 64 and the stack (depth + 1 entries) fits a fixed array: no allocation per
  // query, which the optimiser and the surface fit make millions of.
  // Each entry keeps its box's distance, computed once when its parent was opened.
  struct Entry {
    int64_t node;
    double squared_distance;
  };
  std::array<Entry, 130> stack;
  size_t top = 0;
  stack[top++] = {0, box_squared_distance(nodes_[0].box, query)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.squared_distance > best.squared_distance) continue;
    const Node& node = nodes_[static_cast<size_t>(entry.node)];
    if (node.left < 0) {
      for (int64_t k = node.first; k < node.first + node.count; ++k) {
        const int64_t p = order_[static_cast<size_t>(k)];
        Point3 c;
        const double d2 = closest_point(p, query, c);
        if (d2 < best.squared_distance || (d2 == best.squared_distance && p < best.primitive)) {
          best.squared_distance = d2;
          best.primitive = p;
          best.point = c;
        }
      }
      continue;
    }
    const double dl = box_squared_distance(nodes_[static_cast<size_t>(node.left)].box, query);
    const double dr = box_squared_distance(nodes_[static_cast<size_t>(node.right)].box, query);
    // Nearer child on top; a child already farther than the best is not pushed at all.
    const Entry l{node.left, dl}, r{node.right, dr};
    const Entry& near = dl <= dr ? l : r;
    const Entry& far = dl <= dr ? r : l;
    if (far.squared_distance <= best.squared_distance) stack[top++] = far;
    if (near.squared_distance <= best.squared_distance) stack[top++] = near;
  }
  return best;
}

void BoundingVolumeTree::within(const Point3& query, double squared_radius, const ClosestPointFn& closest_point,
                                std::vector<std::pair<double, int64_t>>& out) const {
  if (nodes_.empty()) return;
  std::array<int64_t, 130> stack;  // depth ≤ log2(n) + 1, as in closest()
  size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<size_t>(stack[--top])];
    if (box_squared_distance(node.box, query) > squared_radius) continue;
    if (node.left >= 0) {
      stack[top++] = node.right;
      stack[top++] = node.left;
      continue;
    }
    for (int64_t k = node.first; k < node.first + node.count; ++k) {
      const int64_t p = order_[static_cast<size_t>(k)];
      Point3 c;
      const double d2 = closest_point(p, query, c);
      if (d2 <= squared_radius) out.emplace_back(d2, p);
    }
  }
}

Point3 closest_point_on_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c) {
  const Point3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Point3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return add_scaled(a, ab, d1 / (d1 - d3));
  const Point3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return add_scaled(a, ac, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return add_scaled(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return a;  // degenerate triangle: any of its points is as good
  const double v = vb / denom, w = vc / denom;
  return {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w};
}

Point3 closest_point_on_segment(const Point3& p, const Point3& a, const Point3& b) {
  const Point3 ab = sub(b, a);
  const double len2 = dot(ab, ab);
  if (!(len2 > 0)) return a;
  const double t = std::clamp(dot(sub(p, a), ab) / len2, 0.0, 1.0);
  return add_scaled(a, ab, t);
}

std::vector<double> triangle_boxes(const std::vector<double>& xyz, const std::vector<int64_t>& tris) {
  std::vector<double> boxes(tris.size() * 2);
  for (size_t t = 0; t < tris.size() / 3; ++t)
    for (int a = 0; a < 3; ++a) {
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int k = 0; k < 3; ++k) {
        const double x = xyz[3 * tris[3 * t + k] + a];
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      boxes[6 * t + a] = lo;
      boxes[6 * t + 3 + a] = hi;
    }
  return boxes;
}

}  // namespace hxs
