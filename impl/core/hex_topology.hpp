// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "core/id_span.hpp"
#include "core/ids.hpp"
#include "core/progress.hpp"

namespace hxs {

class HexMesh;

/// Derived topology of a HexMesh: unique edges and quads with stable ids, hex→edge/quad,
/// quad→hexes, edge→quads ordered around the edge (the fan), vertex→hexes, boundary sets and
/// valences. Built in time and memory linear in the mesh size. Ids are deterministic: edges
/// and quads are numbered by their smallest vertex, then by first use in hex order.
///
/// Storage is 32-bit, so a mesh may have at most 2^31-1 vertices, edges, quads and hexes
/// (far beyond what fits in memory today); a larger one throws Error(Unsupported).
///
/// Non-manifold input is not refused here: a quad shared by more than two hexes keeps its
/// first two and is listed in non_manifold_quads(); an edge whose hexes do not form one
/// (half-)disc keeps its quads unordered and is listed in non_manifold_edges().
class HexTopology {
 public:
  /// Borrows the mesh's connectivity: the mesh must outlive this object (HexMesh::topology()
  /// guarantees that). Throws Error(InvalidMesh) if a hex uses one vertex twice.
  /// Built on `threads` threads (0 = all hardware threads); every array is identical for any
  /// thread count. `progress` gets the stage "building topology" and may cancel.
  explicit HexTopology(const HexMesh& mesh, int threads = 0, const Progress& progress = {});

  int64_t num_vertices() const { return num_vertices_; }
  int64_t num_edges() const { return static_cast<int64_t>(edge_vertices_.size() / 2); }
  int64_t num_quads() const { return static_cast<int64_t>(quad_hexes_.size() / 2); }
  int64_t num_hexes() const { return static_cast<int64_t>(hex_quads_.size() / 6); }

  // --- hexes
  /// The mesh edge at local edge `local_edge` (hex_reference.hpp) of hex h.
  EdgeId hex_edge(HexId h, int local_edge) const { return EdgeId(hex_edges_[12 * h.value() + local_edge]); }
  /// Corner `corner` of hex h (the mesh's connectivity, which this object borrows).
  VertexId hex_vertex(HexId h, int corner) const { return VertexId(hex_vertices_[8 * h.value() + corner]); }
  /// The mesh quad at local face `local_face` of hex h.
  QuadId hex_quad(HexId h, int local_face) const { return QuadId(hex_quads_[6 * h.value() + local_face]); }
  // The small queries below are inline: the structure passes call them per hex and face.
  /// Local edge index of e in h, or -1.
  int local_edge_of(HexId h, EdgeId e) const {
    const int32_t* edges = hex_edges_.data() + 12 * h.value();
    for (int k = 0; k < 12; ++k)
      if (edges[k] == e.value()) return k;
    return -1;
  }
  /// Local face index of q in h, or -1.
  int local_face_of(HexId h, QuadId q) const {
    const int32_t* quads = hex_quads_.data() + 6 * h.value();
    for (int k = 0; k < 6; ++k)
      if (quads[k] == q.value()) return k;
    return -1;
  }
  /// The hex across local face f of h (invalid on the boundary).
  HexId hex_neighbor(HexId h, int local_face) const { return quad_other_hex(hex_quad(h, local_face), h); }

  // --- edges
  std::array<VertexId, 2> edge_vertices(EdgeId e) const {
    return {VertexId(edge_vertices_[2 * e.value()]), VertexId(edge_vertices_[2 * e.value() + 1])};
  }
  /// Number of hexes containing the edge.
  int64_t edge_valence(EdgeId e) const { return edge_valence_[e.value()]; }
  bool is_boundary_edge(EdgeId e) const { return edge_flags_[e.value()] & kBoundary; }
  /// Quads containing e, ordered around it: consecutive quads share a hex. Interior edge: a
  /// cycle of valence quads; boundary edge: valence+1 quads, first and last on the boundary.
  IdSpan<QuadId> edge_quads(EdgeId e) const {
    const int32_t* base = edge_quads_.data();
    return {base + edge_quad_offsets_[e.value()], base + edge_quad_offsets_[e.value() + 1]};
  }
  /// The hex between fan quads i and i+1 (cyclically for interior edges), i < valence.
  HexId edge_fan_hex(EdgeId e, int64_t i) const;

