// SPDX-License-Identifier: BSD-3-Clause
// Padding (§4.4, "a process similar to the padding [77]"; pillowing, Mitchell & Tautges 1995):
// one layer of hexes over the whole boundary. A sweep puts valence-1 boundary edges on the rims
// of its end regions; on a smooth end (a sphere's pole) the two boundary faces there are
// nearly coplanar, so the hex between them is flat whatever smoothing does. After padding those
// edges are interior (valence 3) and every boundary edge has valence 2.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hxs {

struct PaddedMesh {
  std::vector<double> coordinates;  ///< #vertices × 3: the input's, then one inner copy per boundary vertex
  std::vector<int64_t> hexes;       ///< #hexes × 8: the input's (boundary vertices replaced by their copies), then one per boundary quad
  std::vector<int64_t> copy_of;     ///< per vertex: the input boundary vertex it copies, or -1
};

/// Every boundary vertex v gets an inner copy at v - depth · d · n, n its unit normal (the
/// boundary quads' area-weighted one) and d the smallest of its hexes' reaches along -n (how
/// deep each hex goes below v). The input's hexes use the copies; each boundary quad
/// gets a hex between its copy (bottom) and itself (top), so orientation is kept. The original
/// boundary vertices stay where they are and remain the boundary. Precondition: a manifold mesh
/// with a closed boundary, 0 < depth < 1. Linear time.
PaddedMesh pad_boundary(const HexMesh& mesh, double depth);

}  // namespace hxs
