// SPDX-License-Identifier: BSD-3-Clause
#include "core/find_non_manifold_vertices.hpp"

#include <algorithm>
#include <cstdint>

#include "core/hex_reference.hpp"
#include "core/huge_page_allocator.hpp"
#include "core/hex_topology.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

constexpr int64_t kVertexGrain = 4096;

// Per thread: slot[h] is h's index among the hexes of the vertex at hand. A neighbour is one of
// them exactly when its slot points back at it, so slots are written per vertex and never
// cleared, and finding a neighbour costs one load instead of a search.
struct Around {
  LargeVector<int32_t> slot;  // one per hex: huge pages when large (first touches are costly)
  std::vector<uint64_t> adjacent;
  std::vector<uint8_t> seen;
  std::vector<int32_t> stack;
};

// The corner of hex `hex` at vertex v (v is a corner): compares without branches.
inline int corner_of(const int64_t* hex, int64_t v) {
  int c = 0;
  for (int k = 1; k < 8; ++k) c += (hex[k] == v) * k;
  return c;
}

/// Whether the hexes around v are connected through the quads at v: only the three faces at
/// v's corner of each hex are crossed. Up to 64 hexes (all but exotic vertices) the search runs
/// on bit masks; beyond, on a stack.
bool hexes_face_connected(const HexMesh& mesh, const HexTopology& t, int64_t v, IdSpan<HexId> hexes, Around& s) {
  const int32_t n = static_cast<int32_t>(hexes.size());
  for (int32_t i = 0; i < n; ++i) s.slot[static_cast<size_t>(hexes[static_cast<size_t>(i)].value())] = i;
  const int64_t* corners = mesh.hexes().data();
  auto neighbours = [&](int32_t i, auto&& visit) {
    const HexId h = hexes[static_cast<size_t>(i)];
    const int c = corner_of(corners + 8 * h.value(), v);
    for (int f : hex_ref::kCornerFaces[c]) {
      const QuadId q = t.hex_quad(h, f);
      const HexId a = t.quad_hex(q, 0), b = t.quad_hex(q, 1);
      const HexId other = a == h ? b : a;
      if (!other.valid()) continue;
      const int32_t j = s.slot[static_cast<size_t>(other.value())];
      if (j >= 0 && j < n && hexes[static_cast<size_t>(j)] == other) visit(j);
    }
  };
  if (n <= 64) {
    s.adjacent.resize(64);
    for (int32_t i = 0; i < n; ++i) {
      uint64_t mask = 0;
      neighbours(i, [&](int32_t j) { mask |= uint64_t(1) << j; });
      s.adjacent[static_cast<size_t>(i)] = mask;
    }
    uint64_t reached = 1, frontier = 1;
    while (frontier) {
      uint64_t next = 0;
      for (uint64_t bits = frontier; bits; bits &= bits - 1)
        next |= s.adjacent[static_cast<size_t>(__builtin_ctzll(bits))];
      frontier = next & ~reached;
      reached |= next;
    }
    return reached == (n == 64 ? ~uint64_t(0) : (uint64_t(1) << n) - 1);
  }
  s.seen.assign(static_cast<size_t>(n), 0);
  s.stack.assign(1, 0);
  s.seen[0] = 1;
  int32_t count = 1;
  while (!s.stack.empty()) {
    const int32_t i = s.stack.back();
    s.stack.pop_back();
    neighbours(i, [&](int32_t j) {
      if (s.seen[static_cast<size_t>(j)]) return;
      s.seen[static_cast<size_t>(j)] = 1;
      ++count;
      s.stack.push_back(j);
    });
  }
  return count == n;
}

}  // namespace

std::vector<VertexId> find_non_manifold_vertices(const HexMesh& mesh, const VertexEdges& vertex_edges, int threads) {
  const HexTopology& t = mesh.topology(threads);
  const size_t nv = static_cast<size_t>(t.num_vertices());
  LargeVector<int32_t> boundary_quads_at(nv, 0), boundary_edges_at(nv, 0);
  for (QuadId q : t.boundary_quads())
    for (VertexId v : t.quad_vertices(q)) ++boundary_quads_at[static_cast<size_t>(v.value())];
  for (EdgeId e : t.boundary_edges())
    for (VertexId v : t.edge_vertices(e)) ++boundary_edges_at[static_cast<size_t>(v.value())];
  // One contiguous range of vertices per thread (each needs its own slot array); each range
  // lists its failures, ascending, and the ranges are joined in order.
  const int64_t n_all = t.num_vertices();
  const int used = n_all < 16 * kVertexGrain ? 1 : resolve_thread_count(threads, n_all / kVertexGrain);
  const int64_t range = (n_all + used - 1) / std::max(used, 1);
  std::vector<std::vector<VertexId>> failed(static_cast<size_t>(used));
  parallel_chunks(used, used, Progress(), "vertex neighbourhoods", [&](int64_t part) {
    std::vector<VertexId>& out = failed[static_cast<size_t>(part)];
    Around s;
    s.slot.assign(static_cast<size_t>(t.num_hexes()), -1);
    for (int64_t v = part * range; v < std::min(n_all, (part + 1) * range); ++v) {
      const VertexId id(v);
      const auto hexes = t.vertex_hexes(id);
      if (hexes.empty()) continue;
      const bool boundary = t.is_boundary_vertex(id);
      const size_t k = static_cast<size_t>(v);
      const int64_t n = static_cast<int64_t>(hexes.size());
      const int64_t quads2 = 3 * n + boundary_quads_at[k];  // twice the number of quads at v
      const int64_t chi2 = 2 * vertex_edges.degree(id) - quads2 + 2 * n;
      const bool manifold = (!boundary || boundary_quads_at[k] == boundary_edges_at[k]) &&
                            chi2 == (boundary ? 2 : 4) && hexes_face_connected(mesh, t, v, hexes, s);
      if (!manifold) out.push_back(id);
    }
  });
  std::vector<VertexId> all;
  for (const auto& part : failed) all.insert(all.end(), part.begin(), part.end());
  return all;
}

}  // namespace hxs
