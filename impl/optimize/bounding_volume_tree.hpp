// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace hxs {

using Point3 = std::array<double, 3>;

/// An axis-aligned bounding-box tree over primitives (triangles, segments) for exact
/// closest-point queries. Built top-down by splitting at the median of the longest axis of the
/// primitives' centres: O(n log n) build, O(log n) typical query. Immutable after building;
/// queries are const and safe from many threads.
class BoundingVolumeTree {
 public:
  /// Closest point of primitive `index` to `query`: fills `closest`, returns squared distance.
  using ClosestPointFn = std::function<double(int64_t index, const Point3& query, Point3& closest)>;

  BoundingVolumeTree() = default;
  /// boxes: 6 doubles per primitive (min xyz, max xyz).
  explicit BoundingVolumeTree(const std::vector<double>& boxes);

  struct Hit {
    int64_t primitive = -1;  ///< -1 when the tree is empty
    Point3 point{};
    double squared_distance = 0;
  };
  /// The closest primitive to `query` (ties: the one met first, deterministically).
  /// `hint`, when ≥ 0, is a primitive likely to be (near) the answer — the last answer for a
  /// point that moved a little: its distance bounds the search from the start, which prunes
  /// most of the tree. The answer does not depend on the hint except among exact ties.
  Hit closest(const Point3& query, const ClosestPointFn& closest_point, int64_t hint = -1) const;
  /// Appends to `out` (squared distance, index) for every primitive whose squared distance to
  /// `query` is at most `squared_radius`, in the tree's order.
  void within(const Point3& query, double squared_radius, const ClosestPointFn& closest_point,
              std::vector<std::pair<double, int64_t>>& out) const;

  bool empty() const { return nodes_.empty(); }

 private:
  struct Node {
    double box[6];
    int64_t first = 0, count = 0;  ///< leaf: primitives order_[first, first+count)
    int64_t left = -1, right = -1;
  };
  int64_t build(const std::vector<double>& boxes, std::vector<double>& centres, int64_t first, int64_t count);
  std::vector<Node> nodes_;
  std::vector<int64_t> order_;
};

/// The boxes (6 doubles each, as the constructor takes them) of triangles `tris` (3 vertex ids
/// each) over coordinates `xyz` (3 per vertex).
std::vector<double> triangle_boxes(const std::vector<double>& xyz, const std::vector<int64_t>& tris);

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection §5.1.5).
Point3 closest_point_on_triangle(const Point3& p, const Point3& a, const Point3& b, const Point3& c);
/// Closest point on segment ab to p.
Point3 closest_point_on_segment(const Point3& p, const Point3& a, const Point3& b);

}  // namespace hxs
