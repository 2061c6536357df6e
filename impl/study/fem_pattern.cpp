// SPDX-License-Identifier: BSD-3-Clause
#include "study/fem_pattern.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace hxs {

FemPattern::FemPattern(const std::vector<int64_t>& hexes, int64_t num_vertices, int components)
    : components_(components), num_hexes_(static_cast<int64_t>(hexes.size() / 8)), hexes_(hexes) {
  if (components < 1 || components > 3 || hexes.size() % 8 != 0)
    throw Error(ErrorCode::InvalidArgument, "FEM pattern of " + std::to_string(components) + " components over " +
                                                std::to_string(hexes.size()) + " hex vertex ids");
  for (int64_t v : hexes)
    if (v < 0 || v >= num_vertices)
      throw Error(ErrorCode::InvalidArgument, "FEM pattern: vertex " + std::to_string(v) + " of " + std::to_string(num_vertices));
  // Vertex neighbourhoods first (sorted, unique), then each vertex column expanded to its
  // `components` dof columns; rows stay sorted because a vertex's dofs are consecutive.
  std::vector<std::vector<int64_t>> near(static_cast<size_t>(num_vertices));
  for (int64_t h = 0; h < num_hexes_; ++h)
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) near[static_cast<size_t>(hexes[8 * h + b])].push_back(hexes[8 * h + a]);
  int64_t nnz = 0;
  for (std::vector<int64_t>& n : near) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    nnz += static_cast<int64_t>(n.size()) * components * components;
  }
  if (nnz > std::numeric_limits<int32_t>::max())
    throw Error(ErrorCode::OutOfMemory, "FEM pattern of " + std::to_string(nnz) + " entries (at most 2^31 - 1)");
  const int64_t dofs = components * num_vertices;
  zero_.resize(dofs, dofs);
  zero_.resizeNonZeros(nnz);
  int32_t* outer = zero_.outerIndexPtr();
  int32_t* inner = zero_.innerIndexPtr();
  int64_t at = 0;
  for (int64_t v = 0; v < num_vertices; ++v)
    for (int c = 0; c < components; ++c) {
      outer[components * v + c] = static_cast<int32_t>(at);
      for (int64_t u : near[static_cast<size_t>(v)])
        for (int r = 0; r < components; ++r) inner[at++] = static_cast<int32_t>(components * u + r);
    }
  outer[dofs] = static_cast<int32_t>(at);
  std::fill(zero_.valuePtr(), zero_.valuePtr() + nnz, 0.0);

  const int64_t n = 8 * components;
  slots_.resize(static_cast<size_t>(num_hexes_ * n * n));
  for (int64_t h = 0; h < num_hexes_; ++h)
    for (int64_t j = 0; j < n; ++j) {
      const int64_t col = components * hexes[8 * h + j / components] + j % components;
      const int32_t* begin = inner + outer[col];
      const int32_t* end = inner + outer[col + 1];
      for (int64_t i = 0; i < n; ++i) {
        const int32_t row = static_cast<int32_t>(components * hexes[8 * h + i / components] + i % components);
        slots_[static_cast<size_t>(h * n * n + j * n + i)] = static_cast<int32_t>(std::lower_bound(begin, end, row) - inner);
      }
    }
}

}  // namespace hxs
