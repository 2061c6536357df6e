// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

namespace hxs {

/// A triangle surface (input of generation): #vertices × 3 coordinates, #triangles × 3
/// vertex ids, 0-based, counter-clockwise seen from outside.
struct TriangleSurface {
  std::vector<double> coordinates;
  std::vector<int64_t> triangles;
  int64_t num_vertices() const { return static_cast<int64_t>(coordinates.size() / 3); }
  int64_t num_triangles() const { return static_cast<int64_t>(triangles.size() / 3); }
};

}  // namespace hxs
