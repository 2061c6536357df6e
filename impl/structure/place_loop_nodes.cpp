// SPDX-License-Identifier: BSD-3-Clause
#include "structure/place_loop_nodes.hpp"

#include <algorithm>

#include "core/hex_reference.hpp"

namespace hxs {
namespace {

constexpr int32_t kRegular = -5;
constexpr int32_t kNode = -4;      // singular node or placed node ("S")
constexpr int32_t kOnLoop = -3;    // vertex of a closed singular edge ("E")

struct Loop {
  std::vector<int32_t> vertices;  // k, the chain without its repeated last vertex
  std::vector<int32_t> edges;     // k; edges[j] joins vertices[j] and vertices[j+1 mod k]
};

class LoopNodePlacer {
 public:
  LoopNodePlacer(const HexMesh& mesh, const HexTopology& t, const VertexEdges& ve, const SingularityGraph& g)
      : mesh_(mesh), t_(t), ve_(ve), g_(g), flag_(static_cast<size_t>(t.num_vertices()), kRegular) {
    for (int64_t s = 0; s < g.num_edges(); ++s) {
      const SingularEdgeId id(s);
      const auto vs = g.edge_vertices(id);
      const size_t k = g.edge(id).closed ? vs.size() - 1 : vs.size();
      for (size_t j = 0; j < k; ++j) flag_[vs[j].value()] = g.edge(id).closed ? kOnLoop : static_cast<int32_t>(s);
      if (g.edge(id).closed) {
        Loop loop;
        for (size_t j = 0; j < k; ++j) loop.vertices.push_back(static_cast<int32_t>(vs[j].value()));
        for (EdgeId e : g.edge_mesh_edges(id)) loop.edges.push_back(static_cast<int32_t>(e.value()));
        loops_.push_back(std::move(loop));
      }
    }
    for (int32_t v : g.node_vertices) flag_[v] = kNode;
    nodes_.resize(loops_.size());
    for (size_t i = 0; i < loops_.size(); ++i)
      for (int32_t v : loops_[i].vertices)
        if (flag_[v] == kNode) nodes_[i].push_back(v);
  }

  std::vector<VertexId> run() {
    if (loops_.empty()) return {};
    // Every successful pass adds a node, so the total number of passes is bounded by the
    // number of loop vertices; the guard only protects against a bug.
    size_t guard = 0;
    for (const Loop& l : loops_) guard += l.vertices.size() + 3;
    while (any_short() && guard > 0) {
      bool progress = false;
      while (through_nodes() && guard-- > 0) progress = true;
      while (through_singular_edges() && guard-- > 0) {
        progress = true;
        while (through_nodes() && guard-- > 0) {}
      }
      while (at_thirds() && guard-- > 0) {
        progress = true;
        while (through_nodes() && guard-- > 0) {}
        while (through_singular_edges() && guard-- > 0)
          while (through_nodes() && guard-- > 0) {}
      }
      if (!progress) break;
    }
    std::vector<int32_t> singular(g_.node_vertices.begin(), g_.node_vertices.end());
    std::sort(singular.begin(), singular.end());
    std::vector<int32_t> all;
    for (const auto& n : nodes_)
      for (int32_t v : n)
        if (!std::binary_search(singular.begin(), singular.end(), v)) all.push_back(v);
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    std::vector<VertexId> out;
    out.reserve(all.size());
    for (int32_t v : all) out.push_back(VertexId(v));
    return out;
  }

 private:
  bool any_short() const {
    for (const auto& n : nodes_)
      if (n.size() <= 2) return true;
    return false;
  }

  // Whether a and b lie on a common quad: some hex holds both, not at opposite corners.
  bool share_quad(int32_t a, int32_t b) const {
    for (HexId h : t_.vertex_hexes(VertexId(a))) {
      int ca = -1, cb = -1;
      for (int c = 0; c < 8; ++c) {
        const int64_t v = mesh_.hex_vertex(h, c).value();
        if (v == a) ca = c;
        if (v == b) cb = c;
      }
      if (cb < 0) continue;
      const auto& ua = hex_ref::kCornerUvw[ca];
      const auto& ub = hex_ref::kCornerUvw[cb];
      if (ua[0] == ub[0] || ua[1] == ub[1] || ua[2] == ub[2]) return true;
    }
    return false;
  }

  // The straight continuation after pre → aft (first admissible neighbour in vertex order),
  // or -1. `stop_on_open_edges` excludes vertices of open singular edges, as rule 1 does.
  int32_t step(int32_t pre, int32_t aft, int32_t origin, bool exclude_open_edges) const {
    for (EdgeId e : ve_.edges(VertexId(aft))) {
      const int32_t n = static_cast<int32_t>(ve_.other(e, VertexId(aft)).value());
      if (n == pre || n == origin || flag_[n] == kOnLoop || (exclude_open_edges && flag_[n] >= 0)) continue;
      if (!share_quad(pre, n)) return n;
    }
    return -1;
  }

