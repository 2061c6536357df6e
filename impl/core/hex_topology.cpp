// SPDX-License-Identifier: BSD-3-Clause
// The topology is built per vertex: a vertex owns the edges and quads of which it is the
// smallest vertex, and numbers them by first use in its (ascending) hexes. Each parallel pass
// takes pieces of consecutive vertices; a piece's edges and quads therefore have consecutive
// ids, known once the pieces before it are counted. So every piece builds its part with local
// ids into its own buffers, a prefix sum over the pieces gives each piece's first id, and a
// streaming pass adds that base to the hexes' slots (the owner of a slot is the smallest
// vertex of its edge or face, so its piece is known). No two threads write the same memory,
// no atomics are needed, and the ids are those a single thread would give.
#include "core/hex_topology.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/hex_mesh.hpp"
#include "core/hex_reference.hpp"
#include "core/mesh_limits.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

constexpr int64_t kMaxEntities = kMaxMeshEntities;
constexpr int64_t kVertexGrain = 4096;  // vertices per piece of a parallel pass
constexpr int64_t kHexGrain = 16384;
// Below this many hexes the passes run on the calling thread: starting and joining threads
// for each pass costs more than the work (and much more on a busy machine).
constexpr int64_t kSerialBelow = 50000;
constexpr const char* kStage = "building topology";

void require_compact(int64_t count, const char* what) {
  if (count > kMaxEntities)
    throw Error(ErrorCode::Unsupported, std::string("mesh has ") + std::to_string(count) + " " + what +
                                            "; topology supports at most 2^31-1");
}

// Which corner of hex h is vertex v (v is known to be a corner).
inline int corner_of(const int64_t* hex, int64_t v) {
  for (int c = 0; c < 8; ++c)
    if (hex[c] == v) return c;
  return -1;
}

// The quad key seen from its smallest vertex v at hex corner c, face f: the corner opposite v,
// then v's two face neighbours in ascending order (the same from either hex, no sort needed);
// false if v is not the quad's smallest vertex.
inline bool owned_quad_key(const int64_t* hex, int c, int f, int64_t v, std::array<int64_t, 3>& key) {
  const auto& fc = hex_ref::kFaceCorners[f];
  int k = 0;
  while (fc[k] != c) ++k;
  const int64_t a = hex[fc[(k + 1) % 4]], opposite = hex[fc[(k + 2) % 4]], b = hex[fc[(k + 3) % 4]];
  if (a < v || b < v || opposite < v) return false;
  key = {opposite, std::min(a, b), std::max(a, b)};
  return true;
}

}  // namespace

HexTopology::HexTopology(const HexMesh& mesh, int threads, const Progress& progress)
    : num_vertices_(mesh.num_vertices()) {
  require_compact(mesh.num_vertices(), "vertices");
  require_compact(mesh.num_hexes(), "hexes");
  hex_vertices_ = mesh.hexes().data();
  if (mesh.num_hexes() < kSerialBelow) threads = 1;
  progress.report(0.0, kStage);
  check_corners(mesh.num_hexes(), threads);
  build_vertex_hexes(mesh);
  progress.report(0.15, kStage);
  build_edges(threads, progress.slice(0.15, 0.4));
  build_quads(threads, progress.slice(0.4, 0.65));
  build_fans(threads, progress.slice(0.65, 0.95));
  build_boundary(threads, progress.slice(0.95, 1.0));
}

void HexTopology::check_corners(int64_t num_hexes, int threads) const {
  // Each piece stops at its first bad hex; the smallest of those is the first in the mesh.
  std::atomic<int64_t> first_bad{num_hexes};
  parallel_ranges(num_hexes, kHexGrain, threads, Progress(), kStage, [&](int64_t begin, int64_t end) {
    for (int64_t h = begin; h < end && h < first_bad.load(std::memory_order_relaxed); ++h) {
      const int64_t* c = hex_vertices_ + 8 * h;
      bool bad = false;
      for (int i = 0; i < 8 && !bad; ++i)
        for (int j = i + 1; j < 8 && !bad; ++j) bad = c[i] == c[j];
      if (!bad) continue;
      int64_t seen = first_bad.load();
      while (h < seen && !first_bad.compare_exchange_weak(seen, h)) {}
      return;
    }
  });
  const int64_t h = first_bad.load();
  if (h == num_hexes) return;
  const int64_t* c = hex_vertices_ + 8 * h;
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (c[i] == c[j])
        throw Error(ErrorCode::InvalidMesh, "hex " + std::to_string(h) + " uses vertex " + std::to_string(c[i]) +
                                                " twice (corners " + std::to_string(i) + " and " + std::to_string(j) +
                                                "); topology is undefined for it");
}

