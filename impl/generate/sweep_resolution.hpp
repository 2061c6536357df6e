// SPDX-License-Identifier: BSD-3-Clause
// Cell counts of every tube of a branching sweep (§4.4, "the same number of samples along the
// red segments"): tube t has nU_t cells along its sides 0 and 2 and nV_t along 1 and 3. At a
// junction, in its standard frame (sweep_corners.hpp), the parts' counts across the split equal
// the whole's and their counts along it add up to the whole's, so no T-junction arises. Counts
// start from the desired (geometric) values and are fixed one by one, each junction deriving
// what it can, parts before wholes.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/sweep_corners.hpp"
#include "generate/sweep_graph.hpp"

namespace hxs {

/// desired[t] = {nU, nV} as real numbers. Returns {nU_t, nV_t} >= 1 per tube satisfying every
/// junction. Throws Error(Unsupported) when the junctions contradict each other (a part would
/// need fewer than one cell).
std::vector<std::array<int64_t, 2>> solve_sweep_resolution(const SweepGraph& graph,
                                                          const std::vector<JunctionFrame>& frames,
                                                          const std::vector<std::array<double, 2>>& desired);

/// The counts of tube t in a frame rotated by `rotation`: {along frame sides 0/2, along 1/3}.
inline std::array<int64_t, 2> frame_counts(const std::array<int64_t, 2>& counts, int rotation) {
  return rotation % 2 == 0 ? counts : std::array<int64_t, 2>{{counts[1], counts[0]}};
}

}  // namespace hxs
