// SPDX-License-Identifier: BSD-3-Clause
// Corner chains across the slices of a sweep (§4.2.2, Algorithms 2 and 3): corners matched
// from slice to slice (where the eigenvalue ratio is below ε the previous corners' nearest
// boundary points are taken instead of the slice's own), then smoothed by the Schoenberg
// variation-diminishing spline iteration: each interior control point is replaced by the
// boundary point of its slice nearest to the cubic B-spline through the chain evaluated at
// its Greville abscissa, (P_{i-1} + 4 P_i + P_{i+1}) / 6.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/slice.hpp"
#include "generate/slice_corners.hpp"

namespace hxs {

/// One disk slice per sweep position, in sweep order, with its own PCA corners. Returns the 4
/// corner loop positions per slice, counter-clockwise, chain j passing through corner j of
/// every slice. Deterministic; O(#slices · loop length · iterations).
std::vector<std::array<int64_t, 4>> match_corner_chains(const std::vector<const Slice*>& slices,
                                                        const std::vector<SliceCorners>& own, double epsilon,
                                                        int64_t iterations);

}  // namespace hxs