void HexTopology::build_vertex_hexes(const HexMesh& mesh) {
  const int64_t nv = mesh.num_vertices();
  const int64_t nh = mesh.num_hexes();
  vertex_hex_offsets_.assign(nv + 1, 0);
  for (int64_t i = 0; i < 8 * nh; ++i) ++vertex_hex_offsets_[hex_vertices_[i] + 1];
  for (int64_t v = 0; v < nv; ++v) vertex_hex_offsets_[v + 1] += vertex_hex_offsets_[v];
  // Filling backwards from each range's end leaves every vertex's hexes ascending and moves
  // offsets[v + 1] to the start of v's range; shifting by one then gives the offsets.
  vertex_hexes_.resize(8 * nh);
  for (int64_t h = nh - 1; h >= 0; --h)
    for (int c = 7; c >= 0; --c)
      vertex_hexes_[--vertex_hex_offsets_[hex_vertices_[8 * h + c] + 1]] = static_cast<int32_t>(h);
  for (int64_t v = 0; v < nv; ++v) vertex_hex_offsets_[v] = vertex_hex_offsets_[v + 1];
  vertex_hex_offsets_[nv] = 8 * nh;
}

namespace {

// Per piece of vertices: the piece's part of some per-entity arrays, with local ids.
template <class T>
struct PieceBuffers {
  std::vector<LargeVector<T>> parts;
  // `per_hex` values per hex expected in all: each part reserves its share and a tenth more,
  // so parts rarely grow (a copy) and their pages are huge ones.
  PieceBuffers(int64_t pieces, int64_t num_hexes, double per_hex) : parts(static_cast<size_t>(pieces)) {
    const double share = 1.1 * per_hex * static_cast<double>(num_hexes) / static_cast<double>(std::max<int64_t>(pieces, 1));
    for (auto& part : parts) part.reserve(static_cast<size_t>(share) + 64);
  }
  // First global index of every piece (in units of `per` values per entity), and the total.
  std::vector<int64_t> bases(int64_t per, const char* what, int64_t* total) const {
    std::vector<int64_t> out(parts.size());
    int64_t sum = 0;
    for (size_t p = 0; p < parts.size(); ++p) {
      out[p] = sum;
      sum += static_cast<int64_t>(parts[p].size()) / per;
    }
    require_compact(sum, what);
    *total = sum;
    return out;
  }
  // Moves the parts into `into` (already sized), piece p at bases[p] * per; frees them.
  template <class Vector>
  void gather(Vector& into, const std::vector<int64_t>& bases, int64_t per, int threads) {
    parallel_chunks(static_cast<int64_t>(parts.size()), threads, Progress(), kStage, [&](int64_t p) {
      LargeVector<T>& part = parts[static_cast<size_t>(p)];
      std::copy(part.begin(), part.end(), into.begin() + bases[static_cast<size_t>(p)] * per);
      LargeVector<T>().swap(part);
    });
  }
};

// Vertices per piece: a few pieces per thread (ids do not depend on it), at least a grain.
int64_t piece_size(int64_t nv, int threads) {
  const int64_t wanted = 4 * static_cast<int64_t>(resolve_thread_count(threads, nv));
  return std::max<int64_t>(kVertexGrain, (nv + wanted - 1) / std::max<int64_t>(wanted, 1));
}
int64_t pieces_of(int64_t nv, int64_t size) { return (nv + size - 1) / size; }

}  // namespace

