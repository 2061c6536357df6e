// SPDX-License-Identifier: BSD-3-Clause
// Corners of every slice of a branching sweep (§4.2.2, §4.3.1): each tube's corner chains are
// matched and smoothed as in match_corner_chains, and where tubes meet at a junction the single
// tube ("whole") takes its corners from the two others ("parts"), so that the parts' inner quads
// split the whole's along one grid line (Fig. 4.6). In a junction's standard frame the whole's
// corners 0..3 are the parts' corners: part A gives corners 3 and 0 and faces part B with its
// side 1, part B gives corners 1 and 2 and faces A with its side 3; each tube's own corner
// labels relate to the frame by a rotation (its corner k + s is the frame's corner k).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/slice.hpp"
#include "generate/slice_corners.hpp"
#include "generate/sweep_graph.hpp"

namespace hxs {

struct JunctionFrame {
  int whole_rotation = 0;           ///< the whole's corner k + s is frame corner k
  std::array<int64_t, 2> part{{-1, -1}};  ///< tube ids of parts A and B
  std::array<int, 2> part_rotation{{0, 0}};
};

struct SweepCorners {
  std::vector<std::vector<std::array<int64_t, 4>>> corners;  ///< [level][component]: loop positions
  std::vector<JunctionFrame> frames;                          ///< per junction
};

/// The slice at a junction's end of tube t (its last slice if the junction is above it).
SliceRef junction_slice(const SweepGraph& graph, int64_t junction, int64_t tube);

/// own[level][component]: each slice's own corners (medial axis or PCA box). Throws
/// Error(Unsupported) when a tube that is the whole at two junctions cannot take both (its
/// corners do not split two and two between the parts), or the parts give no valid whole.
SweepCorners sweep_corners(const std::vector<std::vector<Slice>>& levels,
                           const std::vector<std::vector<SliceCorners>>& own, const SweepGraph& graph, double epsilon,
                           int64_t svdsa_iterations);

}  // namespace hxs
