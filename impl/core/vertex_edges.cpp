// SPDX-License-Identifier: BSD-3-Clause
#include "core/vertex_edges.hpp"

#include <algorithm>
#include <utility>

#include "core/huge_page_allocator.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

constexpr int64_t kVertexGrain = 4096;

}  // namespace

VertexEdges::VertexEdges(const HexTopology& topology, int threads) : topology_(&topology) {
  // No per-vertex sorting is needed: HexTopology numbers edges by their smaller end point, so
  // scanning edges by id visits smaller end points in ascending order. Each vertex's list is
  // its edges to smaller neighbours, then to larger ones:
  //  - the first part is filled by scanning the edges by id (its other ends ascend);
  //  - the second by scanning vertices b ascending and, for each edge (a, b) of b's first part,
  //    appending it to a's second part (its other ends b ascend).
  // Two counting passes, no comparisons. On several threads each thread scans everything and
  // writes only the lists of its own range of vertices, so the lists are the same.
  const int64_t nv = topology.num_vertices();
  const int64_t ne = topology.num_edges();
  offsets_.assign(static_cast<size_t>(nv + 1), 0);
  // Temporaries on huge pages when large: first touches of fresh memory are costly.
  LargeVector<int32_t> smaller(static_cast<size_t>(nv), 0);  // edges to smaller neighbours
  for (int64_t e = 0; e < ne; ++e) {
    const auto ends = topology.edge_vertices(EdgeId(e));
    ++offsets_[static_cast<size_t>(ends[0].value()) + 1];
    ++offsets_[static_cast<size_t>(ends[1].value()) + 1];
    ++smaller[static_cast<size_t>(ends[1].value())];
  }
  for (int64_t v = 0; v < nv; ++v) offsets_[v + 1] += offsets_[v];
  edges_.resize(static_cast<size_t>(offsets_[nv]));
  const int used = nv < 16 * kVertexGrain ? 1 : resolve_thread_count(threads, nv / kVertexGrain);
  const int64_t range = (nv + used - 1) / used;
  LargeVector<int64_t> cursor(offsets_.begin(), offsets_.end() - 1);  // fill positions
  parallel_chunks(used, used, Progress(), "vertex edges", [&](int64_t part) {
    const int64_t lo = part * range, hi = std::min(nv, lo + range);
    for (int64_t e = 0; e < ne; ++e) {
      const int64_t b = topology.edge_vertices(EdgeId(e))[1].value();
      if (b >= lo && b < hi) edges_[static_cast<size_t>(cursor[b]++)] = static_cast<int32_t>(e);
    }
  });
  // cursor[v] is now where v's edges to larger neighbours start.
  parallel_chunks(used, used, Progress(), "vertex edges", [&](int64_t part) {
    const int64_t lo = part * range, hi = std::min(nv, lo + range);
    for (int64_t b = 0; b < nv; ++b) {
      for (int64_t k = offsets_[b]; k < offsets_[b] + smaller[static_cast<size_t>(b)]; ++k) {
        const int32_t e = edges_[static_cast<size_t>(k)];
        const int64_t a = topology.edge_vertices(EdgeId(e))[0].value();
        if (a >= lo && a < hi) edges_[static_cast<size_t>(cursor[a]++)] = e;
      }
    }
  });
}

EdgeId VertexEdges::edge_between(VertexId a, VertexId b) const {
  for (EdgeId e : edges(a))
    if (other(e, a) == b) return e;
  return EdgeId::invalid();
}

}  // namespace hxs
