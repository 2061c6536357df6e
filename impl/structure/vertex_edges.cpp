// SPDX-License-Identifier: BSD-3-Clause
#include "structure/vertex_edges.hpp"

#include <algorithm>

namespace hxs {

VertexEdges::VertexEdges(const HexTopology& topology) : topology_(&topology) {
  const int64_t nv = topology.num_vertices();
  const int64_t ne = topology.num_edges();
  offsets_.assign(nv + 1, 0);
  for (int64_t e = 0; e < ne; ++e)
    for (VertexId v : topology.edge_vertices(EdgeId(e))) ++offsets_[v.value() + 1];
  for (int64_t v = 0; v < nv; ++v) offsets_[v + 1] += offsets_[v];
  edges_.resize(static_cast<size_t>(offsets_[nv]));
  std::vector<int64_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (int64_t e = 0; e < ne; ++e)
    for (VertexId v : topology.edge_vertices(EdgeId(e))) edges_[fill[v.value()]++] = static_cast<int32_t>(e);
  for (int64_t v = 0; v < nv; ++v) {
    auto key = [&](int32_t e) { return other(EdgeId(e), VertexId(v)).value(); };
    std::sort(edges_.begin() + offsets_[v], edges_.begin() + offsets_[v + 1],
              [&](int32_t a, int32_t b) { return key(a) < key(b); });
  }
}

EdgeId VertexEdges::edge_between(VertexId a, VertexId b) const {
  for (EdgeId e : edges(a))
    if (other(e, a) == b) return e;
  return EdgeId::invalid();
}

}  // namespace hxs
