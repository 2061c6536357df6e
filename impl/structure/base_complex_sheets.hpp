// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "structure/base_complex.hpp"
#include "structure/base_complex_subset.hpp"

namespace hxs {

struct BaseComplexSheets {
  std::vector<BaseComplexSubset> sheets;
  std::vector<int32_t> edge_sheet;  ///< per base-complex edge: the sheet whose SEm holds it
};

/// Base-complex sheets (dissertation §6.1.1): the classes of base-complex edges under "parallel
/// in a component" (the 4 block edges of one axis of a non-degenerate component), numbered by
/// their smallest edge; each sheet's components are those having a class edge as an edge. Each
/// edge is in exactly one sheet's SEm (an edge of degenerate components only is a sheet of its
/// own). Linear in the size of the base-complex.
BaseComplexSheets extract_base_complex_sheets(const BaseComplex& bc);

}  // namespace hxs
