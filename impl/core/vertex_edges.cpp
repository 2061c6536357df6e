// SPDX-License-Identifier: BSD-3-Clause
#include "core/vertex_edges.hpp"

#include <utility>

namespace hxs {

VertexEdges::VertexEdges(const HexTopology& topology) : topology_(&topology) {
  const int64_t nv = topology.num_vertices();
  const int64_t ne = topology.num_edges();
  // Counts, then running sums: offsets_[v] is the end of v's range; filling backwards moves it
  // to the start, so no separate fill cursor is needed.
  offsets_.assign(nv + 1, 0);
  for (int64_t e = 0; e < ne; ++e)
    for (VertexId v : topology.edge_vertices(EdgeId(e))) ++offsets_[v.value()];
  for (int64_t v = 1; v <= nv; ++v) offsets_[v] += offsets_[v - 1];
  edges_.resize(static_cast<size_t>(offsets_[nv]));
  // The other end points sit beside the edges while sorting, so the sort touches only each
  // vertex's own few entries (and filling in edge order leaves them nearly sorted already).
  std::vector<int32_t> others(edges_.size());
  for (int64_t e = ne - 1; e >= 0; --e) {
    const auto ends = topology.edge_vertices(EdgeId(e));
    for (int k = 0; k < 2; ++k) {
      const int64_t at = --offsets_[ends[k].value()];
      edges_[at] = static_cast<int32_t>(e);
      others[at] = static_cast<int32_t>(ends[1 - k].value());
    }
  }
  for (int64_t v = 0; v < nv; ++v)
    for (int64_t i = offsets_[v] + 1; i < offsets_[v + 1]; ++i)
      for (int64_t j = i; j > offsets_[v] && others[j - 1] > others[j]; --j) {
        std::swap(others[j - 1], others[j]);
        std::swap(edges_[j - 1], edges_[j]);
      }
}

EdgeId VertexEdges::edge_between(VertexId a, VertexId b) const {
  for (EdgeId e : edges(a))
    if (other(e, a) == b) return e;
  return EdgeId::invalid();
}

}  // namespace hxs
