// SPDX-License-Identifier: BSD-3-Clause
// The four boundary corners of a flattened slice (§4.2.1, Algorithm 2): the boundary points
// nearest to the corners of the slice's principal-axes bounding box, and the eigenvalue ratio
// λ = sqrt(λ1/λ2) that tells how reliable that orientation is.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/slice.hpp"

namespace hxs {

struct SliceCorners {
  std::array<int64_t, 4> loop_index;  ///< positions in slice.boundary(), counter-clockwise order
  double eigen_ratio = 1;             ///< sqrt(λ1/λ2) of the area covariance, >= 1
};

/// `flat` is the slice's #vertices × 2 flattening (cgal_lscm). The covariance is the exact
/// second moment of the flattened triangles.
SliceCorners pca_box_corners(const Slice& slice, const std::vector<double>& flat);

/// True when the four loop positions are distinct and in counter-clockwise (increasing cyclic)
/// order on a loop of `loop_size` vertices.
bool corners_in_order(const std::array<int64_t, 4>& loop_index, int64_t loop_size);

/// Four loop positions at quarter arc lengths, the first nearest to `start` (a fallback).
std::array<int64_t, 4> quarter_corners(const Slice& slice, int64_t start);

}  // namespace hxs
