// SPDX-License-Identifier: BSD-3-Clause
#include "structure/base_complex_sheets.hpp"

#include "core/hex_reference.hpp"
#include "core/disjoint_sets.hpp"

namespace hxs {
namespace {
constexpr int kEdgeAlong[3] = {0, 1, 8};  // a reference edge along u, v, w
}  // namespace

BaseComplexSheets extract_base_complex_sheets(const BaseComplex& bc) {
  const int64_t nb = bc.num_edges(), nc = bc.num_components();
  DisjointSets sets(static_cast<size_t>(nb));
  for (int64_t c = 0; c < nc; ++c) {
    if (bc.component_degenerate[c]) continue;
    const auto& edges = bc.component_edges[c];
    for (int axis = 0; axis < 3; ++axis) {
      const auto parallel = hex_ref::parallel_edges(kEdgeAlong[axis]);
      for (int k = 1; k < 4; ++k) sets.unite(edges[parallel[0]], edges[parallel[k]]);
    }
  }
  BaseComplexSheets out;
  int32_t count = 0;
  out.edge_sheet = sets.classes(&count);
  std::vector<std::vector<int32_t>> classes(static_cast<size_t>(count));
  for (int64_t b = 0; b < nb; ++b) classes[out.edge_sheet[b]].push_back(static_cast<int32_t>(b));
  std::vector<std::vector<std::pair<int32_t, int>>> members(static_cast<size_t>(count));
  for (int64_t c = 0; c < nc; ++c) {
    if (bc.component_degenerate[c]) continue;
    for (int axis = 0; axis < 3; ++axis) {
      members[out.edge_sheet[bc.component_edges[c][kEdgeAlong[axis]]]].emplace_back(static_cast<int32_t>(c), axis);
    }
  }
  SubsetScratch scratch(bc);
  out.sheets.reserve(static_cast<size_t>(count));
  for (int32_t s = 0; s < count; ++s) out.sheets.push_back(make_subset(bc, true, std::move(classes[s]), members[s], scratch));
  return out;
}

}  // namespace hxs
