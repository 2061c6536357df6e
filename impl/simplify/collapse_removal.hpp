// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>

#include "simplify/mesh_state.hpp"
#include "structure/structure.hpp"

namespace hxs {

struct CollapseOutcome {
  bool applied = false;
  std::string reason;  ///< why the removal cannot be applied (when !applied)
  MeshState state;     ///< the collapsed mesh (when applied)
};

/// Collapses one base-complex sheet or chord of `state` (dissertation §6.2.2) at the mesh level.
/// Sheet: every member component is squeezed along its sheet axis — each lattice line across
/// the sheet becomes one vertex and the sheet's hexes disappear, so its two side surfaces
/// merge. Chord: every member component's square cross-section collapses along one diagonal —
/// the two sides meeting at each kept corner are zipped together and the chord's hexes
/// disappear. Where the merged vertices go: onto the highest-ranked constraint among them
/// (a corner, else their feature curve, else the surface), so boundary patches stay on the
/// boundary and features survive; interior ones to the middle. Refused (applied = false, with
/// the reason) when the sheet or chord is tangled or sits in a degenerate component, a chord's
/// cross-section is not square or its diagonal cannot be chosen consistently, a remaining hex
/// would lose a vertex, or — with `strict_features` — two feature corners or two feature curves
/// would merge (otherwise a merged corner stays at the first corner's position).
/// Topological checks of the result are removal_checks'. Linear in the removed components
/// plus the mesh.
CollapseOutcome collapse_removal(const MeshState& state, const Structure& structure, const Removal& removal,
                                 bool strict_features = true);

}  // namespace hxs
