// SPDX-License-Identifier: BSD-3-Clause
// The one manifold test of vertex neighbourhoods, used by validation (which lists the failing
// vertices) and by structure extraction (which refuses a mesh with any).
#pragma once
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/ids.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {

/// The vertices, ascending, whose hexes do not form a ball (interior vertex) or a half-ball
/// (boundary vertex). A vertex in at least one hex passes when
///  1. its hexes are connected through the quads at it (no two cones touching at a point),
///  2. on the boundary, its boundary quads form one fan: as many boundary quads as boundary
///     edges at it, and
///  3. its link (vertices = its edges, edges = its quads, faces = its hexes) has Euler
///     characteristic 2 inside (a sphere) and 1 on the boundary (a disc); with every quad in one
///     or two hexes a vertex has (3·hexes + boundary quads) / 2 quads.
/// Unreferenced vertices pass (validation reports them separately). Precondition: no hex repeats
/// a vertex (the topology exists). Linear in the mesh size; runs on `threads` threads (0 = all),
/// with the same result for any number.
std::vector<VertexId> find_non_manifold_vertices(const HexMesh& mesh, const VertexEdges& vertex_edges,
                                                 int threads = 0);

}  // namespace hxs
