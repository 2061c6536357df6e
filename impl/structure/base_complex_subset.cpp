// SPDX-License-Identifier: BSD-3-Clause
#include "structure/base_complex_subset.hpp"

#include <algorithm>

namespace hxs {
namespace {

template <class T>
size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace

size_t BaseComplexSubset::memory_bytes() const {
  return sizeof(*this) + bytes(middle_edges) + bytes(side_edges) + bytes(middle_patches) + bytes(side_patches) +
         bytes(components) + bytes(nodes) + bytes(tangled_components) + bytes(tangent_nodes) + bytes(tangent_edges) +
         bytes(tangent_patches);
}

SubsetScratch::SubsetScratch(const BaseComplex& bc)
    : node_mark_(static_cast<size_t>(bc.num_nodes()), 0),
      node_tangled_(node_mark_),
      node_count_stamp_(node_mark_),
      node_count_(node_mark_),
      edge_middle_(static_cast<size_t>(bc.num_edges()), 0),
      edge_side_(edge_middle_),
      edge_tangled_(edge_middle_),
      patch_middle_(static_cast<size_t>(bc.num_patches()), 0),
      patch_side_(patch_middle_),
      patch_tangled_(patch_middle_),
      comp_member_(static_cast<size_t>(bc.num_components()), 0),
      comp_axes_stamp_(comp_member_),
      comp_axes_(comp_member_) {}

void describe_subset(const BaseComplex& bc, bool is_sheet, const std::vector<std::pair<int32_t, int>>& members,
                     BaseComplexSubset& s, SubsetScratch& x) {
  const int32_t stamp = ++x.stamp_;
  for (const auto& [c, axis] : members) {
    if (x.comp_member_[c] != stamp) {
      x.comp_member_[c] = stamp;
      s.components.push_back(c);
    }
    if (x.comp_axes_stamp_[c] != stamp) {
      x.comp_axes_stamp_[c] = stamp;
      x.comp_axes_[c] = 0;
    }
    x.comp_axes_[c] |= 1 << axis;
  }
  for (int32_t c : s.components) {
    const int axes = x.comp_axes_[c];
    if ((axes & (axes - 1)) == 0) continue;  // one axis only
    s.tangled_components.push_back(c);
    for (int32_t n : bc.component_corners[c]) x.node_tangled_[n] = stamp;
    for (int32_t b : bc.component_edges[c]) x.edge_tangled_[b] = stamp;
    for (int32_t p : bc.component_sides[c]) x.patch_tangled_[p] = stamp;
  }
  // Middle parts.
  if (is_sheet) {
    for (int32_t b : s.middle_edges) x.edge_middle_[b] = stamp;
    for (const auto& [c, axis] : members)
      for (int d = 0; d < 6; ++d) {
        const int32_t p = bc.component_sides[c][d];
        if ((d >> 1) == axis || x.patch_middle_[p] == stamp) continue;
        x.patch_middle_[p] = stamp;
        s.middle_patches.push_back(p);
      }
  } else {
    for (int32_t p : s.middle_patches) {
      x.patch_middle_[p] = stamp;
      for (BaseEdgeId b : bc.patch_edge_list(PatchId(p))) {
        if (x.edge_middle_[b.value()] == stamp) continue;
        x.edge_middle_[b.value()] = stamp;
        s.middle_edges.push_back(static_cast<int32_t>(b.value()));
      }
    }
  }
  // Side parts and nodes.
  for (int32_t c : s.components) {
    for (int32_t p : bc.component_sides[c])
      if (x.patch_middle_[p] != stamp && x.patch_side_[p] != stamp) {
        x.patch_side_[p] = stamp;
        s.side_patches.push_back(p);
      }
    for (int32_t b : bc.component_edges[c])
      if (x.edge_middle_[b] != stamp && x.edge_side_[b] != stamp) {
        x.edge_side_[b] = stamp;
        s.side_edges.push_back(b);
      }
    for (int32_t n : bc.component_corners[c])
      if (x.node_mark_[n] != stamp) {
        x.node_mark_[n] = stamp;
        s.nodes.push_back(n);
      }
  }
  // Open or closed; degenerate neighbours.
  s.closed = true;
  if (is_sheet) {
    for (int32_t b : s.middle_edges) {
      if (bc.edge_boundary[b]) s.closed = false;
      for (ComponentId c : bc.edge_component_list(BaseEdgeId(b)))
        if (c.valid() && bc.is_degenerate(c)) s.touches_degenerate = true;
    }
  } else {
    for (int32_t p : s.middle_patches) {
      if (bc.is_boundary_patch(PatchId(p))) s.closed = false;
      for (ComponentId c : bc.components(PatchId(p)))
        if (c.valid() && bc.is_degenerate(c)) s.touches_degenerate = true;
    }
  }
  // Tangent at nodes.
  std::vector<int32_t> counted;
  auto count_node = [&](int32_t n) {
    if (n < 0) return;
    if (x.node_count_stamp_[n] != stamp) {
      x.node_count_stamp_[n] = stamp;
      x.node_count_[n] = 0;
      counted.push_back(n);
    }
    ++x.node_count_[n];
  };
  if (is_sheet) {
    for (int32_t b : s.middle_edges) {
      count_node(bc.edge_nodes[2 * b]);
      count_node(bc.edge_nodes[2 * b + 1]);
    }
  } else {
    for (int32_t p : s.middle_patches)
      for (int k = 0; k < 4; ++k) count_node(bc.patch_nodes[4 * p + k]);
  }
  for (int32_t n : counted)
    if (x.node_count_[n] > 1 && x.node_tangled_[n] != stamp) s.tangent_nodes.push_back(n);
  // Tangent at edges: member components around the edge in more than one run.
  auto member = [&](ComponentId c) { return c.valid() && x.comp_member_[c.value()] == stamp; };
  for (int32_t b : s.side_edges) {
    if (x.edge_tangled_[b] == stamp) continue;
    const auto around = bc.edge_component_list(BaseEdgeId(b));
    const size_t n = around.size();
    size_t runs = 0, members_around = 0;
    for (size_t i = 0; i < n; ++i) {
      if (!member(around[i])) continue;
      ++members_around;
      const bool previous = bc.edge_boundary[b] ? (i > 0 && member(around[i - 1])) : member(around[(i + n - 1) % n]);
      if (!previous) ++runs;
    }
    if (members_around == n && n > 0) runs = 1;
    if (runs > 1) s.tangent_edges.push_back(b);
  }
  // Tangent at patches: side patches with members on both sides.
  for (int32_t p : s.side_patches) {
    if (x.patch_tangled_[p] == stamp) continue;
    const auto cs = bc.components(PatchId(p));
    if (member(cs[0]) && member(cs[1])) s.tangent_patches.push_back(p);
  }
  for (auto* list : {&s.middle_edges, &s.side_edges, &s.middle_patches, &s.side_patches, &s.components, &s.nodes,
                     &s.tangled_components, &s.tangent_nodes, &s.tangent_edges, &s.tangent_patches})
    std::sort(list->begin(), list->end());
}

}  // namespace hxs
