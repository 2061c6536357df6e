// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "structure/singularity_graph.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {

/// The base-complex nodes placed on closed singular edges, which have no singular node to start
/// separatrices from (Algorithm 1: "for closed singular edges trace from every irregular vertex
/// on them"). Each loop gets at least 3 nodes so that it splits into proper base-complex edges.
/// The rule is the one whose counts the published results come from (Gao et al. 2017,
/// node_on_circular_singularity), applied to loops in singular-edge order, repeated until every
/// loop has 3 nodes:
///  1. a loop vertex becomes a node if a straight mesh-edge line from it reaches a node (a
///     singular node, or a node already placed on a loop) without crossing another singular
///     edge, repeated until nothing changes;
///  2. else, for the first loop that can: lines from its vertices that end on an open singular
///     edge vote for that edge; the loop vertices of lines ending on an edge with 1 or 2 votes
///     become nodes; then back to 1;
///  3. else the first loop still short of 3 nodes gets nodes at thirds of its length (chain
///     positions 0, k/3, 2k/3 from its start, see extract_singularity_graph); then 1 and 2.
/// "Straight" means the next vertex shares no quad with the previous one. Every line is bounded
/// by the number of vertices. Returns the new nodes' vertices (not the singular nodes), ascending.
std::vector<VertexId> place_loop_nodes(const HexMesh& mesh, const HexTopology& topology,
                                       const VertexEdges& vertex_edges, const SingularityGraph& graph);

}  // namespace hxs
