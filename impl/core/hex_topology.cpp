// SPDX-License-Identifier: BSD-3-Clause
#include "core/hex_topology.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/hex_mesh.hpp"
#include "core/hex_reference.hpp"
#include "core/mesh_limits.hpp"

namespace hxs {
namespace {

constexpr int64_t kMaxEntities = kMaxMeshEntities;

void require_compact(int64_t count, const char* what) {
  if (count > kMaxEntities)
    throw Error(ErrorCode::Unsupported, std::string("mesh has ") + std::to_string(count) + " " + what +
                                            "; topology supports at most 2^31-1");
}

}  // namespace

HexTopology::HexTopology(const HexMesh& mesh) : num_vertices_(mesh.num_vertices()) {
  require_compact(mesh.num_vertices(), "vertices");
  require_compact(mesh.num_hexes(), "hexes");
  hex_vertices_ = mesh.hexes().data();
  const int64_t nh = mesh.num_hexes();
  for (int64_t h = 0; h < nh; ++h) {
    const int64_t* c = hex_vertices_ + 8 * h;
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j)
        if (c[i] == c[j])
          throw Error(ErrorCode::InvalidMesh, "hex " + std::to_string(h) + " uses vertex " + std::to_string(c[i]) +
                                                  " twice (corners " + std::to_string(i) + " and " +
                                                  std::to_string(j) + "); topology is undefined for it");
  }
  build_vertex_hexes(mesh);
  build_edges(mesh);
  build_quads(mesh);
  build_fans();
  build_boundary();
}

void HexTopology::build_vertex_hexes(const HexMesh& mesh) {
  const int64_t nv = mesh.num_vertices();
  const int64_t nh = mesh.num_hexes();
  vertex_hex_offsets_.assign(nv + 1, 0);
  for (int64_t i = 0; i < 8 * nh; ++i) ++vertex_hex_offsets_[hex_vertices_[i] + 1];
  for (int64_t v = 0; v < nv; ++v) vertex_hex_offsets_[v + 1] += vertex_hex_offsets_[v];
  vertex_hexes_.resize(8 * nh);
  LargeVector<int64_t> fill(vertex_hex_offsets_.begin(), vertex_hex_offsets_.end() - 1);
  for (int64_t h = 0; h < nh; ++h)
    for (int c = 0; c < 8; ++c) vertex_hexes_[fill[hex_vertices_[8 * h + c]]++] = static_cast<int32_t>(h);
}

namespace {
// Which corner of hex h is vertex v (v is known to be a corner).
inline int corner_of(const int64_t* hex, int64_t v) {
  for (int c = 0; c < 8; ++c)
    if (hex[c] == v) return c;
  return -1;
}
}  // namespace

void HexTopology::build_edges(const HexMesh& mesh) {
  const int64_t nv = mesh.num_vertices();
  const int64_t nh = mesh.num_hexes();
  hex_edges_.assign(12 * nh, -1);
  edge_vertices_.clear();
  edge_vertices_.reserve(static_cast<size_t>(2 * 3.6 * static_cast<double>(nh)) + 64);  // #edges ≈ 3H + boundary
  // Edges are found from their smaller vertex v: the neighbours w > v among v's hexes,
  // deduplicated in a small list (a vertex has few neighbours), so the pass is linear.
  std::vector<std::pair<int64_t, int32_t>> local;
  for (int64_t v = 0; v < nv; ++v) {
    local.clear();
    for (int64_t k = vertex_hex_offsets_[v]; k < vertex_hex_offsets_[v + 1]; ++k) {
      const int64_t h = vertex_hexes_[k];
      const int64_t* hex = hex_vertices_ + 8 * h;
      const int c = corner_of(hex, v);
      for (int n = 0; n < 3; ++n) {
        const int64_t w = hex[hex_ref::kCornerNeighbors[c][n]];
        if (w < v) continue;
        int32_t id = -1;
        for (const auto& [u, e] : local)
          if (u == w) { id = e; break; }
        if (id < 0) {
          require_compact(num_edges() + 1, "edges");
          id = static_cast<int32_t>(num_edges());
          edge_vertices_.push_back(static_cast<int32_t>(v));
          edge_vertices_.push_back(static_cast<int32_t>(w));
          local.emplace_back(w, id);
        }
        hex_edges_[12 * h + hex_ref::kCornerEdges[c][n]] = id;
      }
    }
  }
  edge_valence_.assign(num_edges(), 0);
  for (int32_t e : hex_edges_) ++edge_valence_[e];
}