  bool is_loop_edge(const Loop& loop, size_t j, EdgeId e) const {
    const size_t k = loop.vertices.size();
    return e.value() == loop.edges[j] || e.value() == loop.edges[(j + k - 1) % k];
  }

  // Rule 1: lines from loop vertices that reach a node.
  bool through_nodes() {
    bool added = false;
    const size_t bound = static_cast<size_t>(t_.num_vertices());
    for (size_t i = 0; i < loops_.size(); ++i) {
      if (nodes_[i].size() >= 3) continue;
      const Loop& loop = loops_[i];
      for (size_t j = 0; j < loop.vertices.size(); ++j) {
        const int32_t v = loop.vertices[j];
        if (flag_[v] == kNode) continue;
        for (EdgeId e : ve_.edges(VertexId(v))) {
          if (is_loop_edge(loop, j, e)) continue;
          int32_t pre = v, aft = static_cast<int32_t>(ve_.other(e, VertexId(v)).value());
          bool found = false;
          for (size_t s = 0; s <= bound; ++s) {
            if (flag_[aft] == kNode) {
              nodes_[i].push_back(v);
              flag_[v] = kNode;
              found = added = true;
              break;
            }
            const int32_t next = step(pre, aft, v, true);
            if (next < 0) break;
            pre = aft;
            aft = next;
          }
          if (found) break;
        }
      }
    }
    return added;
  }

  // Rule 2: lines from the loop's vertices ending on open singular edges, which vote.
  bool through_singular_edges() {
    const size_t bound = static_cast<size_t>(t_.num_vertices());
    for (size_t i = 0; i < loops_.size(); ++i) {
      if (nodes_[i].size() >= 3) continue;
      const Loop& loop = loops_[i];
      std::vector<std::pair<int32_t, int32_t>> candidates;  // (loop vertex, open singular edge)
      std::vector<int32_t> votes(static_cast<size_t>(g_.num_edges()), 0);
      for (size_t j = 0; j < loop.vertices.size(); ++j) {
        const int32_t v = loop.vertices[j];
        if (flag_[v] == kNode) continue;
        for (EdgeId e : ve_.edges(VertexId(v))) {
          if (is_loop_edge(loop, j, e)) continue;
          int32_t pre = v, aft = static_cast<int32_t>(ve_.other(e, VertexId(v)).value());
          for (size_t s = 0; s <= bound; ++s) {
            if (flag_[aft] >= 0) {
              candidates.emplace_back(v, flag_[aft]);
              ++votes[flag_[aft]];
              break;
            }
            const int32_t next = step(pre, aft, v, false);
            if (next < 0) break;
            pre = aft;
            aft = next;
          }
        }
      }
      bool added = false;
      for (size_t s = 0; s < votes.size(); ++s) {
        if (votes[s] == 0 || votes[s] > 2) continue;
        for (const auto& [v, edge] : candidates)
          if (edge == static_cast<int32_t>(s)) {
            nodes_[i].push_back(v);
            flag_[v] = kNode;
            added = true;
          }
      }
      if (added) {
        std::sort(nodes_[i].begin(), nodes_[i].end());
        nodes_[i].erase(std::unique(nodes_[i].begin(), nodes_[i].end()), nodes_[i].end());
        return true;
      }
    }
    return false;
  }

  // Rule 3: thirds of the first loop still short of nodes.
  bool at_thirds() {
    for (size_t i = 0; i < loops_.size(); ++i) {
      if (nodes_[i].size() >= 3) continue;
      const auto& vs = loops_[i].vertices;
      const size_t len = vs.size() / 3;
      bool added = false;
      for (size_t c : {size_t(0), len, 2 * len}) {
        const int32_t v = vs[c];
        if (flag_[v] == kNode) continue;
        nodes_[i].push_back(v);
        flag_[v] = kNode;
        added = true;
        if (nodes_[i].size() >= 3) break;
      }
      return added;
    }
    return false;
  }

  const HexMesh& mesh_;
  const HexTopology& t_;
  const VertexEdges& ve_;
  const SingularityGraph& g_;
  std::vector<int32_t> flag_;  // kRegular, kNode, kOnLoop, or the open singular edge's id
  std::vector<Loop> loops_;
  std::vector<std::vector<int32_t>> nodes_;  // per loop
};

}  // namespace

std::vector<VertexId> place_loop_nodes(const HexMesh& mesh, const HexTopology& topology,
                                       const VertexEdges& vertex_edges, const SingularityGraph& graph) {
  bool any = false;
  for (const auto& e : graph.edges) any |= e.closed;
  if (!any) return {};
  return LoopNodePlacer(mesh, topology, vertex_edges, graph).run();
}

}  // namespace hxs
