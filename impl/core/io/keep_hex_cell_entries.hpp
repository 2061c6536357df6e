// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <vector>

#include "core/io/mesh_io.hpp"

namespace hxs {

/// Readers skip non-hex cells; a cell array read for all cells then keeps only the entries of
/// the cells that became hexes, in order. is_hex has one flag per cell of the file.
void keep_hex_cell_entries(const std::vector<char>& is_hex, DataArray& array);

}  // namespace hxs
