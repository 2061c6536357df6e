// SPDX-License-Identifier: BSD-3-Clause
#include "structure/trace_base_complex_edges.hpp"

#include <unordered_map>


#include "core/error.hpp"
#include "core/hex_reference.hpp"

namespace hxs {
namespace {

enum : uint8_t { kPlain = 0, kOnSingularEdge = 1, kNode = 2, kOnTrace = 3 };
constexpr int32_t kNoSingularEdge = -1;
constexpr int32_t kSeveralSingularEdges = -2;

class Tracer {
 public:
  Tracer(const HexMesh& mesh, const HexTopology& t, const VertexEdges& ve, const SingularityGraph& g)
      : mesh_(mesh), t_(t), ve_(ve),
        tag_(static_cast<size_t>(t.num_vertices()), kPlain),
        traced_(static_cast<size_t>(t.num_edges()), 0) {
    for (int64_t s = 0; s < g.num_edges(); ++s) {
      const SingularEdgeId id(s);
      const auto vs = g.edge_vertices(id);
      const size_t k = g.edge(id).closed ? vs.size() - 1 : vs.size();
      for (size_t j = 0; j < k; ++j) {
        const int64_t v = vs[j].value();
        tag_[v] = kOnSingularEdge;
        auto [it, fresh] = singular_edge_.emplace(v, static_cast<int32_t>(s));
        if (!fresh) it->second = kSeveralSingularEdges;
      }
    }
  }

  void add_node(int64_t v) {
    tag_[v] = kNode;
    node_of_[v] = static_cast<int32_t>(chains_.node_vertex.size());
    chains_.node_vertex.push_back(static_cast<int32_t>(v));
  }

  // The first straight continuation at `at` after arriving from `pre`: an edge none of whose
  // hexes contains `pre`.
  EdgeId straight_next(int64_t pre, int64_t at) const {
    std::vector<int64_t>& blocked = blocked_;
    blocked.clear();
    for (HexId h : t_.vertex_hexes(VertexId(at))) {
      int c_at = -1;
      bool has_pre = false;
      for (int c = 0; c < 8; ++c) {
        const int64_t v = mesh_.hex_vertex(h, c).value();
        if (v == at) c_at = c;
        if (v == pre) has_pre = true;
      }
      if (!has_pre || c_at < 0) continue;
      for (int le : hex_ref::kCornerEdges[c_at]) blocked.push_back(t_.hex_edge(h, le).value());
    }
    for (EdgeId e : ve_.edges(VertexId(at))) {
      if (ve_.other(e, VertexId(at)).value() == pre) continue;
      bool is_blocked = false;
      for (size_t i = 0; i < blocked.size() && !is_blocked; ++i) is_blocked = blocked[i] == e.value();
      if (!is_blocked) return e;
    }
    return EdgeId::invalid();
  }

  // straight_next() at a vertex on no singular edge, found directly: such a vertex is regular
  // (all its edges regular), so the one straight edge lies in the hex beyond the face at `at`
  // that is perpendicular to the arriving edge, or nowhere (the boundary) if that face is a
  // boundary quad.
  EdgeId straight_next_regular(int64_t at, EdgeId arriving) const {
    const HexId h1 = t_.quad_hex(t_.edge_quads(arriving)[0], 0);
    const int le = t_.local_edge_of(h1, arriving);
    if (le < 0) return EdgeId::invalid();
    const int c0 = hex_ref::kEdgeCorners[le][0];
    const int c_at = mesh_.hex_vertex(h1, c0).value() == at ? c0 : hex_ref::kEdgeCorners[le][1];
    int across = -1;
    for (int f : hex_ref::kCornerFaces[c_at])
      if (f != hex_ref::kEdgeFaces[le][0] && f != hex_ref::kEdgeFaces[le][1]) across = f;
    const QuadId q = t_.hex_quad(h1, across);
    const HexId h2 = t_.quad_other_hex(q, h1);
    if (!h2.valid()) return EdgeId::invalid();
    const int f2 = t_.local_face_of(h2, q);
    for (int c = 0; c < 8; ++c) {
      if (mesh_.hex_vertex(h2, c).value() != at) continue;
      for (int le2 : hex_ref::kCornerEdges[c])
        if (hex_ref::kEdgeFaces[le2][0] != f2 && hex_ref::kEdgeFaces[le2][1] != f2) return t_.hex_edge(h2, le2);
    }
    return EdgeId::invalid();
  }

