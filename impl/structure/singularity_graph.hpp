// SPDX-License-Identifier: BSD-3-Clause
// The singularity graph S of a hex mesh (dissertation §2.1): singular edges are maximal chains
// of irregular mesh edges of one valence and one kind (interior or boundary), open or closed;
// singular nodes are the end points of open singular edges. Built by
// extract_singularity_graph(); the data is plain and compact (32-bit), the accessors typed.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/id_span.hpp"
#include "core/ids.hpp"
#include "structure/structure_ids.hpp"

namespace hxs {

struct SingularityGraph {
  struct Edge {
    int32_t valence = 0;      ///< hexes around each of its mesh edges
    bool boundary = false;    ///< on the boundary surface
    bool closed = false;      ///< a loop (possibly through one singular node)
    int32_t start_node = -1;  ///< singular node at the chain's front; -1 for a loop without node
    int32_t end_node = -1;    ///< singular node at the chain's back; -1 for a loop without node
  };

  std::vector<Edge> edges;
  std::vector<int64_t> chain_offsets;   ///< #edges + 1, into chain_vertices
  std::vector<int32_t> chain_vertices;  ///< k+1 per singular edge of k mesh edges
  std::vector<int32_t> chain_edges;     ///< k per singular edge; singular edge s starts at chain_offsets[s] - s
  std::vector<int32_t> node_vertices;   ///< per singular node
  std::vector<uint8_t> node_boundary;   ///< per singular node
  std::vector<int32_t> node_degree;     ///< singular-edge ends at the node (a loop through it counts 2)

  int64_t num_edges() const { return static_cast<int64_t>(edges.size()); }
  int64_t num_nodes() const { return static_cast<int64_t>(node_vertices.size()); }
  const Edge& edge(SingularEdgeId s) const { return edges[static_cast<size_t>(s.value())]; }
  /// The chain's vertices: k+1 for k mesh edges; for a closed edge the last equals the first.
  IdSpan<VertexId> edge_vertices(SingularEdgeId s) const {
    const int32_t* base = chain_vertices.data();
    return {base + chain_offsets[s.value()], base + chain_offsets[s.value() + 1]};
  }
  /// The chain's mesh edges: mesh edge j joins edge_vertices j and j+1.
  IdSpan<EdgeId> edge_mesh_edges(SingularEdgeId s) const {
    const int32_t* base = chain_edges.data();
    return {base + (chain_offsets[s.value()] - s.value()), base + (chain_offsets[s.value() + 1] - s.value() - 1)};
  }
  VertexId node_vertex(SingularNodeId n) const { return VertexId(node_vertices[static_cast<size_t>(n.value())]); }

  /// Number of singular edges of a valence and kind.
  int64_t count(int32_t valence, bool boundary) const {
    int64_t n = 0;
    for (const Edge& e : edges) n += e.valence == valence && e.boundary == boundary;
    return n;
  }
  size_t memory_bytes() const {
    return edges.capacity() * sizeof(Edge) + chain_offsets.capacity() * 8 + chain_vertices.capacity() * 4 +
           chain_edges.capacity() * 4 + node_vertices.capacity() * 4 + node_boundary.capacity() +
           node_degree.capacity() * 4;
  }
};

}  // namespace hxs
