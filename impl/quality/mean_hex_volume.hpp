// SPDX-License-Identifier: BSD-3-Clause
// The reference volume of the size metrics as vtkMeshQuality takes it: the plain mean of the
// signed Verdict hex volumes (Jacobian at the centre, clamped to +-1e30).
#pragma once

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"

namespace hxs {

/// Sum of the volumes in hex order divided by #hexes, so the bits equal VTK's; 0 for a mesh
/// without hexes. Uses `threads` threads (0 = all) for the volumes and 8 bytes per hex.
double mean_hex_volume(const HexMesh& mesh, int threads = 0, const Progress& progress = {});

}  // namespace hxs
