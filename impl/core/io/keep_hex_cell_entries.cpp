// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/keep_hex_cell_entries.hpp"

namespace hxs {

void keep_hex_cell_entries(const std::vector<char>& is_hex, DataArray& array) {
  if (!array.on_cells) return;
  const size_t width = static_cast<size_t>(array.components);
  std::vector<double> kept;
  kept.reserve(array.values.size());
  for (size_t c = 0; c < is_hex.size() && (c + 1) * width <= array.values.size(); ++c)
    if (is_hex[c]) kept.insert(kept.end(), array.values.begin() + c * width, array.values.begin() + (c + 1) * width);
  array.values = std::move(kept);
}

}  // namespace hxs
