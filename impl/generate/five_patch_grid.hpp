// SPDX-License-Identifier: BSD-3-Clause
// The 2D skeletal structure of a slice in its square domain (§4.2.3, §4.4, Fig. 4.9): an inner
// quad Q and four side patches between Q and the square's sides, each a grid of quads: Q has
// nU × nV cells, each side patch nU (or nV) × nR. Q's corners are the only vertices in three
// quads; every boundary vertex is in two, so a sweep of it has five components.
// The connectivity is fixed; where Q lies in the square is a layout (place_five_patch_grid):
// the uniform one (Q = [a, 1-a]²) or one per slice from its distance field (inner_quad_layout).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hxs {

struct FivePatchGrid {
  int64_t nu = 0, nv = 0, nr = 0;
  std::vector<double> points;   ///< #points × 2 in [0,1]^2: the uniform layout
  std::vector<int64_t> quads;   ///< #quads × 4, counter-clockwise
  std::vector<uint8_t> on_boundary;  ///< per point: on the square's boundary
  /// Q's boundary loop counter-clockwise from its corner (0, 0): the (i, j) of each position,
  /// i in [0, nU], j in [0, nV]. Positions 0, nU, nU + nV, 2nU + nV are Q's corners.
  std::vector<std::array<int64_t, 2>> loop;
  std::vector<int64_t> inner;   ///< (nV + 1) × (nU + 1) point ids of Q, row j, column i
  std::vector<int64_t> rings;   ///< nR × #loop point ids: ring r (0 = the square's side) at loop position k
  /// Per point: (i, j, r), Q's point (i, j) (r = nR) or ring r at the loop position of Q's
  /// boundary point (i, j).
  std::vector<std::array<int64_t, 3>> location;
  int64_t num_points() const { return static_cast<int64_t>(points.size() / 2); }
  int64_t num_quads() const { return static_cast<int64_t>(quads.size() / 4); }
  /// Grid point of Q's point (i, j).
  int64_t q_point(int64_t i, int64_t j) const { return inner[static_cast<size_t>(j * (nu + 1) + i)]; }
  /// Loop position of a point (i, j) on Q's boundary (a corner: the side starting there).
  int64_t loop_position(int64_t i, int64_t j) const {
    if (j == 0) return i;
    if (i == nu) return nu + j;
    if (j == nv) return nu + nv + (nu - i);
    return (2 * nu + nv + (nv - j)) % static_cast<int64_t>(loop.size());
  }
  /// Grid point of ring r at loop position k; r == nR is Q's boundary itself.
  int64_t ring_point(int64_t k, int64_t r) const {
    return r == nr ? q_point(loop[static_cast<size_t>(k)][0], loop[static_cast<size_t>(k)][1])
                   : rings[static_cast<size_t>(r) * loop.size() + static_cast<size_t>(k)];
  }
  /// The square's boundary point of loop position k: (i / nU, j / nV).
  std::array<double, 2> side_point(size_t k) const {
    return {{double(loop[k][0]) / double(nu), double(loop[k][1]) / double(nv)}};
  }
};

/// nU, nV >= 1 cells of Q; nR >= 1 layers of the side patches; 0 < a < 1/2 the offset of Q in
/// the uniform layout.
FivePatchGrid five_patch_grid(int64_t nu, int64_t nv, int64_t nr, double a);

/// Grid points (#points × 2) for Q's boundary at `q_loop` (#loop × 2 square points, loop order):
/// Q's inside by the Coons patch of its four sides, side-patch points blended linearly from the
/// square's side (ring 0) to Q.
std::vector<double> place_five_patch_grid(const FivePatchGrid& grid, const std::vector<double>& q_loop);

}  // namespace hxs
