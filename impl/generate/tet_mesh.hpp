// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

namespace hxs {

/// A tetrahedral mesh: #vertices × 3 coordinates and #tets × 4 vertex ids (positive volume).
/// Made by tetgen_tetrahedralize(); its first vertices are the input surface's, in order.
struct TetMesh {
  std::vector<double> coordinates;
  std::vector<int64_t> tets;
  int64_t num_vertices() const { return static_cast<int64_t>(coordinates.size() / 3); }
  int64_t num_tets() const { return static_cast<int64_t>(tets.size() / 4); }
};

}  // namespace hxs