void HexTopology::build_edges(int threads, const Progress& progress) {
  const int64_t nv = num_vertices_;
  const int64_t nh = static_cast<int64_t>(vertex_hexes_.size() / 8);
  const int64_t grain = piece_size(nv, threads), pieces = pieces_of(nv, grain);
  hex_edges_.resize(12 * nh);  // every slot is written by its edge's smaller vertex
  PieceBuffers<int32_t> ends(pieces, nh, 2 * 3.3), valence(pieces, nh, 3.3);  // ~3 edges per hex
  // v's edges are those to neighbours w > v, numbered by first use in v's hexes; a vertex
  // has few neighbours, so a small list deduplicates them.
  parallel_ranges(nv, grain, threads, progress.slice(0.0, 0.7), kStage, [&](int64_t begin, int64_t end) {
    const size_t p = static_cast<size_t>(begin / grain);
    LargeVector<int32_t>& my_ends = ends.parts[p];
    LargeVector<int32_t>& my_valence = valence.parts[p];
    for (int64_t v = begin; v < end; ++v) {
      const size_t first = my_valence.size();
      for (int64_t k = vertex_hex_offsets_[v]; k < vertex_hex_offsets_[v + 1]; ++k) {
        const int64_t h = vertex_hexes_[k];
        const int64_t* hex = hex_vertices_ + 8 * h;
        const int c = corner_of(hex, v);
        for (int n = 0; n < 3; ++n) {
          const int64_t w = hex[hex_ref::kCornerNeighbors[c][n]];
          if (w < v) continue;
          size_t id = first;
          while (id < my_valence.size() && my_ends[2 * id + 1] != w) ++id;
          if (id == my_valence.size()) {
            my_ends.push_back(static_cast<int32_t>(v));
            my_ends.push_back(static_cast<int32_t>(w));
            my_valence.push_back(0);
          }
          ++my_valence[id];
          hex_edges_[12 * h + hex_ref::kCornerEdges[c][n]] = static_cast<int32_t>(id);
        }
      }
    }
  });
  int64_t ne = 0;
  const std::vector<int64_t> base = valence.bases(1, "edges", &ne);
  edge_vertices_.resize(2 * ne);
  edge_valence_.resize(ne);
  ends.gather(edge_vertices_, base, 2, threads);
  valence.gather(edge_valence_, base, 1, threads);
  parallel_ranges(nh, kHexGrain, threads, progress.slice(0.7, 1.0), kStage, [&](int64_t begin, int64_t end) {
    for (int64_t h = begin; h < end; ++h) {
      const int64_t* hex = hex_vertices_ + 8 * h;
      for (int le = 0; le < 12; ++le) {
        const int64_t owner = std::min(hex[hex_ref::kEdgeCorners[le][0]], hex[hex_ref::kEdgeCorners[le][1]]);
        hex_edges_[12 * h + le] += static_cast<int32_t>(base[static_cast<size_t>(owner / grain)]);
      }
    }
  });
}

