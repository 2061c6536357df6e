// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/progress.hpp"
#include "structure/base_complex.hpp"

namespace hxs {

/// Parameterises every component as a structured block, as parameterisation and spline
/// fitting need: from any hex, walk across opposite faces towards -i, -j, -k (the first hex's
/// local u, v, w axes) to a corner hex, then enumerate the block row by row (i fastest),
/// carrying each hex's local frame across the shared quads. The component is a topological
/// cube when the walk visits each of its hexes exactly once, every face of every hex is a patch
/// face exactly at the block's extremes and otherwise leads to the neighbouring position, each
/// block side is one patch (6 distinct), each block edge is exactly one base-complex edge (12
/// distinct, as long as the block) and the 8 block corners are nodes. Then hex_ijk, dims,
/// corners, edges and sides are filled; otherwise the component is marked degenerate with the
/// reason in bc.problems (its hexes get (0,0,0)). Every walk is bounded by the component's size.
/// Linear in the number of hexes.
void parameterise_components(const HexMesh& mesh, const HexTopology& topology, const std::vector<int32_t>& quad_patch,
                             const std::vector<int32_t>& edge_of_mesh_edge, BaseComplex& bc, const Progress& progress);

}  // namespace hxs
