// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "structure/structure.hpp"

namespace hxs {

/// A component sheet (a base-complex sheet: its components, between its two face sheets Fl
/// and Fr) whose removal would align the singular edges of Fl with those of Fr.
struct MisalignmentCandidate {
  int32_t sheet = -1;        ///< index into structure.sheets.sheets
  int64_t face_quads = 0;    ///< A_m: quads of one face sheet (Σ over its components of the side's quads)
  int64_t thickness = 0;     ///< T_m: mesh edges along one of its middle (volume-part) edges
  int64_t components = 0;    ///< components of the sheet (each removed by the correction)
  bool entangled = false;    ///< not a regular sheet: tangled or tangent to itself
};

/// Per base-complex node: whether it lies on the singularity graph (a singular node, or a
/// node on a singular edge).
std::vector<uint8_t> nodes_on_singularity_graph(const Structure& structure);

/// The misalignment candidates of a structure (dissertation §5.1.2), by ascending sheet: every
/// base-complex sheet whose components are all topological cubes and for every edge of whose
/// volume part (its middle edges SEm) 1) a regular edge does not have both end nodes on the
/// singularity graph (merging them would join two singularities), 2) a singular edge is only
/// a part of its singular edge (the singular edge keeps at least one base-complex edge outside
/// the sheet). Entangled sheets (tangled or tangent to themselves) are candidates too, marked
/// so. Linear in the size of the base-complex.
std::vector<MisalignmentCandidate> find_misalignment_candidates(const Structure& structure);

}  // namespace hxs