void HexTopology::build_quads(const HexMesh& mesh) {
  const int64_t nv = mesh.num_vertices();
  const int64_t nh = mesh.num_hexes();
  hex_quads_.assign(6 * nh, -1);
  quad_hexes_.clear();
  quad_faces_.clear();
  quad_hexes_.reserve(static_cast<size_t>(2 * 3.4 * static_cast<double>(nh)) + 64);  // #quads ≈ 3H + boundary/2
  quad_faces_.reserve(quad_hexes_.capacity());
  struct LocalQuad {
    std::array<int64_t, 3> key;
    int32_t id;
  };
  std::vector<LocalQuad> local;
  std::vector<int32_t> extra_hexes;  // quads met a third time
  for (int64_t v = 0; v < nv; ++v) {
    local.clear();
    for (int64_t k = vertex_hex_offsets_[v]; k < vertex_hex_offsets_[v + 1]; ++k) {
      const int64_t h = vertex_hexes_[k];
      const int64_t* hex = hex_vertices_ + 8 * h;
      const int c = corner_of(hex, v);
      for (int f : hex_ref::kCornerFaces[c]) {
        // The quad belongs to its smallest vertex v. Its key — the corner opposite v, then
        // v's two face neighbours in ascending order — is the same from either hex and needs
        // no sort.
        const auto& fc = hex_ref::kFaceCorners[f];
        int k = 0;
        while (fc[k] != c) ++k;
        const int64_t a = hex[fc[(k + 1) % 4]], opposite = hex[fc[(k + 2) % 4]], b = hex[fc[(k + 3) % 4]];
        if (a < v || b < v || opposite < v) continue;
        const std::array<int64_t, 3> key = {opposite, std::min(a, b), std::max(a, b)};
        int32_t id = -1;
        for (const auto& lq : local)
          if (lq.key[0] == key[0] && lq.key[1] == key[1] && lq.key[2] == key[2]) {
            id = lq.id;
            break;
          }
        if (id < 0) {
          require_compact(num_quads() + 1, "quads");
          id = static_cast<int32_t>(num_quads());
          quad_hexes_.push_back(static_cast<int32_t>(h));
          quad_hexes_.push_back(-1);
          quad_faces_.push_back(static_cast<int8_t>(f));
          quad_faces_.push_back(-1);
          local.push_back({key, id});
        } else if (quad_hexes_[2 * id + 1] < 0) {
          quad_hexes_[2 * id + 1] = static_cast<int32_t>(h);
          quad_faces_[2 * id + 1] = static_cast<int8_t>(f);
        } else {
          non_manifold_quads_.push_back(QuadId(id));
        }
        hex_quads_[6 * h + f] = id;
      }
    }
  }
  std::sort(non_manifold_quads_.begin(), non_manifold_quads_.end());
  non_manifold_quads_.erase(std::unique(non_manifold_quads_.begin(), non_manifold_quads_.end()),
                            non_manifold_quads_.end());
}

void HexTopology::build_fans() {
  const int64_t ne = num_edges();
  const int64_t nq = num_quads();
  edge_flags_.assign(ne, 0);
  edge_quad_offsets_.assign(ne + 1, 0);
  for (int64_t q = 0; q < nq; ++q)
    for (int k = 0; k < 4; ++k) ++edge_quad_offsets_[quad_edge(QuadId(q), k).value() + 1];
  for (int64_t e = 0; e < ne; ++e) edge_quad_offsets_[e + 1] += edge_quad_offsets_[e];
  edge_quads_.resize(edge_quad_offsets_[ne]);
  {
    LargeVector<int64_t> fill(edge_quad_offsets_.begin(), edge_quad_offsets_.end() - 1);
    for (int64_t q = 0; q < nq; ++q)
      for (int k = 0; k < 4; ++k) edge_quads_[fill[quad_edge(QuadId(q), k).value()]++] = static_cast<int32_t>(q);
  }
  // Order each fan by walking hex to hex across the quads that contain the edge. The walk
  // starts at a boundary quad if there is one, so boundary fans run boundary to boundary.
  std::vector<int32_t> ordered;
  for (int64_t e = 0; e < ne; ++e) {
    int32_t* first = edge_quads_.data() + edge_quad_offsets_[e];
    const int64_t n = edge_quad_offsets_[e + 1] - edge_quad_offsets_[e];
    int64_t boundary_count = 0;
    int32_t start = first[0];
    for (int64_t i = n - 1; i >= 0; --i)
      if (quad_hexes_[2 * first[i] + 1] < 0) {
        ++boundary_count;
        start = first[i];
      }
    if (boundary_count > 0) edge_flags_[e] |= kBoundary;
    bool manifold = (boundary_count == 0 || boundary_count == 2) &&
                    n == edge_valence_[e] + (boundary_count > 0 ? 1 : 0);
    ordered.clear();
    ordered.push_back(start);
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
      if (static_cast<int64_t>(ordered.size()) >= n) { manifold = false; break; }
      ordered.push_back(next);
      prev_hex = h;
      q = next;
    }
    if (manifold && static_cast<int64_t>(ordered.size()) == n) {
      std::copy(ordered.begin(), ordered.end(), first);
    } else {
      edge_flags_[e] |= kNonManifold;
      non_manifold_edges_.push_back(EdgeId(e));
    }
  }
}

void HexTopology::build_boundary() {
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
