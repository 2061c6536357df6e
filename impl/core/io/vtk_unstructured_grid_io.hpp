// SPDX-License-Identifier: BSD-3-Clause
// VTK XML unstructured grids (.vtu) through VTK's vtkXMLUnstructuredGridReader/Writer; built
// only with VTK (the header includes no VTK). VTK's own messages are captured by observers
// (nothing is printed) and become errors: Error(Format, "file: VTK: <message>") for a file
// VTK cannot parse. What VTK returns is checked as strictly as the hand-written readers
// check their input: cell types and node counts, ids in range, finite coordinates. Hexahedra
// (12) are kept, voxels (11) become hexahedra, 8-id cells of type 10 follow
// ReadOptions::accept_hex_as_cell_type_10, other cells are skipped with a note; point and cell
// data arrays of numeric types are returned as DataArray (cell data of the hexahedra only).
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_io.hpp"

namespace hxs {

/// `bytes` is the file's content (VTK parses it from memory, so the file is opened once).
ReadResult read_vtu(const std::string& file, std::string_view bytes, const ReadOptions& options);

/// Writes `mesh` and `arrays` (checked by validate_data_arrays) as a .vtu with appended raw
/// (not base64) zlib-compressed data, Float64 points and arrays, Int64 ids, atomically (VTK
/// writes to a string, which AtomicFileWriter puts on disk). Throws Error(Io) on failure.
void write_vtu(const std::string& path, const HexMesh& mesh, const std::vector<DataArray>& arrays);

}  // namespace hxs
