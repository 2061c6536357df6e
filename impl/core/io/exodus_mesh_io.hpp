// SPDX-License-Identifier: BSD-3-Clause
// Exodus II through libexodusii (Sandia's C API over NetCDF; Debian libexodusii-dev). Built
// only when the library is found (HXS_HAVE_EXODUS).
//
// Reading: coordinates (2-D files get z = 0), element blocks of type HEX/HEX8/HEXAHEDRON
// become the mesh and its element blocks (id, name); other blocks are skipped with a note;
// node sets and side sets keep their ids and names (side numbers 1..6 of the Exodus HEX8
// convention become local faces 0..5, sides on skipped elements are dropped with a note);
// element variables defined on every hex block and nodal variables of the last time step
// become Float64 arrays; an element number map that permutes 1..#hexes restores the hex
// order a writer recorded. A file that is not Exodus, truncated or lying throws
// Error(Format, "file: Exodus: problem"); counts are checked against the file size before
// anything is allocated.
//
// Writing: one element block per ElementBlock (its hexes in ascending order), unblocked hexes
// in one more block named "unblocked"; the element number map records each element's hex id
// (+1), so a read gives the hexes back in their order. Node sets, side sets (Exodus side =
// exodus_side_of_face), and every data array as variables at time step 1 (time 0): cell
// arrays as element variables, point arrays as nodal variables, a k-component array as k
// variables name_0 .. name_{k-1}. Written to a temporary file beside the target and renamed.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

/// Exodus HEX8 side (1..6) of local face f (hex_reference.hpp): 0→4, 1→2, 2→1, 3→3, 4→5, 5→6.
int exodus_side_of_face(int face);
/// Local face (0..5) of Exodus HEX8 side s (1..6), -1 if out of range.
int face_of_exodus_side(int side);

ReadResult read_exodus(const std::string& file, std::string_view bytes);
void write_exodus(const std::string& path, const HexMesh& mesh, const MeshSets& sets,
                  const std::vector<DataArray>& arrays);

}  // namespace hxs
