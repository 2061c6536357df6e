// SPDX-License-Identifier: BSD-3-Clause
#include "structure/base_complex_subset.hpp"

#include <algorithm>

namespace hxs {
namespace {

template <class T>
size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

void sort_unique(std::vector<int32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Everything of `from` not in `minus` (both ascending).
std::vector<int32_t> difference(const std::vector<int32_t>& from, const std::vector<int32_t>& minus) {
  std::vector<int32_t> out;
  std::set_difference(from.begin(), from.end(), minus.begin(), minus.end(), std::back_inserter(out));
  return out;
}

}  // namespace

size_t BaseComplexSubset::memory_bytes() const {
  return sizeof(*this) + bytes(middle) + bytes(components) + bytes(component_axes) + bytes(tangled_components) +
         bytes(tangent_nodes) + bytes(tangent_edges) + bytes(tangent_patches);
}

std::vector<int32_t> subset_part(const BaseComplex& bc, const BaseComplexSubset& s, SubsetPart part) {
  std::vector<int32_t> out;
  switch (part) {
    case SubsetPart::Components: return s.components;
    case SubsetPart::MiddleEdges:
      if (s.is_sheet) return s.middle;
      for (int32_t p : s.middle)
        for (BaseEdgeId b : bc.patch_edge_list(PatchId(p))) out.push_back(static_cast<int32_t>(b.value()));
      break;
    case SubsetPart::MiddlePatches:
      if (!s.is_sheet) return s.middle;
      // A component along axis a has the 4 sides parallel to a beside its class edges.
      for (size_t i = 0; i < s.components.size(); ++i)
        for (int d = 0; d < 6; ++d)
          if (s.component_axes[i] & ~(1 << (d >> 1)) & 7) out.push_back(bc.component_sides[s.components[i]][d]);
      break;
    case SubsetPart::SideEdges: {
      for (int32_t c : s.components) out.insert(out.end(), bc.component_edges[c].begin(), bc.component_edges[c].end());
      sort_unique(out);
      return difference(out, subset_part(bc, s, SubsetPart::MiddleEdges));
    }
    case SubsetPart::SidePatches: {
      for (int32_t c : s.components) out.insert(out.end(), bc.component_sides[c].begin(), bc.component_sides[c].end());
      sort_unique(out);
      return difference(out, subset_part(bc, s, SubsetPart::MiddlePatches));
    }
    case SubsetPart::Nodes:
      for (int32_t c : s.components) out.insert(out.end(), bc.component_corners[c].begin(), bc.component_corners[c].end());
      break;
  }
  sort_unique(out);
  return out;
}

SubsetScratch::SubsetScratch(const BaseComplex& bc)
    : node_tangled_(static_cast<size_t>(bc.num_nodes()), 0),
      node_count_stamp_(node_tangled_),
      node_count_(node_tangled_),
      edge_middle_(static_cast<size_t>(bc.num_edges()), 0),
      edge_side_(edge_middle_),
      edge_tangled_(edge_middle_),
      patch_middle_(static_cast<size_t>(bc.num_patches()), 0),
      patch_side_(patch_middle_),
      patch_tangled_(patch_middle_),
      comp_member_(static_cast<size_t>(bc.num_components()), 0) {}

BaseComplexSubset make_subset(const BaseComplex& bc, bool is_sheet, std::vector<int32_t> middle,
                              const std::vector<std::pair<int32_t, int>>& members, SubsetScratch& x) {
  BaseComplexSubset s;
  s.is_sheet = is_sheet;
  s.middle = std::move(middle);
  if (!std::is_sorted(s.middle.begin(), s.middle.end())) std::sort(s.middle.begin(), s.middle.end());
  const int32_t stamp = ++x.stamp_;
  // The builders list members by component, so sorting is rarely needed.
  std::vector<std::pair<int32_t, int>> sorted_copy;
  const std::vector<std::pair<int32_t, int>>* sorted_members = &members;
  if (!std::is_sorted(members.begin(), members.end())) {
    sorted_copy = members;
    std::sort(sorted_copy.begin(), sorted_copy.end());
    sorted_members = &sorted_copy;
  }
  for (const auto& [c, axis] : *sorted_members) {
    if (s.components.empty() || s.components.back() != c) {
      s.components.push_back(c);
      s.component_axes.push_back(0);
      x.comp_member_[c] = stamp;
    }
    s.component_axes.back() = static_cast<uint8_t>(s.component_axes.back() | (1 << axis));
  }
  for (size_t i = 0; i < s.components.size(); ++i) {
    const int axes = s.component_axes[i];
    if ((axes & (axes - 1)) == 0) continue;  // one axis only
    const int32_t c = s.components[i];
    s.tangled_components.push_back(c);
    for (int32_t n : bc.component_corners[c]) x.node_tangled_[n] = stamp;
    for (int32_t b : bc.component_edges[c]) x.edge_tangled_[b] = stamp;
    for (int32_t p : bc.component_sides[c]) x.patch_tangled_[p] = stamp;
  }
  auto member = [&](ComponentId c) { return c.valid() && x.comp_member_[c.value()] == stamp; };
  // Middle parts (marks only), open or closed, degenerate neighbours.
  s.closed = true;
  if (is_sheet) {
    for (int32_t b : s.middle) {
      x.edge_middle_[b] = stamp;
      if (bc.edge_boundary[b]) s.closed = false;
      for (ComponentId c : bc.edge_component_list(BaseEdgeId(b)))
        if (c.valid() && bc.is_degenerate(c)) s.touches_degenerate = true;
    }
    for (size_t i = 0; i < s.components.size(); ++i)
      for (int d = 0; d < 6; ++d)
        if (s.component_axes[i] & ~(1 << (d >> 1)) & 7) x.patch_middle_[bc.component_sides[s.components[i]][d]] = stamp;
  } else {
    for (int32_t p : s.middle) {
      x.patch_middle_[p] = stamp;
      if (bc.is_boundary_patch(PatchId(p))) s.closed = false;
      for (ComponentId c : bc.components(PatchId(p)))
        if (c.valid() && bc.is_degenerate(c)) s.touches_degenerate = true;
      for (BaseEdgeId b : bc.patch_edge_list(PatchId(p))) x.edge_middle_[b.value()] = stamp;
    }
  }
  // Tangent at nodes: a node at more than one middle edge's end (sheet) or in more than one
  // middle patch (chord).
  auto count_node = [&](int32_t n) {
    if (n < 0) return;
    if (x.node_count_stamp_[n] != stamp) {
      x.node_count_stamp_[n] = stamp;
      x.node_count_[n] = 0;
    }
    if (++x.node_count_[n] == 2 && x.node_tangled_[n] != stamp) s.tangent_nodes.push_back(n);
  };
  for (int32_t m : s.middle) {
    if (is_sheet) {
      count_node(bc.edge_nodes[2 * m]);
      count_node(bc.edge_nodes[2 * m + 1]);
    } else {
      for (int k = 0; k < 4; ++k) count_node(bc.patch_nodes[4 * m + k]);
    }
  }
  // Tangent at edges (member components around a side edge in more than one run) and at
  // patches (side patches with members on both sides).
  for (int32_t c : s.components) {
    for (int32_t b : bc.component_edges[c]) {
      if (x.edge_middle_[b] == stamp || x.edge_side_[b] == stamp) continue;
      x.edge_side_[b] = stamp;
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
    for (int32_t p : bc.component_sides[c]) {
      if (x.patch_middle_[p] == stamp || x.patch_side_[p] == stamp) continue;
      x.patch_side_[p] = stamp;
      if (x.patch_tangled_[p] == stamp) continue;
      const auto cs = bc.components(PatchId(p));
      if (member(cs[0]) && member(cs[1])) s.tangent_patches.push_back(p);
    }
  }
  for (auto* list : {&s.tangent_nodes, &s.tangent_edges, &s.tangent_patches}) std::sort(list->begin(), list->end());
  for (auto* list : {&s.components, &s.tangled_components, &s.tangent_nodes, &s.tangent_edges, &s.tangent_patches})
    list->shrink_to_fit();
  s.component_axes.shrink_to_fit();
  return s;
}

}  // namespace hxs
