// SPDX-License-Identifier: BSD-3-Clause
// Strict reader of ASCII MEDIT .mesh files (as HexaLab and many papers publish hex meshes):
// MeshVersionFormatted, Dimension 3, Vertices (x y z ref), Hexahedra (8 ids + ref, 1-based,
// VTK_HEXAHEDRON corner order), End. Keywords are case-insensitive, counts may sit on the next
// line, '#' starts a comment. Quadrilaterals (or Quads) with a non-zero reference become side
// sets (id = reference; each must be a face of a hexahedron), non-zero vertex references node
// sets and non-zero hex references element blocks (ids = the positive references). The other
// standard sections (Edges, Triangles, Tetrahedra, Prisms, Pyramids, Corners, Ridges, Required*, Normals, Tangents,
// NormalAt*, TangentAt*, P2/Q2 elements) are read, checked to be numbers and skipped; the
// notes say what was skipped and how many. Vertex and hex references are returned as
// integer (Int32, Int64 if one needs it) arrays named "ref" (point and cell) when any is
// non-zero. Unknown sections, a missing
// End, ids outside 1..#vertices, NaN/Inf coordinates, counts that cannot fit in the file and
// stray tokens throw Error(Format, "file:line: problem").
#pragma once
#include <string>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

ReadResult read_medit(const std::string& file, std::string_view bytes);

}  // namespace hxs
