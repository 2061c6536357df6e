// SPDX-License-Identifier: BSD-3-Clause
// Vertex → incident mesh edges, the one incidence the structure tracers need that HexTopology
// does not keep. Each vertex's edges are sorted by their other end point, which is the order
// the reference implementation (Gao et al. 2017) scans them in; the tracers pick the first
// admissible edge in this order, so the choice is deterministic and independent of how edge
// ids were numbered.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/hex_topology.hpp"
#include "core/id_span.hpp"
#include "core/ids.hpp"

namespace hxs {

class VertexEdges {
 public:
  /// Linear time (two counting passes over the edges, no sorting), on `threads` threads (0 = all);
  /// the result does not depend on the thread count.
  explicit VertexEdges(const HexTopology& topology, int threads = 0);

  IdSpan<EdgeId> edges(VertexId v) const {
    const int32_t* base = edges_.data();
    return {base + offsets_[v.value()], base + offsets_[v.value() + 1]};
  }
  /// The other end point of e, which must contain v.
  VertexId other(EdgeId e, VertexId v) const {
    const auto ends = topology_->edge_vertices(e);
    return ends[0] == v ? ends[1] : ends[0];
  }
  /// The edge joining a and b, or invalid.
  EdgeId edge_between(VertexId a, VertexId b) const;
  int64_t degree(VertexId v) const { return offsets_[v.value() + 1] - offsets_[v.value()]; }

  size_t memory_bytes() const { return offsets_.capacity() * sizeof(int64_t) + edges_.capacity() * sizeof(int32_t); }

 private:
  const HexTopology* topology_;
  std::vector<int64_t> offsets_;  // #vertices + 1
  std::vector<int32_t> edges_;    // 2 × #edges
};

}  // namespace hxs
