// SPDX-License-Identifier: BSD-3-Clause
// Writes an ASCII MEDIT .mesh file: MeshVersionFormatted 2 (double precision), Dimension 3,
// Vertices (reference = id of the first node set holding the vertex, else 0),
// Quadrilaterals (the sides of the side sets, reference = side set id, vertices
// counter-clockwise seen from outside the owning hex; only when there are side sets),
// Hexahedra (1-based, VTK_HEXAHEDRON order, reference = element block id, else 0), End.
// Coordinates use %.17g, so they read back exactly. MEDIT has no data arrays and no set names:
// neither is written, and a vertex in several node sets keeps only the first.
#pragma once
#include <string>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_sets.hpp"

namespace hxs {

/// Atomic (see AtomicFileWriter); throws Error(Io) on failure.
void write_medit(const std::string& path, const HexMesh& mesh, const MeshSets& sets = {});

}  // namespace hxs
