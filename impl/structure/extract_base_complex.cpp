// SPDX-License-Identifier: BSD-3-Clause
#include "structure/extract_base_complex.hpp"

#include <algorithm>
#include <utility>

#include "structure/component_grid.hpp"
#include "structure/extract_components.hpp"
#include "structure/extract_patches.hpp"
#include "structure/place_loop_nodes.hpp"
#include "structure/trace_base_complex_edges.hpp"

namespace hxs {
namespace {

// Which singular edge each base-complex edge lies on (by its first mesh edge), and whether it
// is on the boundary.
void classify_edges(const HexTopology& t, const SingularityGraph& g, BaseComplex& bc) {
  std::vector<std::pair<int32_t, int32_t>> singular;  // (mesh edge, singular edge), sorted
  singular.reserve(g.chain_edges.size());
  for (int64_t s = 0; s < g.num_edges(); ++s)
    for (EdgeId e : g.edge_mesh_edges(SingularEdgeId(s)))
      singular.emplace_back(static_cast<int32_t>(e.value()), static_cast<int32_t>(s));
  std::sort(singular.begin(), singular.end());
  const int64_t nb = bc.num_edges();
  for (int64_t b = 0; b < nb; ++b) {
    const EdgeId e = bc.edge_mesh_edges(BaseEdgeId(b))[0];
    auto it = std::lower_bound(singular.begin(), singular.end(), std::make_pair(static_cast<int32_t>(e.value()), INT32_MIN));
    bc.edge_singular[b] = it != singular.end() && it->first == e.value() ? it->second : -1;
    bc.edge_boundary[b] = t.is_boundary_edge(e) ? 1 : 0;
  }
}

}  // namespace

BaseComplex extract_base_complex(const HexMesh& mesh, const HexTopology& topology, const VertexEdges& vertex_edges,
                                 const SingularityGraph& graph, const Progress& progress, int threads,
                                 const KnownBlocks* known) {
  progress.report(0.0, "placing nodes on closed singular edges");
  const std::vector<VertexId> loop_nodes = place_loop_nodes(mesh, topology, vertex_edges, graph);
  progress.report(0.05, "tracing base-complex edges");
  BaseEdgeChains chains =
      trace_base_complex_edges(mesh, topology, vertex_edges, graph, loop_nodes, progress.slice(0.05, 0.2));
  BaseComplex bc;
  bc.node_vertex = std::move(chains.node_vertex);
  bc.node_singular.assign(bc.node_vertex.size(), -1);
  for (int64_t n = 0; n < graph.num_nodes(); ++n) bc.node_singular[n] = static_cast<int32_t>(n);  // traced first
  bc.edge_nodes = std::move(chains.edge_nodes);
  bc.edge_chain_offsets = std::move(chains.edge_chain_offsets);
  bc.edge_chain_vertices = std::move(chains.edge_chain_vertices);
  bc.edge_chain_edges = std::move(chains.edge_chain_edges);
  const size_t nb = bc.edge_chain_offsets.size() - 1;
  bc.edge_singular.assign(nb, -1);
  bc.edge_boundary.assign(nb, 0);
  classify_edges(topology, graph, bc);

  progress.report(0.2, "extracting patches");
  std::vector<int32_t> edge_of_mesh_edge(static_cast<size_t>(topology.num_edges()), -1);
  for (size_t b = 0; b < nb; ++b)
    for (EdgeId e : bc.edge_mesh_edges(BaseEdgeId(static_cast<int64_t>(b)))) edge_of_mesh_edge[e.value()] = static_cast<int32_t>(b);
  const std::vector<int32_t> quad_patch = extract_patches(topology, edge_of_mesh_edge, bc, progress.slice(0.2, 0.45));

  progress.report(0.45, "flood-filling components");
  extract_components(topology, quad_patch, bc, progress.slice(0.45, 0.65));
  progress.report(0.65, "parameterising components");
  parameterise_components(mesh, topology, quad_patch, edge_of_mesh_edge, bc, progress.slice(0.65, 1.0), threads,
                          known);
  bc.shrink_to_fit();
  progress.report(1.0, "base-complex done");
  return bc;
}

}  // namespace hxs
