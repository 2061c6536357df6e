// SPDX-License-Identifier: BSD-3-Clause
// A bounding-volume tree over a triangle surface for closest-point queries: projection of
// boundary vertices back onto the input and the Hausdorff distance checks. Boxes split at the
// median centroid of their longest axis; queries descend nearest child first.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace hxs {

class SurfaceTree {
 public:
  /// coordinates: #vertices × 3; triangles: #triangles × 3 ids. Both are copied.
  SurfaceTree(std::vector<double> coordinates, std::vector<int64_t> triangles);
  /// The closest surface point to p. Precondition: at least one triangle.
  Eigen::Vector3d closest_point(const Eigen::Vector3d& p) const;
  double distance(const Eigen::Vector3d& p) const { return (closest_point(p) - p).norm(); }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;
    int64_t first, count;  ///< a range of order_ (leaf) or count = -1 (inner: children below)
    int64_t left, right;
  };
  int64_t build(int64_t first, int64_t count);
  Eigen::Vector3d corner(int64_t t, int k) const;
  std::vector<double> coordinates_;
  std::vector<int64_t> triangles_;
  std::vector<int64_t> order_;
  std::vector<Node> nodes_;
};

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection §5.1.5).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

}  // namespace hxs
