// SPDX-License-Identifier: BSD-3-Clause
#include "core/vertex_edges.hpp"

#include <algorithm>
#include <utility>

#include "core/hex_reference.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

constexpr int64_t kVertexGrain = 4096;

// (other end point, edge) of every edge at v, ascending by the other end point, once each.
void edges_at(const HexTopology& t, int64_t v, std::vector<std::pair<int32_t, int32_t>>& out) {
  out.clear();
  for (HexId h : t.vertex_hexes(VertexId(v))) {
    int c = 0;
    while (c < 8 && t.hex_vertex(h, c).value() != v) ++c;
    if (c == 8) continue;
    for (int n = 0; n < 3; ++n)
      out.emplace_back(static_cast<int32_t>(t.hex_vertex(h, hex_ref::kCornerNeighbors[c][n]).value()),
                       static_cast<int32_t>(t.hex_edge(h, hex_ref::kCornerEdges[c][n]).value()));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace

VertexEdges::VertexEdges(const HexTopology& topology, int threads) : topology_(&topology) {
  // Per vertex from its hexes, in pieces of consecutive vertices: counts, running sums, then
  // each vertex writes its own range.
  const int64_t nv = topology.num_vertices();
  if (nv < 16 * kVertexGrain) threads = 1;  // threads would cost more than they save
  offsets_.assign(static_cast<size_t>(nv + 1), 0);
  parallel_ranges(nv, kVertexGrain, threads, Progress(), "vertex edges", [&](int64_t begin, int64_t end) {
    std::vector<std::pair<int32_t, int32_t>> local;
    for (int64_t i = begin; i < end; ++i) {
      edges_at(topology, i, local);
      offsets_[i + 1] = static_cast<int64_t>(local.size());
    }
  });
  for (int64_t v = 0; v < nv; ++v) offsets_[v + 1] += offsets_[v];
  edges_.resize(static_cast<size_t>(offsets_[nv]));
  parallel_ranges(nv, kVertexGrain, threads, Progress(), "vertex edges", [&](int64_t begin, int64_t end) {
    std::vector<std::pair<int32_t, int32_t>> local;
    for (int64_t i = begin; i < end; ++i) {
      edges_at(topology, i, local);
      int32_t* out = edges_.data() + offsets_[i];
      for (const auto& [other, e] : local) *out++ = e;
    }
  });
}

EdgeId VertexEdges::edge_between(VertexId a, VertexId b) const {
  for (EdgeId e : edges(a))
    if (other(e, a) == b) return e;
  return EdgeId::invalid();
}

}  // namespace hxs
