// SPDX-License-Identifier: BSD-3-Clause
// Sizes of slices that choose the sweep's resolution and layers: area, centroid, the lengths of
// the four sides between corners, and how far the sweep moves from one slice to the next.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "generate/slice.hpp"

namespace hxs {

double slice_area(const Slice& s);
/// Area-weighted centroid of the triangles.
Eigen::Vector3d slice_centroid(const Slice& s);
/// Lengths of the four boundary sides between consecutive corners (loop positions).
std::array<double, 4> slice_side_lengths(const Slice& s, const std::array<int64_t, 4>& corners);
/// How far the sweep moves from slice a to slice b: the smaller of the centroids' distance and
/// the mean distance of b's boundary points to a's boundary (at most 128 points each). Near a
/// small end region the level sets are nested domes sharing almost one rim; measured by the
/// centroid alone, layers there would pinch to nothing at the rim.
double sweep_step(const Slice& a, const Slice& b);

}  // namespace hxs
