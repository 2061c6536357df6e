// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace hxs {

/// One connected component of a level set L_i of the sweep function (§4.1.2): a triangle
/// mesh oriented with its normals along grad u, #vertices × 3 coordinates, #triangles × 3 ids.
struct Slice {
  double value = 0;                  ///< u on the slice
  std::vector<double> coordinates;
  std::vector<int64_t> triangles;
  std::vector<std::vector<int64_t>> boundary_loops;  ///< vertex ids, counter-clockwise about grad u
  int64_t euler = 0;                 ///< V - E + F
  int64_t tet = -1;                  ///< a tet of the tet mesh the slice passes through (or, for an
                                     ///< end region, one at its surface): links slices across levels
  int64_t num_vertices() const { return static_cast<int64_t>(coordinates.size() / 3); }
  int64_t num_triangles() const { return static_cast<int64_t>(triangles.size() / 3); }
  /// A topological disk: one boundary loop and Euler characteristic 1.
  bool is_disk() const { return boundary_loops.size() == 1 && euler == 1 && boundary_loops[0].size() >= 3; }
  const std::vector<int64_t>& boundary() const { return boundary_loops.front(); }
};

/// Splits a triangle soup into connected slices, computing loops and Euler characteristic.
/// A slice whose boundary is pinched (a vertex with two outgoing boundary edges) gets no loops.
/// `triangle_tets` (one per triangle, or empty) gives each slice its `tet`.
std::vector<Slice> split_slices(double value, const std::vector<double>& coordinates,
                                const std::vector<int64_t>& triangles, const std::vector<int64_t>& triangle_tets = {});

}  // namespace hxs
