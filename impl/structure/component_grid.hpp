// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/id_span.hpp"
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
/// A source of block parameterisations known from an earlier extraction (reextract_structure):
/// for component c with hexes `hexes` (ascending) it may write the ijk and frame of each of
/// them into the two arrays and the block dimensions into dims and return true; false means
/// unknown. Known blocks are only
/// checked and read off (sides, edges, corners), and parameterised afresh if the checks fail,
/// so the result is the same as without it. Called from several threads at once.
using KnownBlocks = std::function<bool(ComponentId c, IdSpan<HexId> hexes, std::vector<uint64_t>& hex_ijk,
                                       std::vector<uint16_t>& hex_frame, std::array<int32_t, 3>& dims)>;

/// Linear in the number of hexes; components run on `threads` threads (0 = all), with the
/// same result for any number.
void parameterise_components(const HexMesh& mesh, const HexTopology& topology, const std::vector<int32_t>& quad_patch,
                             const std::vector<int32_t>& edge_of_mesh_edge, BaseComplex& bc, const Progress& progress,
                             int threads = 0, const KnownBlocks* known = nullptr);

}  // namespace hxs