void HexTopology::build_quads(int threads, const Progress& progress) {
  const int64_t nv = num_vertices_;
  const int64_t nh = static_cast<int64_t>(vertex_hexes_.size() / 8);
  const int64_t grain = piece_size(nv, threads), pieces = pieces_of(nv, grain);
  hex_quads_.resize(6 * nh);
  PieceBuffers<int32_t> hexes(pieces, nh, 2 * 3.2);  // ~3 quads per hex
  PieceBuffers<int8_t> faces(pieces, nh, 2 * 3.2);
  std::vector<std::vector<int32_t>> extra(static_cast<size_t>(pieces));  // local ids met a third time
  // v's quads are those whose smallest vertex it is, numbered by first use; the first hex
  // (ascending) is side 0, the second side 1, any further one makes the quad non-manifold.
  parallel_ranges(nv, grain, threads, progress.slice(0.0, 0.7), kStage, [&](int64_t begin, int64_t end) {
    const size_t p = static_cast<size_t>(begin / grain);
    LargeVector<int32_t>& my_hexes = hexes.parts[p];
    LargeVector<int8_t>& my_faces = faces.parts[p];
    std::vector<std::array<int64_t, 3>> keys;
    std::array<int64_t, 3> key;
    for (int64_t v = begin; v < end; ++v) {
      keys.clear();
      const size_t first = my_hexes.size() / 2;
      for (int64_t k = vertex_hex_offsets_[v]; k < vertex_hex_offsets_[v + 1]; ++k) {
        const int64_t h = vertex_hexes_[k];
        const int64_t* hex = hex_vertices_ + 8 * h;
        const int c = corner_of(hex, v);
        for (int f : hex_ref::kCornerFaces[c]) {
          if (!owned_quad_key(hex, c, f, v, key)) continue;
          size_t rank = 0;
          while (rank < keys.size() && keys[rank] != key) ++rank;
          const size_t id = first + rank;
          if (rank == keys.size()) {
            keys.push_back(key);
            my_hexes.push_back(static_cast<int32_t>(h));
            my_hexes.push_back(-1);
            my_faces.push_back(static_cast<int8_t>(f));
            my_faces.push_back(-1);
          } else if (my_hexes[2 * id + 1] < 0) {
            my_hexes[2 * id + 1] = static_cast<int32_t>(h);
            my_faces[2 * id + 1] = static_cast<int8_t>(f);
          } else {
            extra[p].push_back(static_cast<int32_t>(id));
          }
          hex_quads_[6 * h + f] = static_cast<int32_t>(id);
        }
      }
    }
  });
  int64_t nq = 0;
  const std::vector<int64_t> base = hexes.bases(2, "quads", &nq);
  quad_hexes_.resize(2 * nq);
  quad_faces_.resize(2 * nq);
  hexes.gather(quad_hexes_, base, 2, threads);
  faces.gather(quad_faces_, base, 2, threads);
  for (size_t p = 0; p < extra.size(); ++p)
    for (int32_t id : extra[p]) non_manifold_quads_.push_back(QuadId(id + base[p]));
  std::sort(non_manifold_quads_.begin(), non_manifold_quads_.end());
  non_manifold_quads_.erase(std::unique(non_manifold_quads_.begin(), non_manifold_quads_.end()),
                            non_manifold_quads_.end());
  parallel_ranges(nh, kHexGrain, threads, progress.slice(0.7, 1.0), kStage, [&](int64_t begin, int64_t end) {
    for (int64_t h = begin; h < end; ++h) {
      const int64_t* hex = hex_vertices_ + 8 * h;
      for (int f = 0; f < 6; ++f) {
        const auto& fc = hex_ref::kFaceCorners[f];
        const int64_t owner = std::min(std::min(hex[fc[0]], hex[fc[1]]), std::min(hex[fc[2]], hex[fc[3]]));
        hex_quads_[6 * h + f] += static_cast<int32_t>(base[static_cast<size_t>(owner / grain)]);
      }
    }
  });
}

