// SPDX-License-Identifier: BSD-3-Clause
// The inner quad Q_i of a slice from its boundary distance field (§4.2.3, Fig. 4.2b): the
// distance to the boundary on the flattened slice, its iso-contour at d = d_max/3, Q's corners
// where the boundary corners' gradient lines meet the contour (the contour points whose
// nearest boundary point is nearest to the corner), and Q's sides sampled at the chord-length
// ratios of the boundary sides. The result is Q's boundary in the slice's square domain, the
// layout place_five_patch_grid() fills in.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "generate/five_patch_grid.hpp"
#include "generate/slice.hpp"

namespace hxs {

/// Distance from each slice vertex to the slice's boundary polyline in the flattening (exact
/// point-to-segment distance to the segment propagated from its neighbours, Dijkstra order),
/// and the boundary parameter of the nearest point (loop position + fraction of the segment).
struct BoundaryDistance {
  std::vector<double> distance;  ///< per vertex
  std::vector<int64_t> segment;  ///< per vertex: nearest boundary segment (loop position)
  double max_distance = 0;
};
BoundaryDistance boundary_distance(const Slice& slice, const std::vector<double>& flat);

struct InnerQuad {
  std::vector<double> q_loop;  ///< #grid loop × 2 square points; empty = no usable contour
  double offset = 0;           ///< d = d_max / 3 in flattened (≈ 3D) length
};

/// `flat`: the slice's flattening (#vertices × 2, counter-clockwise); `uv`: its square map
/// (SquareMap::uv); `corners`: 4 boundary loop positions. Empty q_loop when the contour is not
/// one loop around the slice's middle or its corners come out of order (callers fall back to
/// the uniform layout). O(#vertices log #vertices).
InnerQuad inner_quad_layout(const Slice& slice, const std::vector<double>& flat, const std::vector<double>& uv,
                            const std::array<int64_t, 4>& corners, const FivePatchGrid& grid);

}  // namespace hxs
