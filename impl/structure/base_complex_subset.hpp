// SPDX-License-Identifier: BSD-3-Clause
// A base-complex sheet or chord (dissertation §6.1) with its configuration. Stored compactly:
// its class (the parallel edges SEm of a sheet, the parallel patches CPm of a chord), its
// components with the axes along which they belong, and the configuration lists; the other
// parts (SPm/SEs/SPs/SV of a sheet, CEm/CEs/CPs/CV of a chord) come from subset_part().
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "structure/base_complex.hpp"

namespace hxs {

struct BaseComplexSubset {
  bool is_sheet = true;
  bool closed = false;  ///< sheet: no middle edge on the boundary; chord: no middle patch on it
  /// Some class element belongs to a degenerate component, which the class does not follow.
  bool touches_degenerate = false;
  std::vector<int32_t> middle;          ///< the class: SEm edges (sheet) or CPm patches (chord), ascending
  std::vector<int32_t> components;      ///< SC or CC, ascending, each once
  std::vector<uint8_t> component_axes;  ///< per component: bit a set if it belongs along axis a (i, j, k)
  /// Configuration (§6.1.2.1), ascending. Tangled: components in the class along more than
  /// one axis (in the sheet or chord twice). Tangent at node: nodes with more than one middle
  /// edge (sheet) or in more than one middle patch (chord); at edge: side edges around which
  /// the member components do not form one contiguous run; at patch: side patches whose two
  /// components are both members. Elements of tangled components are not listed as tangent.
  std::vector<int32_t> tangled_components, tangent_nodes, tangent_edges, tangent_patches;

  bool regular() const {
    return tangled_components.empty() && tangent_nodes.empty() && tangent_edges.empty() && tangent_patches.empty();
  }
  size_t memory_bytes() const;
};

/// The parts of a sheet or chord. For a sheet the middle edges are its class (SEm) and the
/// middle patches those beside them (SPm); for a chord the middle patches are its class (CPm)
/// and the middle edges theirs (CEm). Side parts are the components' other edges and patches.
enum class SubsetPart { Components, MiddleEdges, SideEdges, MiddlePatches, SidePatches, Nodes };

/// One part, ascending. O(k log k) in the size of the part.
std::vector<int32_t> subset_part(const BaseComplex& bc, const BaseComplexSubset& s, SubsetPart part);

/// Per-element marks reused by make_subset() across the sheets or chords of one base-complex,
/// so that building all of them is linear in their total size.
class SubsetScratch {
 public:
  explicit SubsetScratch(const BaseComplex& bc);

 private:
  friend BaseComplexSubset make_subset(const BaseComplex&, bool, std::vector<int32_t>,
                                       const std::vector<std::pair<int32_t, int>>&, SubsetScratch&);
  int32_t stamp_ = 0;
  std::vector<int32_t> node_tangled_, node_count_stamp_, node_count_;
  std::vector<int32_t> edge_middle_, edge_side_, edge_tangled_;
  std::vector<int32_t> patch_middle_, patch_side_, patch_tangled_;
  std::vector<int32_t> comp_member_;
};

/// Builds a sheet (`is_sheet`, middle = its edge class) or chord (middle = its patch class)
/// from its class and its member components with the axis (0, 1, 2) along which each belongs
/// (a component may appear with several axes); sets closed, touches_degenerate and the
/// configuration. Linear in the size of the sheet or chord.
BaseComplexSubset make_subset(const BaseComplex& bc, bool is_sheet, std::vector<int32_t> middle,
                              const std::vector<std::pair<int32_t, int>>& members, SubsetScratch& scratch);

}  // namespace hxs
