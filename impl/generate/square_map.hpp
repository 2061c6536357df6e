// SPDX-License-Identifier: BSD-3-Clause
// A slice mapped onto the unit square by Floater's mean-value coordinates (Floater 2003;
// §4.4): the boundary goes to the square's sides by chord length, corner j of the slice to
// square corner j ((0,0), (1,0), (1,1), (0,1)), each interior vertex is the mean-value
// combination of its neighbours. Weights are positive, so the map is a bijection onto the
// convex square (Floater's theorem); the inverse is evaluated by point location.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/slice.hpp"

namespace hxs {

class SquareMap {
 public:
  /// `corners`: 4 counter-clockwise positions in slice.boundary(). Throws Error(NotConverged)
  /// when the linear solve fails. The slice must outlive the map.
  SquareMap(const Slice& slice, const std::array<int64_t, 4>& corners);

  /// The 3D point of the slice at square point (s, t) in [0,1]^2 (clamped).
  std::array<double, 3> point(double s, double t) const;

  const std::vector<double>& uv() const { return uv_; }  ///< #vertices × 2

 private:
  const Slice& slice_;
  std::vector<double> uv_;
  int bins_ = 1;
  std::vector<std::vector<int64_t>> bin_triangles_;
};

}  // namespace hxs
