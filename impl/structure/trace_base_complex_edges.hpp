// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/progress.hpp"
#include "structure/singularity_graph.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {

/// The base-complex nodes and edges as chains of mesh edges.
struct BaseEdgeChains {
  std::vector<int32_t> node_vertex;          ///< per node, in creation order
  std::vector<int32_t> edge_nodes;           ///< 2 per edge
  std::vector<int64_t> edge_chain_offsets;   ///< #edges + 1
  std::vector<int32_t> edge_chain_vertices;  ///< k+1 per edge
  std::vector<int32_t> edge_chain_edges;     ///< k per edge
};

/// Traces the base-complex edges (Algorithm 1; DESIGN "structure"). Starting from the singular
/// nodes and the loop nodes (nodes are processed first in, first out), every mesh edge at a
/// node that is not yet traced starts a trace, which walks "straight" — the next mesh edge
/// shares no hex with the previous one, the first such edge in vertex order — and stops
///  - at a node;
///  - at a vertex of an earlier trace: a new node there splits that trace (T-junctions become
///    crossings);
///  - at a vertex of a singular edge reached from off that singular edge: a new node;
///  - where no straight continuation exists (the boundary, a degenerate configuration): a new
///    node.
/// New nodes start traces of their own. Every trace visits each vertex at most once, so the
/// work is linear in the traced mesh edges. The chains are then read off between nodes; a
/// vertex where the traced edges do not form a simple path becomes a node as well.
/// Throws Error(Cancelled) if the progress callback asks to.
BaseEdgeChains trace_base_complex_edges(const HexMesh& mesh, const HexTopology& topology,
                                        const VertexEdges& vertex_edges, const SingularityGraph& graph,
                                        const std::vector<VertexId>& loop_nodes, const Progress& progress);

}  // namespace hxs
