// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "structure/structure.hpp"

namespace hxs {

/// How a misalignment candidate's two face sheets Fl, Fr become one zig-zag face sheet F'm
/// (dissertation §5.2.3.1). Removing the candidate shrinks each of its middle edges to one of
/// its two end nodes; which one decides each component's patch of F'm: the patch's 4 corners
/// are the survivors of the component's 4 middle edges, so all on Fl or all on Fr is an
/// original configuration (2), two adjacent ones on each side a diagonal one (4), three and one
/// a trigonal one (8); the remaining 2 of the 16 choices (alternating corners) are no face of
/// the component and are excluded. These are the 14 valid configurations.
struct ZigzagConfiguration {
  int32_t sheet = -1;
  std::vector<int32_t> survivor;  ///< per middle edge of the sheet (sheet.middle order): the node it shrinks onto
};

/// Chooses the configuration of every component of sheet `sheet` under the two constraints of
/// §5.2.3.1: 1) singular edges stay where they are: a middle edge with one end on the
/// singularity graph shrinks onto that end (onto the singular node when it is itself a piece of
/// a singular edge); 2) neighbouring patches of F'm share exactly one edge, which holds by
/// construction because neighbouring components share their middle edges, once no component
/// has an alternating choice. Constraints are propagated; where choices remain, the undecided
/// edge next to decided ones takes the side most of its neighbours took (an original
/// configuration wherever possible), ties and edges with no decided neighbour by a seeded
/// pseudo-random choice, each choice propagated again (and the other side tried when it
/// contradicts). std::nullopt when the constraints cannot be met. Deterministic in `seed`.
/// O(m²) in the number m of middle edges at worst.
std::optional<ZigzagConfiguration> choose_zigzag_configuration(const Structure& structure, int32_t sheet, uint64_t seed);

}  // namespace hxs