  // --- quads
  /// side 0 is always a hex; side 1 is invalid for a boundary quad.
  HexId quad_hex(QuadId q, int side) const { return HexId(quad_hexes_[2 * q.value() + side]); }
  /// Local face index of q in quad_hex(q, side).
  int quad_local_face(QuadId q, int side) const { return quad_faces_[2 * q.value() + side]; }
  bool is_boundary_quad(QuadId q) const { return quad_hexes_[2 * q.value() + 1] < 0; }
  /// Corners counter-clockwise seen from outside quad_hex(q, 0) (outward for a boundary quad).
  std::array<VertexId, 4> quad_vertices(QuadId q) const;
  /// Edge k joins quad_vertices k and k+1 (mod 4).
  EdgeId quad_edge(QuadId q, int k) const;
  /// The hex on the other side of q from h (invalid on the boundary or if h is not beside q).
  HexId quad_other_hex(QuadId q, HexId h) const {
    const int32_t a = quad_hexes_[2 * q.value()];
    const int32_t b = quad_hexes_[2 * q.value() + 1];
    if (a == h.value()) return HexId(b);
    if (b == h.value()) return HexId(a);
    return HexId::invalid();
  }

  // --- vertices
  IdSpan<HexId> vertex_hexes(VertexId v) const {
    const int32_t* base = vertex_hexes_.data();
    return {base + vertex_hex_offsets_[v.value()], base + vertex_hex_offsets_[v.value() + 1]};
  }
  int64_t vertex_valence(VertexId v) const {
    return vertex_hex_offsets_[v.value() + 1] - vertex_hex_offsets_[v.value()];
  }
  bool is_boundary_vertex(VertexId v) const { return vertex_boundary_[v.value()] != 0; }

  // --- boundary and problems
  const std::vector<QuadId>& boundary_quads() const { return boundary_quads_; }
  const std::vector<EdgeId>& boundary_edges() const { return boundary_edges_; }
  const std::vector<VertexId>& boundary_vertices() const { return boundary_vertices_; }
  /// Quads shared by more than two hexes, ascending.
  const std::vector<QuadId>& non_manifold_quads() const { return non_manifold_quads_; }
  /// Edges whose fan is not one disc (interior) or half-disc (boundary), ascending.
  const std::vector<EdgeId>& non_manifold_edges() const { return non_manifold_edges_; }
  bool is_manifold_edge(EdgeId e) const { return !(edge_flags_[e.value()] & kNonManifold); }

  /// Bytes held by this object.
  size_t memory_bytes() const;

 private:
  static constexpr uint8_t kBoundary = 1;
  static constexpr uint8_t kNonManifold = 2;

  // The build's passes and their scratch arrays (hex_topology.cpp): kept out of this header
  // so that changing how the topology is built does not touch its users.
  struct Builder;
  friend struct Builder;

  int64_t num_vertices_ = 0;
  LargeVector<int64_t> vertex_hex_offsets_;  // #vertices + 1
  LargeVector<int32_t> vertex_hexes_;        // 8 × #hexes, ascending per vertex
  LargeVector<int32_t> hex_edges_;           // #hexes × 12
  LargeVector<int32_t> hex_quads_;           // #hexes × 6
  LargeVector<int32_t> edge_vertices_;       // #edges × 2, smaller first
  LargeVector<int32_t> edge_valence_;        // #edges
  LargeVector<uint8_t> edge_flags_;          // #edges
  LargeVector<int64_t> edge_quad_offsets_;   // #edges + 1
  LargeVector<int32_t> edge_quads_;          // 4 × #quads, fan order
  LargeVector<int32_t> quad_hexes_;          // #quads × 2, -1 = none
  LargeVector<int8_t> quad_faces_;           // #quads × 2
  const int64_t* hex_vertices_ = nullptr;    // the mesh's #hexes × 8 (borrowed)
  LargeVector<uint8_t> vertex_boundary_;     // #vertices
  std::vector<QuadId> boundary_quads_;
  std::vector<EdgeId> boundary_edges_;
  std::vector<VertexId> boundary_vertices_;
  std::vector<QuadId> non_manifold_quads_;
  std::vector<EdgeId> non_manifold_edges_;
};

}  // namespace hxs