void HexTopology::build_fans(int threads, const Progress& progress) {
  const int64_t nv = num_vertices_;
  const int64_t ne = num_edges();
  const int64_t nh = static_cast<int64_t>(vertex_hexes_.size() / 8);
  const int64_t grain = piece_size(nv, threads), pieces = pieces_of(nv, grain);
  edge_flags_.resize(ne);
  PieceBuffers<int32_t> fans(pieces, nh, 4 * 3.2);  // 4 edges per quad
  std::vector<std::vector<int64_t>> sizes(static_cast<size_t>(pieces));  // per edge of the piece
  // The edges a piece owns have consecutive ids, so its fans, in id order, are one run of
  // the final array. Each fan is ordered by walking hex to hex across the quads that contain
  // the edge, from the edge's smallest boundary quad if it has one (so boundary fans run
  // boundary to boundary), else from its smallest quad, leaving through side 0's hex.
  parallel_ranges(nv, grain, threads, progress.slice(0.0, 0.9), kStage, [&](int64_t begin, int64_t end) {
    const size_t p = static_cast<size_t>(begin / grain);
    LargeVector<int32_t>& out = fans.parts[p];
    std::vector<int64_t>& my_sizes = sizes[p];
    std::vector<std::vector<int32_t>> around;  // quads at each edge of v, by rank
    std::vector<int32_t> ordered;
    for (int64_t v = begin; v < end; ++v) {
      int32_t first_edge = -1;
      size_t count = 0;
      for (int64_t k = vertex_hex_offsets_[v]; k < vertex_hex_offsets_[v + 1]; ++k) {
        const int64_t h = vertex_hexes_[k];
        const int64_t* hex = hex_vertices_ + 8 * h;
        const int c = corner_of(hex, v);
        for (int n = 0; n < 3; ++n) {
          if (hex[hex_ref::kCornerNeighbors[c][n]] < v) continue;
          const int le = hex_ref::kCornerEdges[c][n];
          const int32_t e = hex_edges_[12 * h + le];
          if (first_edge < 0) first_edge = e;  // ranks follow first use, so rank 0 comes first
          const size_t rank = static_cast<size_t>(e - first_edge);
          if (rank >= around.size()) around.resize(rank + 1);
          if (rank >= count) {
            for (size_t r = count; r <= rank; ++r) around[r].clear();
            count = rank + 1;
          }
          for (int side = 0; side < 2; ++side) {
            const int32_t q = hex_quads_[6 * h + hex_ref::kEdgeFaces[le][side]];
            if (std::find(around[rank].begin(), around[rank].end(), q) == around[rank].end()) around[rank].push_back(q);
          }
        }
      }
      for (size_t rank = 0; rank < count; ++rank) {
        const int32_t e = first_edge + static_cast<int32_t>(rank);
        std::vector<int32_t>& quads = around[rank];
        const int64_t n = static_cast<int64_t>(quads.size());
        int64_t boundary_count = 0;
        int32_t start = -1, smallest = quads.empty() ? -1 : quads[0];
        for (int32_t q : quads) {
          smallest = std::min(smallest, q);
          if (quad_hexes_[2 * q + 1] < 0) {
            ++boundary_count;
            if (start < 0 || q < start) start = q;
          }
        }
        if (start < 0) start = smallest;
        uint8_t flags = boundary_count > 0 ? kBoundary : 0;
        bool manifold = n > 0 && (boundary_count == 0 || boundary_count == 2) &&
                        n == edge_valence_[e] + (boundary_count > 0 ? 1 : 0);
        ordered.assign(1, start);
        int32_t q = start;
        int32_t prev_hex = -1;
        while (manifold) {
          const int32_t h = quad_hexes_[2 * q] != prev_hex ? quad_hexes_[2 * q] : quad_hexes_[2 * q + 1];
          if (h < 0) break;  // reached the boundary
          const int le = local_edge_of(HexId(h), EdgeId(e));
          const int32_t qa = hex_quads_[6 * h + hex_ref::kEdgeFaces[le][0]];
          const int32_t qb = hex_quads_[6 * h + hex_ref::kEdgeFaces[le][1]];
          const int32_t next = qa == q ? qb : qa;
          if (next == start) break;  // closed the cycle
          if (static_cast<int64_t>(ordered.size()) >= n) {
            manifold = false;
            break;
          }
          ordered.push_back(next);
          prev_hex = h;
          q = next;
        }
        if (manifold && static_cast<int64_t>(ordered.size()) == n) {
          out.insert(out.end(), ordered.begin(), ordered.end());
        } else {
          flags |= kNonManifold;  // quads left in ascending order
          std::sort(quads.begin(), quads.end());
          out.insert(out.end(), quads.begin(), quads.end());
        }
        my_sizes.push_back(n);
        edge_flags_[e] = flags;
      }
    }
  });
  // Offsets: each piece's run starts where the previous pieces' runs end.
  std::vector<int64_t> run(static_cast<size_t>(pieces)), first_edge(static_cast<size_t>(pieces));
  int64_t quads_total = 0, edges_total = 0;
  for (size_t p = 0; p < run.size(); ++p) {
    run[p] = quads_total;
    first_edge[p] = edges_total;
    quads_total += static_cast<int64_t>(fans.parts[p].size());
    edges_total += static_cast<int64_t>(sizes[p].size());
  }
  edge_quad_offsets_.resize(ne + 1);
  edge_quad_offsets_[ne] = quads_total;
  edge_quads_.resize(quads_total);
  parallel_chunks(pieces, threads, progress.slice(0.9, 1.0), kStage, [&](int64_t p) {
    const size_t i = static_cast<size_t>(p);
    int64_t at = run[i];
    for (size_t k = 0; k < sizes[i].size(); ++k) {
      edge_quad_offsets_[first_edge[i] + static_cast<int64_t>(k)] = at;
      at += sizes[i][k];
    }
    std::copy(fans.parts[i].begin(), fans.parts[i].end(), edge_quads_.begin() + run[i]);
    LargeVector<int32_t>().swap(fans.parts[i]);
    std::vector<int64_t>().swap(sizes[i]);
  });
  for (int64_t e = 0; e < ne; ++e)
    if (edge_flags_[e] & kNonManifold) non_manifold_edges_.push_back(EdgeId(e));
}

