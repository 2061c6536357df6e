// SPDX-License-Identifier: BSD-3-Clause
// Writes an OpenVolumeMesh text file ("OVM ASCII"). Edges and faces are deduplicated and
// numbered in order of first use; each hex lists its six half-faces inward (OVM's
// convention), in OVM's hexahedral order (x-front, x-back, y-front, y-back, z-front, z-back
// of OVM's own corner numbering, see ovm_hex_numbering.hpp), so OpenVolumeMesh's
// HexahedralMesh accepts the cells as they are. Coordinates use %.17g. OVM files written
// here carry no data arrays.
#pragma once
#include <string>

#include "core/hex_mesh.hpp"

namespace hxs {

/// Atomic (see AtomicFileWriter). Throws Error(InvalidMesh) for a hex that repeats a vertex
/// (OVM cannot store a zero-length edge) and Error(Io) on write failure.
void write_ovm(const std::string& path, const HexMesh& mesh);

}  // namespace hxs
