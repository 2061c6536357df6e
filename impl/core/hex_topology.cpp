// SPDX-License-Identifier: BSD-3-Clause
// The topology is built per vertex: a vertex owns the edges and quads of which it is the
// smallest vertex, and numbers them by first use in its (ascending) hexes; the fan of an edge
// is ordered from the hexes of its smaller vertex that contain it, without looking anything
// up elsewhere (each such hex gives the edge's two faces in it).
//
// Pieces of consecutive vertices own consecutive ids. On one thread all vertices form one
// piece taken in order, so ids are written final, each vertex's fans are built right after its
// edges and quads (while its hexes are in cache) and the piece's buffers become the arrays
// without a copy (first touches of memory are expensive). On several
// threads every piece numbers with local ids into its own buffers, a prefix sum over the
// pieces gives each piece's first id, a streaming pass adds that base to the hexes' slots (the
// owner of a slot is the smallest vertex of its edge or face, so its piece is known), and a
// second pass over the pieces builds the fans. No two threads write the same memory and the
// ids are those a single thread gives.
#include "core/hex_topology.hpp"

#include <algorithm>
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
constexpr int64_t kVertexGrain = 4096;  // vertices per piece of a parallel pass, at least
constexpr int64_t kSequentialPiece = 1 << 16;  // vertices between progress reports on one thread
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

// For corner c and its i-th face kCornerFaces[c][i], the face's other corners in ring order
// from c. The quad key seen from its smallest vertex v is (opposite, min(next, previous),
// max(next, previous)): the same from either hex, with no sort.
struct FaceRing {
  int next = 0, opposite = 0, previous = 0;
};
constexpr std::array<std::array<FaceRing, 3>, 8> make_face_rings() {
  std::array<std::array<FaceRing, 3>, 8> out{};
  for (int c = 0; c < 8; ++c)
    for (int i = 0; i < 3; ++i) {
      const auto& fc = hex_ref::kFaceCorners[hex_ref::kCornerFaces[c][i]];
      int k = 0;
      while (fc[k] != c) ++k;
      out[c][i] = FaceRing{fc[(k + 1) % 4], fc[(k + 2) % 4], fc[(k + 3) % 4]};
    }
  return out;
}
constexpr auto kFaceRings = make_face_rings();

// For local edge le: the index of the edge's other corner among each end corner's neighbours
// (kCornerNeighbors), at end 0 and at end 1.
constexpr std::array<std::array<int, 2>, 12> make_edge_slots() {
  std::array<std::array<int, 2>, 12> out{};
  for (int le = 0; le < 12; ++le)
    for (int end = 0; end < 2; ++end) {
      const int c = hex_ref::kEdgeCorners[le][end], other = hex_ref::kEdgeCorners[le][1 - end];
      for (int n = 0; n < 3; ++n)
        if (hex_ref::kCornerNeighbors[c][n] == other) out[le][end] = n;
    }
  return out;
}
constexpr auto kEdgeSlots = make_edge_slots();

// For face f and its k-th corner c = kFaceCorners[f][k]: the index of f among c's faces.
constexpr std::array<std::array<int, 4>, 6> make_face_slots() {
  std::array<std::array<int, 4>, 6> out{};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) {
      const int c = hex_ref::kFaceCorners[f][k];
      for (int i = 0; i < 3; ++i)
        if (hex_ref::kCornerFaces[c][i] == f) out[f][k] = i;
    }
  return out;
}
constexpr auto kFaceSlots = make_face_slots();

// What a vertex-hex entry of the build knows: the vertex's corner in the hex (bits 0-2), which
// of the corner's three edges the vertex owns (bits 3-5, by kCornerNeighbors index: the far
// end is larger) and which of its three faces (bits 6-8, by kCornerFaces index: the vertex is
// the face's smallest). Computed once per hex, so the per-vertex passes look only at what the
// vertex owns.
using CornerCode = uint16_t;
inline int code_corner(CornerCode x) { return x & 7; }
inline int code_edges(CornerCode x) { return (x >> 3) & 7; }
inline int code_faces(CornerCode x) { return (x >> 6) & 7; }

