// SPDX-License-Identifier: BSD-3-Clause
#include "structure/base_complex.hpp"

#include "core/hex_reference.hpp"

namespace hxs {
namespace {

template <class T>
size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

int hex_block_corner_offset(uint16_t hex_frame, int corner) {
  int offset = 0;
  for (int a = 0; a < 3; ++a) {
    const int face = (hex_frame >> (3 * a)) & 7;  // the local face on the block's -a side
    if (hex_ref::kCornerUvw[corner][face >> 1] != (face & 1)) offset |= 1 << a;
  }
  return offset;
}

size_t BaseComplex::memory_bytes() const {
  size_t problem_bytes = 0;
  for (const std::string& p : problems) problem_bytes += sizeof(std::string) + p.capacity();
  return sizeof(*this) + bytes(node_vertex) + bytes(node_singular) + bytes(edge_nodes) + bytes(edge_chain_offsets) +
         bytes(edge_chain_vertices) + bytes(edge_chain_edges) + bytes(edge_singular) + bytes(edge_boundary) +
         bytes(edge_patch_offsets) + bytes(edge_patches) + bytes(edge_component_offsets) + bytes(edge_components) +
         bytes(patch_quad_offsets) + bytes(patch_quads) + bytes(patch_edge_offsets) + bytes(patch_edges) +
         bytes(patch_nodes) + bytes(patch_components) + bytes(patch_degenerate) + bytes(hex_component) +
         bytes(hex_ijk) + bytes(hex_frame) + bytes(component_hex_offsets) + bytes(component_hexes) + bytes(component_patch_offsets) +
         bytes(component_patches) + bytes(component_dims) + bytes(component_corners) + bytes(component_edges) +
         bytes(component_sides) + bytes(component_degenerate) + problem_bytes;
}

void BaseComplex::shrink_to_fit() {
  auto shrink = [](auto&... v) { (v.shrink_to_fit(), ...); };
  shrink(node_vertex, node_singular, edge_nodes, edge_chain_offsets, edge_chain_vertices, edge_chain_edges, edge_singular,
         edge_boundary, edge_patch_offsets, edge_patches, edge_component_offsets, edge_components, patch_quad_offsets,
         patch_quads, patch_edge_offsets, patch_edges, patch_nodes, patch_components, patch_degenerate, hex_component,
         hex_ijk, hex_frame, component_hex_offsets, component_hexes, component_patch_offsets, component_patches, component_dims,
         component_corners, component_edges, component_sides, component_degenerate, problems);
}

}  // namespace hxs
