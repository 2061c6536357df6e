// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "core/hex_topology.hpp"
#include "structure/singularity_graph.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {

/// Whether a mesh edge is irregular: valence ≠ 4 in the interior, ≠ 2 on the boundary (so the
/// valence-1 and valence-3 boundary edges of a box or a notch are singular).
inline bool is_irregular_edge(const HexTopology& topology, EdgeId e) {
  return topology.edge_valence(e) != (topology.is_boundary_edge(e) ? 2 : 4);
}

/// Extracts the singularity graph (dissertation §2.1). A chain continues through a vertex only
/// where exactly one other irregular edge meets it and that edge has the same valence and kind;
/// anywhere else (a junction, a change of valence or of interior/boundary status, the end at
/// the boundary) the vertex is a singular node. Chains are found in the order of their
/// smallest edge (by the (smaller, larger) vertex pair) and walked from that edge's smaller
/// vertex first, as the reference implementation does; a closed chain starts at that smaller
/// vertex and runs away from the larger one, or starts at its node if it passes through one.
/// Linear in the number of irregular edges after one pass over all edges.
SingularityGraph extract_singularity_graph(const HexTopology& topology, const VertexEdges& vertex_edges);

}  // namespace hxs
