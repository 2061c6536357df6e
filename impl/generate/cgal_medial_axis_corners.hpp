// SPDX-License-Identifier: BSD-3-Clause
// The two-endpoint corner rule of §4.2.1 (Algorithm 2): the medial axis of a flattened slice,
// from its boundary resampled and lightly smoothed, as the dual tree of the constrained
// Delaunay triangulation of the boundary polygon (CGAL, GPL-3: libhexstruct_generate only);
// leaf branches (leaf to junction) cut off by less than `prune_fraction` of the slice's area are
// removed, smallest first (a branch's area is that of its triangles and of the branches already
// cut from them). When two end points remain, each is traced inwards until
// the foot points of the current medial point are separated by more than `separation_degrees`
// (120°); those four foot points are the corners. Otherwise the caller uses the PCA box.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/slice.hpp"

namespace hxs {

struct MedialCorners {
  bool found = false;                 ///< the two-endpoint rule applied
  int64_t end_points = 0;             ///< end points of the pruned medial axis
  std::array<int64_t, 4> loop_index{};  ///< when found: boundary loop positions, counter-clockwise
};

/// `flat`: #vertices × 2, counter-clockwise (cgal_lscm). Deterministic; O(n log n) in the
/// resampled boundary size (at most 256 points).
MedialCorners medial_axis_corners(const Slice& slice, const std::vector<double>& flat, double prune_fraction = 0.1,
                                  double separation_degrees = 120.0);

}  // namespace hxs
