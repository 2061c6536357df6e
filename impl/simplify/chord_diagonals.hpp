// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <vector>

#include "structure/structure.hpp"

namespace hxs {

/// Block corner of a chord member with axis `axis`: end 0/1 along the axis, (x, y) in {0,1}²
/// across it (x along axis+1, y along axis+2), as a hex_reference corner index.
int chord_corner(int axis, int end, int x, int y);

/// The diagonal each member of chord `chord` collapses along when its first member collapses
/// along `diagonal` (0: corners (1,0) and (0,1) of the cross-section meet, 1: (0,0) and (1,1)),
/// followed through the shared middle patches by their corner nodes. Per member, in the order
/// of the chord's components; empty with *reason set when the chord is tangled, crosses a
/// component twice, or its diagonal cannot be followed consistently (a twisted closed chord).
std::vector<int> chord_diagonals(const BaseComplex& bc, const BaseComplexSubset& chord, int diagonal, std::string* reason);

/// Block edge of component c along `axis` on side sb of axis+1 and side sc of axis+2 (see
/// hex_ref::edge_along), and block side `end` (0: −axis, 1: +axis) of c.
int32_t block_edge(const BaseComplex& bc, int32_t c, int axis, int sb, int sc);
int32_t block_side(const BaseComplex& bc, int32_t c, int axis, int end);

/// The axis along which each member of a sheet or chord belongs, or -1 when it belongs along
/// several (tangled).
int member_axis(const BaseComplexSubset& subset, size_t member);

}  // namespace hxs
