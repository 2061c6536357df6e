// SPDX-License-Identifier: BSD-3-Clause
// Hand-written strict reader of legacy VTK unstructured grids (.vtk), ASCII and BINARY
// (big-endian), versions 2.0 to 5.1: CELLS in the classic "n size" layout and in the 5.1
// OFFSETS/CONNECTIVITY layout; POINT_DATA and CELL_DATA with SCALARS (+LOOKUP_TABLE),
// COLOR_SCALARS, VECTORS, NORMALS, TEXTURE_COORDINATES, TENSORS, TENSORS6, GLOBAL_IDS,
// PEDIGREE_IDS and FIELD arrays of any numeric type; METADATA blocks are skipped.
//
// Cells: type 12 (hexahedron) is read as is; type 11 (voxel) becomes a hexahedron with its
// corners reordered; every other known type is skipped and counted in the notes; cells of
// type 10 (tetra) that carry 8 ids are refused unless ReadOptions::accept_hex_as_cell_type_10
// is set, then read as hexahedra. Cell data keep only the entries of the hexahedra read.
// Unknown cell types, node counts that do not match the type, ids out of range, NaN/Inf
// coordinates, counts that disagree or cannot fit in the file, truncated binary blocks and
// stray tokens throw Error(Format, "file:line: problem"); bit and string arrays throw
// Error(Unsupported). Binary "long"/"unsigned_long"/"vtkIdType" values are 8 bytes (what
// 64-bit VTK writes). Data arrays may hold NaN/Inf; coordinates may not.
#pragma once
#include <string>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

/// `file` names the input in messages; `bytes` is its whole content.
ReadResult read_legacy_vtk(const std::string& file, std::string_view bytes, const ReadOptions& options);

}  // namespace hxs
