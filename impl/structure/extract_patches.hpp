// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_topology.hpp"
#include "core/progress.hpp"
#include "structure/base_complex.hpp"

namespace hxs {

/// Extracts the base-complex patches (Algorithm 1, "decompose separation surfaces into
/// patches"): every quad around the first mesh edge of each base-complex edge that is not yet in
/// a patch seeds a flood fill, which crosses mesh edges that are not on base-complex edges to
/// the quad straight ahead and never takes two faces of one hex (so it follows the separation
/// surface and stops at the boundary). Base-complex edges met form the patch's border; a proper
/// patch has 4, ordered into a cycle with its 4 corner nodes. Fills the patch_quad_offsets,
/// patch_quads, patch_edge_offsets, patch_edges, patch_nodes and patch_degenerate fields of
/// `bc` (which must hold nodes and edges) and returns the patch of every quad (-1: none).
/// `edge_of_mesh_edge` is the base-complex edge of every mesh edge (-1: none). Linear in the
/// quads visited.
std::vector<int32_t> extract_patches(const HexTopology& topology, const std::vector<int32_t>& edge_of_mesh_edge,
                                     BaseComplex& bc, const Progress& progress);

}  // namespace hxs
