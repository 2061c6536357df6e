// SPDX-License-Identifier: BSD-3-Clause
#include "core/find_non_manifold_vertices.hpp"

#include <algorithm>
#include <cstdint>

#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

/// Whether the hexes around v are connected through the quads at v (a search over at most a
/// few dozen hexes). `hexes` are v's hexes, ascending; only the three faces at v's corner of
/// each hex are crossed.
bool hexes_face_connected(const HexMesh& mesh, const HexTopology& t, int64_t v, IdSpan<HexId> hexes,
                          std::vector<uint8_t>& seen, std::vector<int32_t>& stack) {
  const size_t n = hexes.size();
  seen.assign(n, 0);
  stack.assign(1, 0);
  seen[0] = 1;
  size_t reached = 1;
  while (!stack.empty()) {
    const HexId h = hexes[static_cast<size_t>(stack.back())];
    stack.pop_back();
    int c = 0;
    while (c < 8 && mesh.hex_vertex(h, c).value() != v) ++c;
    if (c == 8) continue;
    for (int f : hex_ref::kCornerFaces[c]) {
      const HexId other = t.hex_neighbor(h, f);
      if (!other.valid()) continue;
      size_t j = 0;
      while (j < n && hexes[j] != other) ++j;
      if (j < n && !seen[j]) {
        seen[j] = 1;
        ++reached;
        stack.push_back(static_cast<int32_t>(j));
      }
    }
  }
  return reached == n;
}

}  // namespace

std::vector<VertexId> find_non_manifold_vertices(const HexMesh& mesh, const VertexEdges& vertex_edges, int threads) {
  const HexTopology& t = mesh.topology(threads);
  const size_t nv = static_cast<size_t>(t.num_vertices());
  std::vector<int32_t> boundary_quads_at(nv, 0), boundary_edges_at(nv, 0);
  for (QuadId q : t.boundary_quads())
    for (VertexId v : t.quad_vertices(q)) ++boundary_quads_at[static_cast<size_t>(v.value())];
  for (EdgeId e : t.boundary_edges())
    for (VertexId v : t.edge_vertices(e)) ++boundary_edges_at[static_cast<size_t>(v.value())];
  // Pieces of consecutive vertices; each piece lists its failures.
  constexpr int64_t kGrain = 4096;
  const int64_t n_all = t.num_vertices();
  if (n_all < 16 * kGrain) threads = 1;  // threads would cost more than they save
  std::vector<std::vector<VertexId>> failed(static_cast<size_t>((n_all + kGrain - 1) / kGrain));
  parallel_ranges(n_all, kGrain, threads, Progress(), "vertex neighbourhoods", [&](int64_t begin, int64_t end) {
    std::vector<VertexId>& out = failed[static_cast<size_t>(begin / kGrain)];
    std::vector<int32_t> stack;
    std::vector<uint8_t> seen;
    for (int64_t i = begin; i < end; ++i) {
      const int64_t v = i;
      const VertexId id(v);
      const auto hexes = t.vertex_hexes(id);
      if (hexes.empty()) continue;
      const bool boundary = t.is_boundary_vertex(id);
      const size_t k = static_cast<size_t>(v);
      const int64_t n = static_cast<int64_t>(hexes.size());
      const int64_t quads2 = 3 * n + boundary_quads_at[k];  // twice the number of quads at v
      const int64_t chi2 = 2 * vertex_edges.degree(id) - quads2 + 2 * n;
      const bool manifold = (!boundary || boundary_quads_at[k] == boundary_edges_at[k]) &&
                            chi2 == (boundary ? 2 : 4) && hexes_face_connected(mesh, t, v, hexes, seen, stack);
      if (!manifold) out.push_back(id);
    }
  });
  std::vector<VertexId> all;
  for (const auto& piece : failed) all.insert(all.end(), piece.begin(), piece.end());
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace hxs
