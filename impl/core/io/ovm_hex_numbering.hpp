// SPDX-License-Identifier: BSD-3-Clause
// OpenVolumeMesh's hexahedron numbering (its HexahedralMeshTopologyKernel), used by the OVM
// reader and writer. OVM corners: 0-1-2-3 the x-front face, counter-clockwise seen from the
// front (from outside); 4, 5, 6, 7 behind 0, 3, 2, 1. The x-front face is VTK's bottom with
// its order reversed, so VTK corner k is OVM corner kOvmToVtk[k] (1 and 3 swapped; the map is
// its own inverse). OVM orients a cell's half-faces inward: their normals (right hand)
// point into the cell, which is how OVM's add_cell builds them and how
// OpenVolumeMesh's own Cylinder.ovm test file stores all 288 of its hexes.
#pragma once

namespace hxs::ovm_hex {

inline constexpr int kOvmToVtk[8] = {0, 3, 2, 1, 4, 5, 6, 7};

/// The six half-faces of a hex in OVM's required order (x-front, x-back, y-front, y-back,
/// z-front, z-back), as OVM corner cycles, oriented inward.
inline constexpr int kFaces[6][4] = {{3, 2, 1, 0}, {7, 6, 5, 4}, {1, 2, 6, 7}, {4, 5, 3, 0}, {1, 7, 4, 0}, {2, 3, 5, 6}};

}  // namespace hxs::ovm_hex
