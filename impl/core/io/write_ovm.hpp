// SPDX-License-Identifier: BSD-3-Clause
// Writes an OpenVolumeMesh text file ("OVM ASCII"). Edges and faces are the mesh's own
// deduplicated edges and quads (HexMesh::topology(), in its numbering); each hex lists its
// six half-faces inward (OVM's
// convention), in OVM's hexahedral order (x-front, x-back, y-front, y-back, z-front, z-back
// of OVM's own corner numbering, see ovm_hex_numbering.hpp), so OpenVolumeMesh's
// HexahedralMesh accepts the cells as they are. Coordinates use %.17g. OVM files written
// here carry no data arrays.
#pragma once
#include <string>

#include "core/hex_mesh.hpp"

namespace hxs {

/// Atomic (see AtomicFileWriter). Throws Error(InvalidMesh) for a hex that repeats a vertex
/// (OVM cannot store a zero-length edge) or two hexes whose shared quad has its corners in
/// different cyclic orders, and Error(Io) on write failure. Builds the mesh's topology
/// (linear time) if it was not built yet.
void write_ovm(const std::string& path, const HexMesh& mesh);

}  // namespace hxs