  void trace_all(const Progress& progress) {
    for (size_t next_node = 0; next_node < chains_.node_vertex.size(); ++next_node) {
      if ((next_node & 1023) == 1023)
        progress.report(static_cast<double>(next_node) / static_cast<double>(chains_.node_vertex.size()),
                        "tracing base-complex edges");
      const int64_t start = chains_.node_vertex[next_node];
      for (EdgeId e : ve_.edges(VertexId(start))) {
        if (traced_[e.value()]) continue;
        traced_[e.value()] = 1;
        int64_t pre = start;
        int64_t at = ve_.other(e, VertexId(start)).value();
        EdgeId arriving = e;
        // Each step marks a new vertex as on this trace, so a trace is at most #vertices long.
        while (true) {
          if (tag_[at] == kNode) break;
          if (tag_[at] == kOnTrace) {  // crossing an earlier trace (or this one): split it here
            add_node(at);
            break;
          }
          if (tag_[at] == kOnSingularEdge && singular_edge_of(pre) != kSeveralSingularEdges &&
              singular_edge_of(at) != singular_edge_of(pre)) {
            add_node(at);
            break;
          }
          const bool regular = tag_[at] == kPlain;
          tag_[at] = kOnTrace;
          const EdgeId next = regular ? straight_next_regular(at, arriving) : straight_next(pre, at);
          if (!next.valid()) {
            add_node(at);
            break;
          }
          traced_[next.value()] = 1;
          arriving = next;
          pre = at;
          at = ve_.other(next, VertexId(at)).value();
        }
      }
    }
  }

  // Reads the chains off the traced edges, walking from every node.
  void build_chains() {
    std::vector<uint8_t>& used = traced_;  // 1 = traced, 2 = in a chain
    chains_.edge_chain_offsets.assign(1, 0);
    auto walk_from = [&](int64_t start, EdgeId first) {
      const int32_t n0 = node_of_.at(start);
      chains_.edge_chain_vertices.push_back(static_cast<int32_t>(start));
      EdgeId cur = first;
      int64_t at = start;
      while (true) {
        used[cur.value()] = 2;
        chains_.edge_chain_edges.push_back(static_cast<int32_t>(cur.value()));
        at = ve_.other(cur, VertexId(at)).value();
        chains_.edge_chain_vertices.push_back(static_cast<int32_t>(at));
        if (tag_[at] == kNode) break;
        EdgeId next = EdgeId::invalid();
        int candidates = 0;
        for (EdgeId e : ve_.edges(VertexId(at)))
          if (used[e.value()] == 1) {
            ++candidates;
            next = e;
          }
        if (candidates != 1) {  // not a simple path through `at`: it must be a node
          add_node(at);
          break;
        }
        cur = next;
      }
      chains_.edge_nodes.push_back(n0);
      chains_.edge_nodes.push_back(node_of_.at(at));
      chains_.edge_chain_offsets.push_back(static_cast<int64_t>(chains_.edge_chain_vertices.size()));
    };
    auto walk_node = [&](size_t n) {
      const int64_t v = chains_.node_vertex[n];
      for (EdgeId e : ve_.edges(VertexId(v)))
        if (used[e.value()] == 1) walk_from(v, e);
    };
    for (size_t n = 0; n < chains_.node_vertex.size(); ++n) walk_node(n);
    // Traced edges not reached from a node would form a cycle without nodes; every trace
    // starts at a node, so this does not happen, but if it did the cycle gets a node.
    for (int64_t e = 0; e < t_.num_edges(); ++e) {
      if (used[e] != 1) continue;
      const int64_t v = t_.edge_vertices(EdgeId(e))[0].value();
      add_node(v);
      for (size_t n = chains_.node_vertex.size() - 1; n < chains_.node_vertex.size(); ++n) walk_node(n);
    }
  }

  BaseEdgeChains take() { return std::move(chains_); }

 private:
  const HexMesh& mesh_;
  const HexTopology& t_;
  const VertexEdges& ve_;
  int32_t singular_edge_of(int64_t v) const {
    auto it = singular_edge_.find(v);
    return it == singular_edge_.end() ? kNoSingularEdge : it->second;
  }

  std::vector<uint8_t> tag_;                            // per vertex
  std::unordered_map<int64_t, int32_t> singular_edge_;  // vertices of singular edges only
  std::unordered_map<int64_t, int32_t> node_of_;        // node vertices only
  std::vector<uint8_t> traced_;
  mutable std::vector<int64_t> blocked_;  // scratch of straight_next()
  BaseEdgeChains chains_;
};

}  // namespace

BaseEdgeChains trace_base_complex_edges(const HexMesh& mesh, const HexTopology& topology,
                                        const VertexEdges& vertex_edges, const SingularityGraph& graph,
                                        const std::vector<VertexId>& loop_nodes, const Progress& progress) {
  Tracer tracer(mesh, topology, vertex_edges, graph);
  for (int32_t v : graph.node_vertices) tracer.add_node(v);
  for (VertexId v : loop_nodes) tracer.add_node(v.value());
  tracer.trace_all(progress);
  tracer.build_chains();
  BaseEdgeChains chains = tracer.take();
  if (chains.edge_chain_vertices.size() > static_cast<size_t>(INT32_MAX))
    throw Error(ErrorCode::Unsupported, "base-complex too large for 32-bit storage");
  return chains;
}

}  // namespace hxs