struct QuadKey {
  int64_t opposite, low, high;
};

// One hex around an edge, with the edge's two faces in it (as mesh quads).
struct FanHex {
  int32_t rank;  // which of the vertex's edges
  int32_t hex, qa, qb;
};

// A distinct quad around an edge: how many of the edge's hexes contain it and the first two
// of them (indices into the edge's hexes, ascending, so they are the quad's sides 0 and 1).
struct FanQuad {
  int32_t quad, count, side0, side1;
};

// Per piece of vertices: its part of the per-entity arrays, indexed by local id.
struct Piece {
  LargeVector<int32_t> edge_ends;    // 2 per edge
  LargeVector<int32_t> valence;      // 1 per edge
  LargeVector<int32_t> quad_hexes;   // 2 per quad
  LargeVector<int8_t> quad_faces;    // 2 per quad
  std::vector<int32_t> extra;        // local quad ids met a third time
  LargeVector<int32_t> fan_quads;    // the fans of the piece's edges, in edge order
  LargeVector<int32_t> fan_sizes;    // 1 per edge
  LargeVector<uint8_t> edge_flags;   // 1 per edge
  int64_t first_edge = 0, first_quad = 0;
};

// Scratch reused from vertex to vertex. fit() sizes it for a vertex's hexes (it only grows),
// so the inner loops write through plain pointers and nothing is allocated per vertex.
struct Scratch {
  std::vector<int64_t> neighbours;  // the far end of each owned edge of the vertex, by rank
  std::vector<int32_t> edge_hexes;  // hexes containing each owned edge, by rank
  std::vector<QuadKey> keys;        // each owned quad of the vertex, by rank
  std::vector<int32_t> quad_hexes;  // 2 per owned quad
  std::vector<int8_t> quad_faces;   // 2 per owned quad
  std::vector<FanHex> around, sorted;
  std::vector<int32_t> rank_start;
  std::vector<FanQuad> quads;
  std::vector<int32_t> ordered;
  int32_t num_around = 0, ranks = 0;

  void fit(size_t hexes) {
    const size_t slots = 3 * hexes;  // a corner has three edges and three faces
    if (around.size() >= slots) return;
    neighbours.resize(slots);
    edge_hexes.resize(slots);
    keys.resize(slots);
    quad_hexes.resize(2 * slots);
    quad_faces.resize(2 * slots);
    around.resize(slots);
    sorted.resize(slots);
    rank_start.resize(slots + 1);
    quads.resize(2 * slots);
    ordered.resize(2 * slots);
  }
};

}  // namespace

struct HexTopology::Builder {
  HexTopology& t;
  const int64_t* hexes;
  int64_t nv = 0, nh = 0;
  LargeVector<CornerCode> corners;  // what vertex_hexes_[k]'s vertex owns in it, during the build
  int64_t grain = 1, num_pieces = 0;
  bool sequential = true;
  std::vector<Piece> pieces;

  explicit Builder(HexTopology& topology, const HexMesh& mesh)
      : t(topology), hexes(mesh.hexes().data()), nv(mesh.num_vertices()), nh(mesh.num_hexes()) {}

  void build_vertex_hexes();
  void check_repeated_vertices() const;
  void plan_pieces(int threads);
  void number_vertex(int64_t v, Piece& piece, Scratch& s, bool record_fans);
  void collect_fan_hexes(int64_t v, Scratch& s) const;
  void order_fans(Piece& piece, Scratch& s) const;
  void build(int threads, const Progress& progress);
  void add_piece_bases(int threads, const Progress& progress);
  void gather(int threads);
  void finish_gather();
  void build_boundary();
};

