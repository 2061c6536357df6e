// SPDX-License-Identifier: BSD-3-Clause
// Writes a legacy VTK unstructured grid ("# vtk DataFile Version 3.0", classic CELLS layout,
// which every VTK-reading tool understands), ASCII or BINARY (big-endian). Coordinates and
// data are doubles, ASCII with %.17g so they read back exactly. Arrays of one component
// become SCALARS (with LOOKUP_TABLE default), others FIELD arrays, under POINT_DATA or
// CELL_DATA. Names are written with VTK's %XX escaping of blanks and unsafe bytes.
#pragma once
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_io_types.hpp"

namespace hxs {

/// Atomic (see AtomicFileWriter). `arrays` must have been checked by validate_data_arrays().
/// Throws Error(Io) on write failure and Error(Unsupported) when a binary body cannot hold
/// the mesh (its CELLS block uses 32-bit integers).
void write_legacy_vtk(const std::string& path, const HexMesh& mesh, const std::vector<DataArray>& arrays,
                      bool binary);

}  // namespace hxs
