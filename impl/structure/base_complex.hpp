// SPDX-License-Identifier: BSD-3-Clause
// The base-complex B = (BV, BE, BF, BC) of a hex mesh (dissertation §2.2, Algorithm 1): nodes,
// edges (chains of mesh edges between nodes), patches (quad sets bounded by base-complex edges)
// and components (hexes flood-filled between patches). Every component that is a structured
// block carries its block dimensions, the (i,j,k) position of each of its hexes, and its 8
// corner nodes, 12 edges and 6 patches in hex_reference order; a component that is not a
// topological cube is marked degenerate with the reason. Data is plain and 32-bit; accessors
// hand out typed ids. Built by extract_base_complex().
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/id_span.hpp"
#include "core/ids.hpp"
#include "structure/structure_ids.hpp"

namespace hxs {

/// (i,j,k) packed 21 bits each, so a block may be up to 2^21 hexes along each axis.
inline constexpr int kIjkBits = 21;
inline constexpr uint64_t kIjkMask = (uint64_t(1) << kIjkBits) - 1;
inline uint64_t pack_ijk(int64_t i, int64_t j, int64_t k) {
  return static_cast<uint64_t>(i) | (static_cast<uint64_t>(j) << kIjkBits) | (static_cast<uint64_t>(k) << (2 * kIjkBits));
}
inline std::array<int32_t, 3> unpack_ijk(uint64_t p) {
  return {static_cast<int32_t>(p & kIjkMask), static_cast<int32_t>((p >> kIjkBits) & kIjkMask),
          static_cast<int32_t>((p >> (2 * kIjkBits)) & kIjkMask)};
}

/// Which block corner of its hex local corner `corner` is: bit a is 1 when the corner lies on
/// the hex's +a side in block axis a (so the vertex sits at lattice (i + bit0, j + bit1, k + bit2)).
int hex_block_corner_offset(uint16_t hex_frame, int corner);

struct BaseComplex {
  // --- nodes (BV)
  std::vector<int32_t> node_vertex;     ///< mesh vertex of each node
  std::vector<int32_t> node_singular;   ///< singular node id, or -1 (a regular node)

  // --- edges (BE): chains of mesh edges; the chain of edge b has k+1 vertices, k mesh edges
  std::vector<int32_t> edge_nodes;           ///< 2 per edge: node at chain front, at chain back
  std::vector<int64_t> edge_chain_offsets;   ///< #edges + 1, into edge_chain_vertices
  std::vector<int32_t> edge_chain_vertices;  ///< k+1 per edge
  std::vector<int32_t> edge_chain_edges;     ///< k per edge; edge b starts at edge_chain_offsets[b] - b
  std::vector<int32_t> edge_singular;        ///< singular edge it lies on, or -1 (regular)
  std::vector<uint8_t> edge_boundary;        ///< lies on the boundary surface
  /// Around each edge, in the order of its first mesh edge's fan: the patches met, and the
  /// components between consecutive patches (interior edge: as many components as patches,
  /// cyclic; boundary edge: one fewer, from one boundary patch to the other).
  std::vector<int64_t> edge_patch_offsets;
  std::vector<int32_t> edge_patches;
  std::vector<int64_t> edge_component_offsets;
  std::vector<int32_t> edge_components;

  // --- patches (BF)
  std::vector<int64_t> patch_quad_offsets;  ///< #patches + 1
  std::vector<int32_t> patch_quads;
  std::vector<int64_t> patch_edge_offsets;  ///< #patches + 1
  /// Bounding edges; for a proper patch 4, in cyclic order (edge k joins patch_nodes k, k+1).
  std::vector<int32_t> patch_edges;
  std::vector<int32_t> patch_nodes;       ///< 4 per patch (-1 when the patch is degenerate)
  std::vector<int32_t> patch_components;  ///< 2 per patch; the second -1 for a boundary patch
  std::vector<uint8_t> patch_degenerate;  ///< not bounded by a cycle of 4 distinct edges and nodes

