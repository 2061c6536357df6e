// SPDX-License-Identifier: BSD-3-Clause
#include "structure/base_complex_chords.hpp"

#include "core/disjoint_sets.hpp"

namespace hxs {

BaseComplexChords extract_base_complex_chords(const BaseComplex& bc) {
  const int64_t np = bc.num_patches(), nc = bc.num_components();
  DisjointSets sets(static_cast<size_t>(np));
  for (int64_t c = 0; c < nc; ++c) {
    if (bc.component_degenerate[c]) continue;
    const auto& sides = bc.component_sides[c];
    for (int axis = 0; axis < 3; ++axis) sets.unite(sides[2 * axis], sides[2 * axis + 1]);
  }
  BaseComplexChords out;
  int32_t count = 0;
  out.patch_chord = sets.classes(&count);
  std::vector<std::vector<int32_t>> classes(static_cast<size_t>(count));
  for (int64_t p = 0; p < np; ++p) classes[out.patch_chord[p]].push_back(static_cast<int32_t>(p));
  std::vector<std::vector<std::pair<int32_t, int>>> members(static_cast<size_t>(count));
  for (int64_t c = 0; c < nc; ++c) {
    if (bc.component_degenerate[c]) continue;
    for (int axis = 0; axis < 3; ++axis)
      members[out.patch_chord[bc.component_sides[c][2 * axis]]].emplace_back(static_cast<int32_t>(c), axis);
  }
  SubsetScratch scratch(bc);
  out.chords.reserve(static_cast<size_t>(count));
  for (int32_t ch = 0; ch < count; ++ch) out.chords.push_back(make_subset(bc, false, std::move(classes[ch]), members[ch], scratch));
  return out;
}

}  // namespace hxs
