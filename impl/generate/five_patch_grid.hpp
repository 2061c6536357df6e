// SPDX-License-Identifier: BSD-3-Clause
// The 2D skeletal structure of a slice in its square domain (§4.2.3, §4.4, Fig. 4.9): an inner
// quad Q = [a, 1-a]^2 and four boundary patches between Q and the square's sides, each a grid
// of quads: Q has nU × nV cells, each side patch nU (or nV) × nR. Q's corners are the only
// vertices in three quads; every boundary vertex is in two (one at nothing), so a sweep of it
// has five components.
#pragma once
#include <cstdint>
#include <vector>

namespace hxs {

struct FivePatchGrid {
  std::vector<double> points;   ///< #points × 2, in [0,1]^2
  std::vector<int64_t> quads;   ///< #quads × 4, counter-clockwise
  std::vector<uint8_t> on_boundary;  ///< per point: on the square's boundary
  int64_t num_points() const { return static_cast<int64_t>(points.size() / 2); }
  int64_t num_quads() const { return static_cast<int64_t>(quads.size() / 4); }
};

/// nU, nV >= 1 cells of Q; nR >= 1 layers of the side patches; 0 < a < 1/2 the offset of Q.
/// Side patch points are blended linearly from the side to Q (corners along the diagonals).
FivePatchGrid five_patch_grid(int64_t nu, int64_t nv, int64_t nr, double a);

}  // namespace hxs
