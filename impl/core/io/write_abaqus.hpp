// SPDX-License-Identifier: BSD-3-Clause
// Writes an Abaqus input file (.inp, keyword format of the Abaqus Keywords Reference): *NODE
// (1-based ids, %.17g coordinates), one *ELEMENT, TYPE=C3D8 per element block with ELSET =
// the block's name (unblocked hexes in ELSET=HEXES; C3D8 uses the VTK_HEXAHEDRON corner
// order), *NSET per node set, and per side set an *ELSET per face label plus a
// *SURFACE, TYPE=ELEMENT listing "elset, Sn". Element ids are hex id + 1. Face map (C3D8
// faces S1..S6 = w=0, w=1, v=0, u=1, v=1, u=0): face 0→S6, 1→S4, 2→S3, 3→S5, 4→S1, 5→S2.
// Names are upper-cased, characters other than letters, digits and '_' become '_', and a
// name starting with a digit gets a leading 'S'. Written only: there is no Abaqus reader.
#pragma once
#include <string>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_sets.hpp"

namespace hxs {

/// C3D8 face label (1..6) of local face f (hex_reference.hpp).
int abaqus_face_label(int face);

/// Atomic (see AtomicFileWriter); throws Error(Io) on failure.
void write_abaqus(const std::string& path, const HexMesh& mesh, const MeshSets& sets);

}  // namespace hxs
