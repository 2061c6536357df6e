// SPDX-License-Identifier: BSD-3-Clause
// Writing VTK XML unstructured grids (.vtu) through VTK's vtkXMLUnstructuredGridWriter; built
// only with VTK (the header includes no VTK). VTK's messages are captured by observers
// (nothing is printed). Reading is ours (read_vtu.hpp): no input byte reaches VTK.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_io_types.hpp"

namespace hxs {

/// Writes `mesh` and `arrays` (checked by validate_data_arrays) as a .vtu with appended raw
/// (not base64) zlib-compressed data, Float64 points and arrays, Int64 ids, atomically (VTK
/// writes to a string, which AtomicFileWriter puts on disk). Throws Error(Io) on failure.
void write_vtu(const std::string& path, const HexMesh& mesh, const std::vector<DataArray>& arrays);

}  // namespace hxs
