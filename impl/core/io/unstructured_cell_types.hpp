// SPDX-License-Identifier: BSD-3-Clause
// The cell type codes of VTK's file formats (legacy .vtk and XML .vtu), with their names and
// node counts, so readers can check each cell and say what they skipped (hex_cell_filter.hpp). Codes and counts are
// those of VTK's vtkCellType.h (VTK 9.1).
#pragma once
#include <cstdint>
#include <string>

namespace hxs::vtk_cell {

inline constexpr int kTetra = 10;
inline constexpr int kVoxel = 11;
inline constexpr int kHexahedron = 12;

/// Lower-case name of a known cell type ("hexahedron", "quad"), or nullptr if the code is
/// not a VTK cell type.
const char* name(int64_t type);
/// Node count a cell of this type must have, or -1 when it varies (poly-vertex, polygon,
/// polyhedron, Lagrange and Bezier cells, ...). Only meaningful for known types.
int nodes(int64_t type);
/// "type 9 (quad)" for messages and notes.
std::string describe(int64_t type);

/// VTK_VOXEL numbers its corners like a pixel stack (0 1 3 2 / 4 5 7 6); voxel corner
/// kVoxelToHex[k] is hexahedron corner k.
inline constexpr int kVoxelToHex[8] = {0, 1, 3, 2, 4, 5, 7, 6};

}  // namespace hxs::vtk_cell
