// SPDX-License-Identifier: BSD-3-Clause
// Writes an ASCII MEDIT .mesh file: MeshVersionFormatted 2 (double precision), Dimension 3,
// Vertices (reference 0), Hexahedra (1-based, VTK_HEXAHEDRON order, reference 0), End.
// Coordinates use %.17g, so they read back exactly. MEDIT has no data arrays: none are written.
#pragma once
#include <string>

#include "core/hex_mesh.hpp"

namespace hxs {

/// Atomic (see AtomicFileWriter); throws Error(Io) on failure.
void write_medit(const std::string& path, const HexMesh& mesh);

}  // namespace hxs