void HexTopology::build_boundary(int /*threads*/, const Progress& progress) {
  // Streaming passes over quads, edges and vertices: cheap next to the passes above.
  const int64_t nq = num_quads();
  vertex_boundary_.assign(num_vertices_, 0);
  for (int64_t q = 0; q < nq; ++q) {
    if (quad_hexes_[2 * q + 1] >= 0) continue;
    boundary_quads_.push_back(QuadId(q));
    for (VertexId v : quad_vertices(QuadId(q))) vertex_boundary_[v.value()] = 1;
  }
  for (int64_t e = 0; e < num_edges(); ++e)
    if (edge_flags_[e] & kBoundary) boundary_edges_.push_back(EdgeId(e));
  for (int64_t v = 0; v < num_vertices_; ++v)
    if (vertex_boundary_[v]) boundary_vertices_.push_back(VertexId(v));
  progress.report(1.0, kStage);
}

int HexTopology::local_edge_of(HexId h, EdgeId e) const {
  const int32_t* edges = hex_edges_.data() + 12 * h.value();
  for (int k = 0; k < 12; ++k)
    if (edges[k] == e.value()) return k;
  return -1;
}

int HexTopology::local_face_of(HexId h, QuadId q) const {
  const int32_t* quads = hex_quads_.data() + 6 * h.value();
  for (int k = 0; k < 6; ++k)
    if (quads[k] == q.value()) return k;
  return -1;
}

HexId HexTopology::hex_neighbor(HexId h, int local_face) const {
  return quad_other_hex(hex_quad(h, local_face), h);
}

HexId HexTopology::quad_other_hex(QuadId q, HexId h) const {
  const int32_t a = quad_hexes_[2 * q.value()];
  const int32_t b = quad_hexes_[2 * q.value() + 1];
  if (a == h.value()) return HexId(b);
  if (b == h.value()) return HexId(a);
  return HexId::invalid();
}

HexId HexTopology::edge_fan_hex(EdgeId e, int64_t i) const {
  const IdSpan<QuadId> fan = edge_quads(e);
  const QuadId a = fan[static_cast<size_t>(i)];
  const QuadId b = fan[static_cast<size_t>((i + 1) % static_cast<int64_t>(fan.size()))];
  const int32_t a0 = quad_hexes_[2 * a.value()], a1 = quad_hexes_[2 * a.value() + 1];
  const int32_t b0 = quad_hexes_[2 * b.value()], b1 = quad_hexes_[2 * b.value() + 1];
  if (a0 >= 0 && (a0 == b0 || a0 == b1)) return HexId(a0);
  if (a1 >= 0 && (a1 == b0 || a1 == b1)) return HexId(a1);
  return HexId::invalid();
}

std::array<VertexId, 4> HexTopology::quad_vertices(QuadId q) const {
  const int64_t h = quad_hexes_[2 * q.value()];
  const int f = quad_faces_[2 * q.value()];
  const int64_t* hex = hex_vertices_ + 8 * h;
  const auto& fc = hex_ref::kFaceCorners[f];
  return {VertexId(hex[fc[0]]), VertexId(hex[fc[1]]), VertexId(hex[fc[2]]), VertexId(hex[fc[3]])};
}

EdgeId HexTopology::quad_edge(QuadId q, int k) const {
  const int64_t h = quad_hexes_[2 * q.value()];
  const int f = quad_faces_[2 * q.value()];
  return EdgeId(hex_edges_[12 * h + hex_ref::kFaceEdges[f][k]]);
}

size_t HexTopology::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return sizeof(*this) + bytes(vertex_hex_offsets_) + bytes(vertex_hexes_) + bytes(hex_edges_) +
         bytes(hex_quads_) + bytes(edge_vertices_) + bytes(edge_valence_) + bytes(edge_flags_) +
         bytes(edge_quad_offsets_) + bytes(edge_quads_) + bytes(quad_hexes_) + bytes(quad_faces_) +
         bytes(vertex_boundary_) + bytes(boundary_quads_) + bytes(boundary_edges_) +
         bytes(boundary_vertices_) + bytes(non_manifold_quads_) + bytes(non_manifold_edges_);
}

}  // namespace hxs
