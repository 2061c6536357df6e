// SPDX-License-Identifier: BSD-3-Clause
#include "generate/surface_tree.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace hxs {

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return a;
  return a + ab * (vb / denom) + ac * (vc / denom);
}

Eigen::Vector3d SurfaceTree::corner(int64_t t, int k) const {
  const int64_t v = triangles_[3 * t + k];
  return Eigen::Vector3d(coordinates_[3 * v], coordinates_[3 * v + 1], coordinates_[3 * v + 2]);
}

SurfaceTree::SurfaceTree(std::vector<double> coordinates, std::vector<int64_t> triangles)
    : coordinates_(std::move(coordinates)), triangles_(std::move(triangles)) {
  order_.resize(triangles_.size() / 3);
  std::iota(order_.begin(), order_.end(), 0);
  if (!order_.empty()) build(0, static_cast<int64_t>(order_.size()));
}

int64_t SurfaceTree::build(int64_t first, int64_t count) {
  Node node;
  node.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  node.hi = -node.lo;
  for (int64_t i = first; i < first + count; ++i)
    for (int k = 0; k < 3; ++k) {
      node.lo = node.lo.cwiseMin(corner(order_[i], k));
      node.hi = node.hi.cwiseMax(corner(order_[i], k));
    }
  node.first = first, node.count = count, node.left = node.right = -1;
  const int64_t id = static_cast<int64_t>(nodes_.size());
  nodes_.push_back(node);
  if (count <= 4) return id;
  int axis = 0;
  (node.hi - node.lo).maxCoeff(&axis);
  const int64_t half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](int64_t x, int64_t y) {
                     return corner(x, 0)[axis] + corner(x, 1)[axis] + corner(x, 2)[axis] <
                            corner(y, 0)[axis] + corner(y, 1)[axis] + corner(y, 2)[axis];
                   });
  const int64_t left = build(first, half);
  const int64_t right = build(first + half, count - half);
  nodes_[id].left = left, nodes_[id].right = right, nodes_[id].count = -1;
  return id;
}

Eigen::Vector3d SurfaceTree::closest_point(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d result = p;
  auto box_distance = [&](const Node& n) { return (p - p.cwiseMax(n.lo).cwiseMin(n.hi)).squaredNorm(); };
  std::vector<int64_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (box_distance(n) >= best) continue;
    if (n.count >= 0) {
      for (int64_t i = n.first; i < n.first + n.count; ++i) {
        const int64_t t = order_[i];
        const Eigen::Vector3d q = closest_point_on_triangle(p, corner(t, 0), corner(t, 1), corner(t, 2));
        const double d = (q - p).squaredNorm();
        if (d < best) best = d, result = q;
      }
      continue;
    }
    const double dl = box_distance(nodes_[n.left]), dr = box_distance(nodes_[n.right]);
    if (dl < dr) stack.push_back(n.right), stack.push_back(n.left);
    else stack.push_back(n.left), stack.push_back(n.right);
  }
  return result;
}

}  // namespace hxs
