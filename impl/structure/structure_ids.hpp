// SPDX-License-Identifier: BSD-3-Clause
// Typed ids of the singularity graph, the base-complex and its sheets and chords, so that a
// patch id cannot be passed where a base-complex edge id is expected. ComponentId lives in
// core/ids.hpp (other modules use it too).
#pragma once
#include "core/ids.hpp"

namespace hxs {

struct SingularEdgeTag {};
struct SingularNodeTag {};
struct BaseNodeTag {};
struct BaseEdgeTag {};
struct PatchTag {};
struct SheetTag {};
struct ChordTag {};

using SingularEdgeId = StrongId<SingularEdgeTag>;  ///< a maximal chain of irregular edges
using SingularNodeId = StrongId<SingularNodeTag>;  ///< an end point of open singular edges
using BaseNodeId = StrongId<BaseNodeTag>;          ///< a base-complex node (BV)
using BaseEdgeId = StrongId<BaseEdgeTag>;          ///< a base-complex edge (BE)
using PatchId = StrongId<PatchTag>;                ///< a base-complex patch (BF)
using SheetId = StrongId<SheetTag>;                ///< a base-complex sheet
using ChordId = StrongId<ChordTag>;                ///< a base-complex chord

}  // namespace hxs
