// SPDX-License-Identifier: BSD-3-Clause
#include "structure/extract_singularity_graph.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/error.hpp"

namespace hxs {
namespace {

struct Walker {
  const HexTopology& t;
  const VertexEdges& ve;

  // The next mesh edge of the chain through v after e, or invalid where v is a singular node:
  // the chain goes on only if exactly one other irregular edge meets v and it is of e's kind.
  EdgeId proceed(VertexId v, EdgeId e) const {
    int irregular = 0, same_kind = 0;
    EdgeId next = EdgeId::invalid();
    const bool boundary = t.is_boundary_edge(e);
    const int64_t valence = t.edge_valence(e);
    for (EdgeId other : ve.edges(v)) {
      if (other == e) continue;
      if (is_irregular_edge(t, other)) ++irregular;
      if (t.is_boundary_edge(other) == boundary && t.edge_valence(other) == valence) {
        ++same_kind;
        next = other;
      }
    }
    return irregular == 1 && same_kind == 1 ? next : EdgeId::invalid();
  }
};

}  // namespace

SingularityGraph extract_singularity_graph(const HexTopology& t, const VertexEdges& ve) {
  SingularityGraph g;
  std::vector<int32_t> irregular;
  for (int64_t e = 0; e < t.num_edges(); ++e)
    if (is_irregular_edge(t, EdgeId(e))) irregular.push_back(static_cast<int32_t>(e));
  // The reference numbers edges by their (smaller, larger) vertex pair and scans them in that
  // order; chains, singular nodes and loop start points follow from it.
  std::sort(irregular.begin(), irregular.end(), [&](int32_t a, int32_t b) {
    const auto va = t.edge_vertices(EdgeId(a)), vb = t.edge_vertices(EdgeId(b));
    return va[0] != vb[0] ? va[0] < vb[0] : va[1] < vb[1];
  });
  std::unordered_map<int32_t, int32_t> node_of_vertex;
  auto node_at = [&](VertexId v) {
    auto it = node_of_vertex.find(static_cast<int32_t>(v.value()));
    if (it != node_of_vertex.end()) return it->second;
    const int32_t id = static_cast<int32_t>(g.node_vertices.size());
    node_of_vertex.emplace(static_cast<int32_t>(v.value()), id);
    g.node_vertices.push_back(static_cast<int32_t>(v.value()));
    g.node_boundary.push_back(t.is_boundary_vertex(v) ? 1 : 0);
    g.node_degree.push_back(0);
    return id;
  };
  std::vector<uint8_t> used(static_cast<size_t>(t.num_edges()), 0);
  const Walker w{t, ve};
  const size_t max_steps = irregular.size() + 1;  // a chain cannot be longer
  std::vector<int32_t> vs_left, es_left, vs_right, es_right;
  g.chain_offsets.push_back(0);
  for (int32_t first : irregular) {
    if (used[first]) continue;
    const EdgeId e0(first);
    const auto ends = t.edge_vertices(e0);
    vs_left.assign(1, static_cast<int32_t>(ends[0].value()));
    es_left.assign(1, first);
    bool closed = false;
    EdgeId cur = e0;
    VertexId v = ends[0];
    for (size_t step = 0; step < max_steps; ++step) {
      const EdgeId next = w.proceed(v, cur);
      if (!next.valid()) break;
      if (next == e0) {
        closed = true;
        break;
      }
      cur = next;
      es_left.push_back(static_cast<int32_t>(cur.value()));
      v = ve.other(cur, v);
      vs_left.push_back(static_cast<int32_t>(v.value()));
    }
    SingularityGraph::Edge se;
    se.valence = static_cast<int32_t>(t.edge_valence(e0));
    se.boundary = t.is_boundary_edge(e0);
    if (closed) {
      se.closed = true;
      for (int32_t x : vs_left) g.chain_vertices.push_back(x);
      g.chain_vertices.push_back(vs_left.front());
      for (size_t j = 1; j < es_left.size(); ++j) g.chain_edges.push_back(es_left[j]);
      g.chain_edges.push_back(first);
    } else {
      se.start_node = node_at(VertexId(vs_left.back()));
      vs_right.assign(1, static_cast<int32_t>(ends[1].value()));
      es_right.clear();
      cur = e0;
      v = ends[1];
      for (size_t step = 0; step < max_steps; ++step) {
        const EdgeId next = w.proceed(v, cur);
        if (!next.valid() || next == e0) break;
        cur = next;
        v = ve.other(cur, v);
        vs_right.push_back(static_cast<int32_t>(v.value()));
        es_right.push_back(static_cast<int32_t>(cur.value()));
      }
      se.end_node = node_at(VertexId(vs_right.back()));
      se.closed = se.start_node == se.end_node;  // a loop through one singular node
      g.chain_vertices.insert(g.chain_vertices.end(), vs_left.rbegin(), vs_left.rend());
      g.chain_vertices.insert(g.chain_vertices.end(), vs_right.begin(), vs_right.end());
      g.chain_edges.insert(g.chain_edges.end(), es_left.rbegin(), es_left.rend());
      g.chain_edges.insert(g.chain_edges.end(), es_right.begin(), es_right.end());
      ++g.node_degree[se.start_node];
      ++g.node_degree[se.end_node];
    }
    const int64_t begin = g.chain_offsets.back();
    g.chain_offsets.push_back(static_cast<int64_t>(g.chain_vertices.size()));
    const int64_t s = static_cast<int64_t>(g.edges.size());
    for (int64_t j = begin - s; j < static_cast<int64_t>(g.chain_edges.size()); ++j) used[g.chain_edges[j]] = 1;
    g.edges.push_back(se);
  }
  g.edges.shrink_to_fit();
  g.chain_vertices.shrink_to_fit();
  g.chain_edges.shrink_to_fit();
  if (g.chain_vertices.size() > static_cast<size_t>(INT32_MAX))
    throw Error(ErrorCode::Unsupported, "singularity graph too large for 32-bit storage");
  return g;
}

}  // namespace hxs
