// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/triangle_surface.hpp"

namespace hxs {

/// A tetrahedral mesh: #vertices × 3 coordinates and #tets × 4 vertex ids (positive volume).
/// Made by tetgen_tetrahedralize(): its first vertices are the boundary's (the input surface's,
/// in order, then the points TetGen added on it), the rest are inside.
struct TetMesh {
  std::vector<double> coordinates;
  std::vector<int64_t> tets;
  /// The boundary faces over the first boundary.num_vertices() vertices (same ids),
  /// counter-clockwise seen from outside; face t lies on input triangle boundary_source[t].
  TriangleSurface boundary;
  std::vector<int64_t> boundary_source;
  int64_t num_vertices() const { return static_cast<int64_t>(coordinates.size() / 3); }
  int64_t num_tets() const { return static_cast<int64_t>(tets.size() / 4); }
};

}  // namespace hxs
