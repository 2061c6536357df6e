// SPDX-License-Identifier: BSD-3-Clause
// A base-complex sheet or chord (dissertation §6.1) with its parts and configuration. For a
// sheet the middle elements are its class of parallel edges (SEm) and the patches beside them
// (SPm); for a chord its class of parallel patches (CPm) and their edges (CEm). Side elements
// are the other edges/patches of its components (SEs/SPs, CEs/CPs). All lists are ascending.
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "structure/base_complex.hpp"

namespace hxs {

struct BaseComplexSubset {
  bool closed = false;  ///< sheet: no middle edge on the boundary; chord: no middle patch on it
  /// Some middle element belongs to a degenerate component, which the class does not follow.
  bool touches_degenerate = false;
  std::vector<int32_t> middle_edges, side_edges;      ///< SEm/SEs, or CEm/CEs
  std::vector<int32_t> middle_patches, side_patches;  ///< SPm/SPs, or CPm/CPs
  std::vector<int32_t> components;                    ///< SC or CC, each once
  std::vector<int32_t> nodes;                         ///< SV or CV
  /// Configuration (§6.1.2.1). Tangled: components in the class along more than one axis (in
  /// the sheet or chord twice). Tangent at node: nodes with more than one middle edge (sheet)
  /// or in more than one middle patch (chord); at edge: side edges around which the member
  /// components do not form one contiguous run; at patch: side patches whose two components
  /// are both members. Tangent elements of tangled components are not listed.
  std::vector<int32_t> tangled_components, tangent_nodes, tangent_edges, tangent_patches;

  bool regular() const {
    return tangled_components.empty() && tangent_nodes.empty() && tangent_edges.empty() && tangent_patches.empty();
  }
  size_t memory_bytes() const;
};

/// Reusable per-element marks for describe_subset().
class SubsetScratch {
 public:
  explicit SubsetScratch(const BaseComplex& bc);

 private:
  friend void describe_subset(const BaseComplex&, bool, const std::vector<std::pair<int32_t, int>>&,
                              BaseComplexSubset&, SubsetScratch&);
  int32_t stamp_ = 0;
  std::vector<int32_t> node_mark_, node_tangled_, node_count_stamp_, node_count_;
  std::vector<int32_t> edge_middle_, edge_side_, edge_tangled_;
  std::vector<int32_t> patch_middle_, patch_side_, patch_tangled_;
  std::vector<int32_t> comp_member_, comp_axes_stamp_, comp_axes_;
};

/// Completes a sheet (`is_sheet`, s.middle_edges set) or chord (s.middle_patches set) from its
/// member components and the axis (0, 1, 2 = i, j, k) along which each belongs; a component
/// may appear with several axes. Linear in the members' size.
void describe_subset(const BaseComplex& bc, bool is_sheet, const std::vector<std::pair<int32_t, int>>& members,
                     BaseComplexSubset& s, SubsetScratch& scratch);

}  // namespace hxs
