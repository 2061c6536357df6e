// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "structure/base_complex.hpp"
#include "structure/base_complex_subset.hpp"

namespace hxs {

struct BaseComplexChords {
  std::vector<BaseComplexSubset> chords;
  std::vector<int32_t> patch_chord;  ///< per patch: the chord whose CPm holds it
};

/// Base-complex chords (dissertation §6.1.2): the classes of patches under "opposite in a
/// component" (the two block sides of one axis of a non-degenerate component), numbered by
/// their smallest patch; each chord's components are those having a class patch as a side.
/// Each patch is in exactly one chord's CPm (a patch of degenerate components only is a chord
/// of its own). Linear in the size of the base-complex.
BaseComplexChords extract_base_complex_chords(const BaseComplex& bc);

}  // namespace hxs
