// SPDX-License-Identifier: BSD-3-Clause
// Checks the data arrays a writer is asked to put beside a mesh.
#pragma once
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_io_types.hpp"

namespace hxs {

/// Throws Error(InvalidArgument) unless every array has a non-empty name, components >= 1,
/// exactly (#hexes or #vertices) × components values, and no two arrays of the same
/// association share a name.
void validate_data_arrays(const HexMesh& mesh, const std::vector<DataArray>& arrays);

}  // namespace hxs
