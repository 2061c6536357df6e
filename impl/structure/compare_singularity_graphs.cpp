// SPDX-License-Identifier: BSD-3-Clause
#include "structure/compare_singularity_graphs.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>

namespace hxs {
namespace {

uint64_t mix(uint64_t h, uint64_t x) {
  h ^= x + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ull;
  return h ^ (h >> 29);
}

// Final refined labels of the edges and nodes, sorted (a multiset per kind).
struct Labels {
  std::vector<uint64_t> edges, nodes;
};

Labels refine(const SingularityGraph& g, int rounds) {
  const size_t ne = g.edges.size(), nn = g.node_vertices.size();
  std::vector<std::vector<int32_t>> node_edges(nn);
  for (size_t e = 0; e < ne; ++e)
    for (int32_t n : {g.edges[e].start_node, g.edges[e].end_node})
      if (n >= 0) node_edges[static_cast<size_t>(n)].push_back(static_cast<int32_t>(e));
  std::vector<uint64_t> edge_label(ne), node_label(nn);
  for (size_t e = 0; e < ne; ++e) {
    const auto& x = g.edges[e];
    edge_label[e] = mix(mix(mix(1, static_cast<uint64_t>(x.valence)), x.boundary), x.closed);
  }
  for (size_t n = 0; n < nn; ++n)
    node_label[n] = mix(mix(2, g.node_boundary[n]), static_cast<uint64_t>(g.node_degree[n]));
  std::vector<uint64_t> scratch;
  for (int r = 0; r < rounds; ++r) {
    std::vector<uint64_t> next_edge(ne), next_node(nn);
    for (size_t e = 0; e < ne; ++e) {
      const auto& x = g.edges[e];
      uint64_t a = x.start_node >= 0 ? node_label[static_cast<size_t>(x.start_node)] : 0;
      uint64_t b = x.end_node >= 0 ? node_label[static_cast<size_t>(x.end_node)] : 0;
      if (b < a) std::swap(a, b);  // an edge has no preferred direction
      next_edge[e] = mix(mix(edge_label[e], a), b);
    }
    for (size_t n = 0; n < nn; ++n) {
      scratch.clear();
      for (int32_t e : node_edges[n]) scratch.push_back(edge_label[static_cast<size_t>(e)]);
      std::sort(scratch.begin(), scratch.end());
      uint64_t h = node_label[n];
      for (uint64_t x : scratch) h = mix(h, x);
      next_node[n] = h;
    }
    edge_label.swap(next_edge);
    node_label.swap(next_node);
  }
  std::sort(edge_label.begin(), edge_label.end());
  std::sort(node_label.begin(), node_label.end());
  return {edge_label, node_label};
}

std::string kind(int32_t valence, bool boundary, bool closed) {
  return std::string(closed ? "closed " : "") + (boundary ? "boundary" : "interior") + " singular edges of valence " +
         std::to_string(valence);
}

}  // namespace

std::vector<std::string> compare_singularity_graphs(const SingularityGraph& expected, const SingularityGraph& actual) {
  std::vector<std::string> out;
  if (expected.num_edges() != actual.num_edges())
    out.push_back(std::to_string(actual.num_edges()) + " singular edges instead of " + std::to_string(expected.num_edges()));
  if (expected.num_nodes() != actual.num_nodes())
    out.push_back(std::to_string(actual.num_nodes()) + " singular nodes instead of " + std::to_string(expected.num_nodes()));
  using EdgeKind = std::tuple<int32_t, bool, bool>;
  std::map<EdgeKind, std::pair<int64_t, int64_t>> kinds;
  for (const auto& e : expected.edges) ++kinds[{e.valence, e.boundary, e.closed}].first;
  for (const auto& e : actual.edges) ++kinds[{e.valence, e.boundary, e.closed}].second;
  for (const auto& [k, counts] : kinds)
    if (counts.first != counts.second)
      out.push_back(std::to_string(counts.second) + " " + kind(std::get<0>(k), std::get<1>(k), std::get<2>(k)) +
                    " instead of " + std::to_string(counts.first));
  if (!out.empty()) return out;
  const int rounds = static_cast<int>(std::min<int64_t>(16, expected.num_edges() + expected.num_nodes()));
  const Labels a = refine(expected, rounds), b = refine(actual, rounds);
  if (a.nodes != b.nodes || a.edges != b.edges)
    out.push_back("the singular edges and nodes are incident differently (same counts per kind, different graph)");
  return out;
}

}  // namespace hxs