  // --- components (BC)
  std::vector<int32_t> hex_component;  ///< #hexes
  std::vector<uint64_t> hex_ijk;       ///< #hexes, pack_ijk(i, j, k) inside its block (0 if degenerate)
  /// #hexes: each hex's orientation in its block, the local faces (hex_reference numbering)
  /// facing the block's -i, -j and -k sides, 3 bits each (face(-i) | face(-j) << 3 | face(-k)
  /// << 6); 0 for hexes of degenerate components. See hex_block_corner_offset().
  std::vector<uint16_t> hex_frame;
  std::vector<int64_t> component_hex_offsets;  ///< #components + 1
  std::vector<int32_t> component_hexes;        ///< hexes of each component, ascending
  std::vector<int64_t> component_patch_offsets;  ///< #components + 1
  std::vector<int32_t> component_patches;        ///< distinct patches touching each component
  /// Per component, valid unless degenerate: block dimensions (ni, nj, nk); the corner nodes
  /// in hex_reference corner order (corner (u,v,w) sits at block corner (u·ni, v·nj, w·nk));
  /// the 12 edges in hex_reference edge order; the 6 sides in hex_reference face order
  /// (-i, +i, -j, +j, -k, +k).
  std::vector<std::array<int32_t, 3>> component_dims;
  std::vector<std::array<int32_t, 8>> component_corners;
  std::vector<std::array<int32_t, 12>> component_edges;
  std::vector<std::array<int32_t, 6>> component_sides;
  std::vector<uint8_t> component_degenerate;
  /// One line per degenerate component or patch ("component 7: side -i has 2 patches").
  std::vector<std::string> problems;

  int64_t num_nodes() const { return static_cast<int64_t>(node_vertex.size()); }
  int64_t num_edges() const { return static_cast<int64_t>(edge_singular.size()); }
  int64_t num_patches() const { return static_cast<int64_t>(patch_degenerate.size()); }
  int64_t num_components() const { return static_cast<int64_t>(component_degenerate.size()); }

  VertexId vertex(BaseNodeId n) const { return VertexId(node_vertex[static_cast<size_t>(n.value())]); }
  std::array<BaseNodeId, 2> nodes(BaseEdgeId b) const {
    return {BaseNodeId(edge_nodes[2 * b.value()]), BaseNodeId(edge_nodes[2 * b.value() + 1])};
  }
  IdSpan<VertexId> edge_vertices(BaseEdgeId b) const {
    const int32_t* p = edge_chain_vertices.data();
    return {p + edge_chain_offsets[b.value()], p + edge_chain_offsets[b.value() + 1]};
  }
  IdSpan<EdgeId> edge_mesh_edges(BaseEdgeId b) const {
    const int32_t* p = edge_chain_edges.data();
    return {p + (edge_chain_offsets[b.value()] - b.value()), p + (edge_chain_offsets[b.value() + 1] - b.value() - 1)};
  }
  IdSpan<PatchId> edge_patch_list(BaseEdgeId b) const {
    const int32_t* p = edge_patches.data();
    return {p + edge_patch_offsets[b.value()], p + edge_patch_offsets[b.value() + 1]};
  }
  IdSpan<ComponentId> edge_component_list(BaseEdgeId b) const {
    const int32_t* p = edge_components.data();
    return {p + edge_component_offsets[b.value()], p + edge_component_offsets[b.value() + 1]};
  }
  IdSpan<QuadId> patch_quad_list(PatchId p) const {
    const int32_t* q = patch_quads.data();
    return {q + patch_quad_offsets[p.value()], q + patch_quad_offsets[p.value() + 1]};
  }
  IdSpan<BaseEdgeId> patch_edge_list(PatchId p) const {
    const int32_t* e = patch_edges.data();
    return {e + patch_edge_offsets[p.value()], e + patch_edge_offsets[p.value() + 1]};
  }
  std::array<ComponentId, 2> components(PatchId p) const {
    return {ComponentId(patch_components[2 * p.value()]), ComponentId(patch_components[2 * p.value() + 1])};
  }
  bool is_boundary_patch(PatchId p) const { return patch_components[2 * p.value() + 1] < 0; }
  ComponentId component(HexId h) const { return ComponentId(hex_component[static_cast<size_t>(h.value())]); }
  std::array<int32_t, 3> ijk(HexId h) const { return unpack_ijk(hex_ijk[static_cast<size_t>(h.value())]); }
  IdSpan<HexId> component_hex_list(ComponentId c) const {
    const int32_t* h = component_hexes.data();
    return {h + component_hex_offsets[c.value()], h + component_hex_offsets[c.value() + 1]};
  }
  IdSpan<PatchId> component_patch_list(ComponentId c) const {
    const int32_t* p = component_patches.data();
    return {p + component_patch_offsets[c.value()], p + component_patch_offsets[c.value() + 1]};
  }
  bool is_degenerate(ComponentId c) const { return component_degenerate[static_cast<size_t>(c.value())] != 0; }

  size_t memory_bytes() const;
  /// Releases the spare capacity left by building (the result is then as small as its data).
  void shrink_to_fit();
};

}  // namespace hxs