void HexTopology::Builder::build_vertex_hexes() {
  LargeVector<int64_t>& offsets = t.vertex_hex_offsets_;
  offsets.assign(nv + 1, 0);
  for (int64_t i = 0; i < 8 * nh; ++i) ++offsets[hexes[i] + 1];
  for (int64_t v = 0; v < nv; ++v) offsets[v + 1] += offsets[v];
  // Filling backwards from each range's end leaves every vertex's hexes ascending and moves
  // offsets[v + 1] to the start of v's range; shifting by one then gives the offsets. Each
  // entry gets its CornerCode beside it, so no pass searches a hex for its vertex or compares
  // the hex's vertices again.
  t.vertex_hexes_.resize(8 * nh);
  corners.resize(8 * nh);
  int32_t* out = t.vertex_hexes_.data();
  CornerCode* corner = corners.data();
  for (int64_t h = nh - 1; h >= 0; --h) {
    const int64_t* hex = hexes + 8 * h;
    CornerCode code[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    for (int le = 0; le < 12; ++le) {
      const int end = hex[hex_ref::kEdgeCorners[le][1]] < hex[hex_ref::kEdgeCorners[le][0]];  // the smaller end
      code[hex_ref::kEdgeCorners[le][end]] |= static_cast<CornerCode>(8 << kEdgeSlots[le][end]);
    }
    for (int f = 0; f < 6; ++f) {
      const auto& fc = hex_ref::kFaceCorners[f];
      int k = 0;
      for (int j = 1; j < 4; ++j)
        if (hex[fc[j]] < hex[fc[k]]) k = j;
      code[fc[k]] |= static_cast<CornerCode>(64 << kFaceSlots[f][k]);
    }
    for (int c = 7; c >= 0; --c) {
      const int64_t k = --offsets[hex[c] + 1];
      out[k] = static_cast<int32_t>(h);
      corner[k] = code[c];
    }
  }
  for (int64_t v = 0; v < nv; ++v) offsets[v] = offsets[v + 1];
  offsets[nv] = 8 * nh;
}

void HexTopology::Builder::check_repeated_vertices() const {
  // A hex using v twice appears twice in a row in v's (ascending) hexes; the smallest such hex
  // is the first bad one in the mesh.
  int64_t bad = nh;
  const int32_t* vh = t.vertex_hexes_.data();
  for (int64_t v = 0; v < nv; ++v)
    for (int64_t k = t.vertex_hex_offsets_[v] + 1; k < t.vertex_hex_offsets_[v + 1]; ++k)
      if (vh[k] == vh[k - 1] && vh[k] < bad) bad = vh[k];
  if (bad == nh) return;
  const int64_t* c = hexes + 8 * bad;
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (c[i] == c[j])
        throw Error(ErrorCode::InvalidMesh, "hex " + std::to_string(bad) + " uses vertex " + std::to_string(c[i]) +
                                                " twice (corners " + std::to_string(i) + " and " + std::to_string(j) +
                                                "); topology is undefined for it");
}

void HexTopology::Builder::plan_pieces(int threads) {
  const int used = resolve_thread_count(threads, (nv + kVertexGrain - 1) / kVertexGrain);
  sequential = used == 1;
  // Several pieces per thread even out uneven pieces; one thread takes one piece. Ids do not
  // depend on the piece size.
  grain = sequential ? std::max<int64_t>(nv, 1)
                     : std::max<int64_t>(kVertexGrain, (nv + 4 * used - 1) / (4 * static_cast<int64_t>(used)));
  num_pieces = std::max<int64_t>(1, (nv + grain - 1) / grain);
  pieces.resize(static_cast<size_t>(num_pieces));
  // Each piece reserves its share of the expected counts (~3.3 edges and quads per hex; a
  // tenth more when there are several, which are uneven), so its buffers rarely grow (a copy).
  // A single piece's buffers are kept as the arrays, reserve included.
  const double slack = sequential ? 1.0 : 1.1;
  const size_t share = static_cast<size_t>(slack * 3.3 * static_cast<double>(nh) / static_cast<double>(num_pieces)) + 64;
  for (Piece& p : pieces) {
    p.edge_ends.reserve(2 * share);
    p.valence.reserve(share);
    p.quad_hexes.reserve(2 * share);
    p.quad_faces.reserve(2 * share);
    p.fan_quads.reserve(4 * share);  // each quad is in the fans of its four edges
    p.fan_sizes.reserve(share);
    p.edge_flags.reserve(share);
  }
}

// Numbers v's edges (to neighbours w > v) and quads (of which v is the smallest vertex) by
// first use in v's hexes. The first hex (ascending) of a quad is its side 0, the second its
// side 1; any further one makes it non-manifold. Hex slots get piece.first_edge/first_quad plus
// the local id: the final id on one thread, the local one (fixed later) on several. With
// `record_fans` (one thread, where every face at v already has its final id once v's own are
// numbered) the hexes around each owned edge are noted for order_fans().
void HexTopology::Builder::number_vertex(int64_t v, Piece& piece, Scratch& s, bool record_fans) {
  const int64_t k0 = t.vertex_hex_offsets_[v], k1 = t.vertex_hex_offsets_[v + 1];
  s.fit(static_cast<size_t>(k1 - k0));
  int64_t* neighbours = s.neighbours.data();
  int32_t* edge_hexes = s.edge_hexes.data();
  QuadKey* keys = s.keys.data();
  int32_t* quad_hexes = s.quad_hexes.data();
  int8_t* quad_faces = s.quad_faces.data();
  FanHex* around = s.around.data();
  int32_t edges = 0, quads = 0, num_around = 0;
  const int64_t first_quad = static_cast<int64_t>(piece.quad_faces.size() / 2);
  const int32_t edge_base = static_cast<int32_t>(piece.first_edge + static_cast<int64_t>(piece.valence.size()));
  const int32_t quad_base = static_cast<int32_t>(piece.first_quad + first_quad);
  const int32_t* vh = t.vertex_hexes_.data();
  for (int64_t k = k0; k < k1; ++k) {
    const int32_t h = vh[k];
    const CornerCode code = corners[k];
    const int c = code_corner(code);
    const int64_t* hex = hexes + 8 * static_cast<int64_t>(h);
    int32_t* hex_edges = t.hex_edges_.data() + 12 * static_cast<int64_t>(h);
    int32_t* hex_quads = t.hex_quads_.data() + 6 * static_cast<int64_t>(h);
    int32_t owned_edges[3];
    int owned = 0;
    for (int n = 0; n < 3; ++n) {
      if (!(code_edges(code) >> n & 1)) continue;
      const int64_t w = hex[hex_ref::kCornerNeighbors[c][n]];
      int32_t rank = 0;
      while (rank < edges && neighbours[rank] != w) ++rank;
      if (rank == edges) {
        neighbours[edges] = w;
        edge_hexes[edges] = 0;
        ++edges;
      }
      ++edge_hexes[rank];
      const int le = hex_ref::kCornerEdges[c][n];
      hex_edges[le] = edge_base + rank;
      owned_edges[owned++] = le | (rank << 4);
    }
    for (int i = 0; i < 3; ++i) {
      if (!(code_faces(code) >> i & 1)) continue;
      const FaceRing& ring = kFaceRings[c][i];
      const int64_t a = hex[ring.next], opposite = hex[ring.opposite], b = hex[ring.previous];
      const int64_t low = std::min(a, b), high = std::max(a, b);
      int32_t rank = 0;
      while (rank < quads && (keys[rank].opposite != opposite || keys[rank].low != low || keys[rank].high != high))
        ++rank;
      const int f = hex_ref::kCornerFaces[c][i];
      if (rank == quads) {
        keys[quads] = {opposite, low, high};
        quad_hexes[2 * quads] = h;
        quad_hexes[2 * quads + 1] = -1;
        quad_faces[2 * quads] = static_cast<int8_t>(f);
        quad_faces[2 * quads + 1] = -1;
        ++quads;
      } else if (quad_hexes[2 * rank + 1] < 0) {
        quad_hexes[2 * rank + 1] = h;
        quad_faces[2 * rank + 1] = static_cast<int8_t>(f);
      } else {
        piece.extra.push_back(static_cast<int32_t>(first_quad + rank));
      }
      hex_quads[f] = quad_base + rank;
    }
    if (record_fans)
      for (int i = 0; i < owned; ++i) {
        const int le = owned_edges[i] & 15;
        around[num_around++] = {owned_edges[i] >> 4, h, hex_quads[hex_ref::kEdgeFaces[le][0]],
                                hex_quads[hex_ref::kEdgeFaces[le][1]]};
      }
  }
  for (int32_t r = 0; r < edges; ++r) {
    piece.edge_ends.push_back(static_cast<int32_t>(v));
    piece.edge_ends.push_back(static_cast<int32_t>(neighbours[r]));
  }
  piece.valence.insert(piece.valence.end(), edge_hexes, edge_hexes + edges);
  piece.quad_hexes.insert(piece.quad_hexes.end(), quad_hexes, quad_hexes + 2 * quads);
  piece.quad_faces.insert(piece.quad_faces.end(), quad_faces, quad_faces + 2 * quads);
  s.num_around = num_around;
  s.ranks = edges;
}

// Several threads: the hexes around v's edges, from final hex slots (after add_piece_bases).
void HexTopology::Builder::collect_fan_hexes(int64_t v, Scratch& s) const {
  const int64_t k0 = t.vertex_hex_offsets_[v], k1 = t.vertex_hex_offsets_[v + 1];
  s.fit(static_cast<size_t>(k1 - k0));
  FanHex* around = s.around.data();
  int32_t first_edge = -1, ranks = 0, num_around = 0;
  const int32_t* vh = t.vertex_hexes_.data();
  for (int64_t k = k0; k < k1; ++k) {
    const int32_t h = vh[k];
    const CornerCode code = corners[k];
    const int c = code_corner(code);
    const int32_t* hex_edges = t.hex_edges_.data() + 12 * static_cast<int64_t>(h);
    const int32_t* hex_quads = t.hex_quads_.data() + 6 * static_cast<int64_t>(h);
    for (int n = 0; n < 3; ++n) {
      if (!(code_edges(code) >> n & 1)) continue;
      const int le = hex_ref::kCornerEdges[c][n];
      const int32_t e = hex_edges[le];
      if (first_edge < 0) first_edge = e;  // ranks follow first use, so rank 0 comes first
      const int32_t rank = e - first_edge;
      ranks = std::max(ranks, rank + 1);
      around[num_around++] = {rank, h, hex_quads[hex_ref::kEdgeFaces[le][0]], hex_quads[hex_ref::kEdgeFaces[le][1]]};
    }
  }
  s.num_around = num_around;
  s.ranks = ranks;
}

// The fans of v's edges, in edge order, from the hexes around them (s.around). Each fan is
// ordered by walking hex to hex across the quads that contain the edge, from its smallest
// boundary quad if it has one (so boundary fans run boundary to boundary), else from its
// smallest quad, leaving through that quad's side 0. A fan that does not close into one disc
// (interior) or half-disc (boundary) is kept ascending and flagged non-manifold.
void HexTopology::Builder::order_fans(Piece& piece, Scratch& s) const {
  const int32_t ranks = s.ranks, num_around = s.num_around;
  if (ranks == 0) return;
  // Group by edge, keeping each edge's hexes ascending (a counting sort over the ranks).
  int32_t* rank_start = s.rank_start.data();
  std::fill(rank_start, rank_start + ranks + 1, 0);
  const FanHex* all = s.around.data();
  for (int32_t i = 0; i < num_around; ++i) ++rank_start[all[i].rank + 1];
  for (int32_t r = 0; r < ranks; ++r) rank_start[r + 1] += rank_start[r];
  FanHex* sorted = s.sorted.data();
  for (int32_t i = 0; i < num_around; ++i) sorted[rank_start[all[i].rank]++] = all[i];
  // Every fan lists at most two quads per hex around it.
  const size_t fan_at = piece.fan_quads.size(), edge_at = piece.fan_sizes.size();
  piece.fan_quads.resize(fan_at + 2 * static_cast<size_t>(num_around));
  piece.fan_sizes.resize(edge_at + static_cast<size_t>(ranks));
  piece.edge_flags.resize(edge_at + static_cast<size_t>(ranks));
  int32_t* out = piece.fan_quads.data() + fan_at;
  FanQuad* quads = s.quads.data();
  int32_t* ordered = s.ordered.data();
  int32_t begin = 0;
  for (int32_t r = 0; r < ranks; ++r) {
    const int32_t end = rank_start[r];  // moved to the next rank's start by the fill
    const FanHex* around = sorted + begin;
    const int32_t valence = end - begin;
    begin = end;
    int32_t n = 0;
    for (int32_t i = 0; i < valence; ++i)
      for (int side = 0; side < 2; ++side) {
        const int32_t q = side == 0 ? around[i].qa : around[i].qb;
        int32_t j = 0;
        while (j < n && quads[j].quad != q) ++j;
        if (j == n) quads[n++] = {q, 1, i, -1};
        else if (++quads[j].count == 2) quads[j].side1 = i;
      }
    int32_t boundary_count = 0;
    int32_t start = -1, smallest = quads[0].quad;
    for (int32_t j = 0; j < n; ++j) {
      smallest = std::min(smallest, quads[j].quad);
      if (quads[j].count == 1) {
        ++boundary_count;
        if (start < 0 || quads[j].quad < start) start = quads[j].quad;
      }
    }
    if (start < 0) start = smallest;
    uint8_t flags = boundary_count > 0 ? kBoundary : 0;
    bool manifold = (boundary_count == 0 || boundary_count == 2) && n == valence + (boundary_count > 0 ? 1 : 0);
    int32_t count = 1;
    ordered[0] = start;
    int32_t q = start, prev_hex = -1;
    while (manifold) {
      int32_t j = 0;
      while (quads[j].quad != q) ++j;
      const int32_t side = around[quads[j].side0].hex != prev_hex ? quads[j].side0 : quads[j].side1;
      if (side < 0) break;  // reached the boundary
      const int32_t next = around[side].qa == q ? around[side].qb : around[side].qa;
      if (next == start) break;  // closed the cycle
      if (count >= n) {
        manifold = false;
        break;
      }
      ordered[count++] = next;
      prev_hex = around[side].hex;
      q = next;
    }
    if (manifold && count == n) {
      std::copy(ordered, ordered + n, out);
    } else {
      flags |= kNonManifold;  // quads left in ascending order
      for (int32_t j = 0; j < n; ++j) out[j] = quads[j].quad;
      std::sort(out, out + n);
    }
    out += n;
    piece.fan_sizes[edge_at + static_cast<size_t>(r)] = n;
    piece.edge_flags[edge_at + static_cast<size_t>(r)] = flags;
  }
  piece.fan_quads.resize(static_cast<size_t>(out - piece.fan_quads.data()));
}

void HexTopology::Builder::build(int threads, const Progress& progress) {
  build_vertex_hexes();
  check_repeated_vertices();
  progress.report(0.1, kStage);
  plan_pieces(threads);
  t.hex_edges_.resize(12 * nh);  // every slot is written by its edge's smaller vertex
  t.hex_quads_.resize(6 * nh);   // and by its face's smallest vertex
  if (sequential) {
    // One piece, the vertices in order: ids are final at once and the piece's buffers become
    // the arrays (gather). Progress is reported, and may cancel, every kSequentialPiece vertices.
    Piece& piece = pieces[0];
    Scratch s;
    const Progress numbering = progress.slice(0.1, 0.9);
    for (int64_t v = 0; v < nv; ++v) {
      if (v % kSequentialPiece == 0) {
        numbering.report(static_cast<double>(v) / static_cast<double>(nv), kStage);
        require_compact(static_cast<int64_t>(piece.valence.size()), "edges");
        require_compact(static_cast<int64_t>(piece.quad_faces.size() / 2), "quads");
      }
      number_vertex(v, piece, s, true);
      order_fans(piece, s);
    }
    require_compact(static_cast<int64_t>(piece.valence.size()), "edges");
    require_compact(static_cast<int64_t>(piece.quad_faces.size() / 2), "quads");
    numbering.report(1.0, kStage);
  } else {
    parallel_ranges(nv, grain, threads, progress.slice(0.1, 0.5), kStage, [&](int64_t begin, int64_t end) {
      Piece& piece = pieces[static_cast<size_t>(begin / grain)];
      Scratch s;
      for (int64_t v = begin; v < end; ++v) number_vertex(v, piece, s, false);
    });
    add_piece_bases(threads, progress.slice(0.5, 0.6));
    parallel_ranges(nv, grain, threads, progress.slice(0.6, 0.9), kStage, [&](int64_t begin, int64_t end) {
      Piece& piece = pieces[static_cast<size_t>(begin / grain)];
      Scratch s;
      for (int64_t v = begin; v < end; ++v) {
        collect_fan_hexes(v, s);
        order_fans(piece, s);
      }
    });
  }
  gather(threads);
  progress.report(0.95, kStage);
  build_boundary();
  progress.report(1.0, kStage);
}

// Several threads: each piece's first ids from the counts of the pieces before it, added to
// every hex slot the piece numbered.
void HexTopology::Builder::add_piece_bases(int threads, const Progress& progress) {
  int64_t edges = 0, quads = 0;
  for (Piece& piece : pieces) {
    piece.first_edge = edges;
    piece.first_quad = quads;
    edges += static_cast<int64_t>(piece.valence.size());
    quads += static_cast<int64_t>(piece.quad_faces.size() / 2);
  }
  require_compact(edges, "edges");
  require_compact(quads, "quads");
  parallel_ranges(nh, kHexGrain, threads, progress, kStage, [&](int64_t begin, int64_t end) {
    for (int64_t h = begin; h < end; ++h) {
      const int64_t* hex = hexes + 8 * h;
      int32_t* hex_edges = t.hex_edges_.data() + 12 * h;
      for (int le = 0; le < 12; ++le) {
        const int64_t owner = std::min(hex[hex_ref::kEdgeCorners[le][0]], hex[hex_ref::kEdgeCorners[le][1]]);
        hex_edges[le] += static_cast<int32_t>(pieces[static_cast<size_t>(owner / grain)].first_edge);
      }
      int32_t* hex_quads = t.hex_quads_.data() + 6 * h;
      for (int f = 0; f < 6; ++f) {
        const auto& fc = hex_ref::kFaceCorners[f];
        const int64_t owner = std::min(std::min(hex[fc[0]], hex[fc[1]]), std::min(hex[fc[2]], hex[fc[3]]));
        hex_quads[f] += static_cast<int32_t>(pieces[static_cast<size_t>(owner / grain)].first_quad);
      }
    }
  });
}

// Moves the pieces' parts into the final arrays (exactly sized), each piece at its first id.
void HexTopology::Builder::gather(int threads) {
  if (num_pieces == 1) {
    // One piece (always on one thread): its buffers are the arrays.
    // Moving them instead of copying touches half the memory, which matters where first
    // touches are slow (on this project's virtual machine a fresh 4 KiB page costs ~13 us);
    // they keep what the reserve left unused.
    Piece& piece = pieces[0];
    t.edge_vertices_.swap(piece.edge_ends);
    t.edge_valence_.swap(piece.valence);
    t.edge_flags_.swap(piece.edge_flags);
    t.quad_hexes_.swap(piece.quad_hexes);
    t.quad_faces_.swap(piece.quad_faces);
    t.edge_quads_.swap(piece.fan_quads);
    const int64_t ne = static_cast<int64_t>(t.edge_valence_.size());
    t.edge_quad_offsets_.resize(ne + 1);
    int64_t at = 0;
    for (int64_t e = 0; e < ne; ++e) {
      t.edge_quad_offsets_[e] = at;
      at += piece.fan_sizes[static_cast<size_t>(e)];
    }
    t.edge_quad_offsets_[ne] = at;
    LargeVector<int32_t>().swap(piece.fan_sizes);
    finish_gather();
    return;
  }
  const Piece& last = pieces.back();
  const int64_t ne = last.first_edge + static_cast<int64_t>(last.valence.size());
  const int64_t nq = last.first_quad + static_cast<int64_t>(last.quad_faces.size() / 2);
  std::vector<int64_t> first_fan(pieces.size() + 1, 0);
  for (size_t p = 0; p < pieces.size(); ++p)
    first_fan[p + 1] = first_fan[p] + static_cast<int64_t>(pieces[p].fan_quads.size());
  t.edge_vertices_.resize(2 * ne);
  t.edge_valence_.resize(ne);
  t.edge_flags_.resize(ne);
  t.edge_quad_offsets_.resize(ne + 1);
  t.edge_quads_.resize(first_fan.back());
  t.quad_hexes_.resize(2 * nq);
  t.quad_faces_.resize(2 * nq);
  parallel_chunks(num_pieces, sequential ? 1 : threads, Progress(), kStage, [&](int64_t p) {
    Piece& piece = pieces[static_cast<size_t>(p)];
    const int64_t e0 = piece.first_edge, q0 = piece.first_quad;
    std::copy(piece.edge_ends.begin(), piece.edge_ends.end(), t.edge_vertices_.begin() + 2 * e0);
    std::copy(piece.valence.begin(), piece.valence.end(), t.edge_valence_.begin() + e0);
    std::copy(piece.edge_flags.begin(), piece.edge_flags.end(), t.edge_flags_.begin() + e0);
    std::copy(piece.quad_hexes.begin(), piece.quad_hexes.end(), t.quad_hexes_.begin() + 2 * q0);
    std::copy(piece.quad_faces.begin(), piece.quad_faces.end(), t.quad_faces_.begin() + 2 * q0);
    std::copy(piece.fan_quads.begin(), piece.fan_quads.end(), t.edge_quads_.begin() + first_fan[p]);
    int64_t at = first_fan[p];
    for (size_t k = 0; k < piece.fan_sizes.size(); ++k) {
      t.edge_quad_offsets_[e0 + static_cast<int64_t>(k)] = at;
      at += piece.fan_sizes[k];
    }
    LargeVector<int32_t>().swap(piece.edge_ends);
    LargeVector<int32_t>().swap(piece.valence);
    LargeVector<uint8_t>().swap(piece.edge_flags);
    LargeVector<int32_t>().swap(piece.quad_hexes);
    LargeVector<int8_t>().swap(piece.quad_faces);
    LargeVector<int32_t>().swap(piece.fan_quads);
    LargeVector<int32_t>().swap(piece.fan_sizes);
  });
  t.edge_quad_offsets_[ne] = first_fan.back();
  finish_gather();
}

// The non-manifold lists from the pieces' findings; frees the build's corner codes.
void HexTopology::Builder::finish_gather() {
  const int64_t ne = t.num_edges();
  for (const Piece& piece : pieces)
    for (int32_t id : piece.extra) t.non_manifold_quads_.push_back(QuadId(id + piece.first_quad));
  std::sort(t.non_manifold_quads_.begin(), t.non_manifold_quads_.end());
  t.non_manifold_quads_.erase(std::unique(t.non_manifold_quads_.begin(), t.non_manifold_quads_.end()),
                              t.non_manifold_quads_.end());
  for (int64_t e = 0; e < ne; ++e)
    if (t.edge_flags_[e] & kNonManifold) t.non_manifold_edges_.push_back(EdgeId(e));
  LargeVector<CornerCode>().swap(corners);
}

void HexTopology::Builder::build_boundary() {
  const int64_t nq = t.num_quads();
  t.vertex_boundary_.assign(nv, 0);
  for (int64_t q = 0; q < nq; ++q) {
    if (t.quad_hexes_[2 * q + 1] >= 0) continue;
    t.boundary_quads_.push_back(QuadId(q));
    for (VertexId v : t.quad_vertices(QuadId(q))) t.vertex_boundary_[v.value()] = 1;
  }
  for (int64_t e = 0; e < t.num_edges(); ++e)
    if (t.edge_flags_[e] & kBoundary) t.boundary_edges_.push_back(EdgeId(e));
  for (int64_t v = 0; v < nv; ++v)
    if (t.vertex_boundary_[v]) t.boundary_vertices_.push_back(VertexId(v));
}

HexTopology::HexTopology(const HexMesh& mesh, int threads, const Progress& progress)
    : num_vertices_(mesh.num_vertices()) {
  require_compact(mesh.num_vertices(), "vertices");
  require_compact(mesh.num_hexes(), "hexes");
  hex_vertices_ = mesh.hexes().data();
  if (mesh.num_hexes() < kSerialBelow) threads = 1;
  progress.report(0.0, kStage);
  Builder(*this, mesh).build(threads, progress);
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
