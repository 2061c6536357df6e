// SPDX-License-Identifier: BSD-3-Clause
// Strict reader of OpenVolumeMesh text files (.ovm, "OVM ASCII"): Vertices (x y z), Edges
// (vertex pairs; half-edge 2i runs from the first vertex of edge i to the second, 2i+1 back),
// Faces (half-edge cycles; half-face 2i is face i as listed, 2i+1 the same face reversed) and
// Polyhedra (half-face lists). OVM orients a cell's half-faces inward (their normals point
// into the cell; see ovm_hex_numbering.hpp). A polyhedron of six quadrilateral half-faces is
// rebuilt as a hex in VTK_HEXAHEDRON order: when its half-faces come in OVM's hexahedral
// order (as OVM's HexahedralMesh and write_ovm write them) each corner is the vertex its
// three faces share, giving OVM's own corner numbering converted to VTK's; otherwise its
// first half-face is the bottom and each bottom corner's third neighbour the corner above.
// All six faces must then match. A positively oriented OVM hex gives a positively oriented
// hex here. Other polyhedra (tets, prisms, ...) are skipped and
// counted in the notes; property blocks after Polyhedra are ignored with a note. Entries are
// one per line as OVM writes them. Ids out of range, half-edge cycles that do not close,
// six-quad polyhedra that are not closed consistently oriented cubes, NaN/Inf coordinates,
// counts that cannot fit in the file and stray tokens throw Error(Format, "file:line: ...");
// "OVM BINARY" throws Error(Unsupported).
#pragma once
#include <string>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

ReadResult read_ovm(const std::string& file, std::string_view bytes);

}  // namespace hxs
