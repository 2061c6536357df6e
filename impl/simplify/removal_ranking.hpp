// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// Geometry of a base-complex that the ranking reads, measured once per state: lengths of the
/// base-complex edges and areas of the patches relative to the mesh's bounding-box diagonal,
/// and each boundary edge's volume angle φ (the sum of the hexes' dihedral angles around its
/// middle mesh edge; 2π for interior edges).
struct RankingGeometry {
  std::vector<double> edge_length;  ///< / diagonal
  std::vector<double> patch_area;   ///< / diagonal²
  std::vector<double> edge_angle;
};
RankingGeometry ranking_geometry(const HexMesh& mesh, const Structure& structure);

struct RankingWeights {
  double sheet_alpha = 0.9, sheet_beta = 0.1;  ///< Eq. 6.1 for sheets
  double chord_alpha = 0.2, chord_beta = 0.8;  ///< and for chords
  double gamma = 2.0;                          ///< Eq. 6.2–6.3
  double eta = 2.0;                            ///< Eq. 6.5, the boundary penalty's exponent
};

/// w = α·e^{w_g} + β·e^{w_v} (Eq. 6.1) of removing sheet `sheet`; lower is removed first.
/// w_g = Σ over its components of L^γ·A (Eq. 6.2: L the longest of the component's edges along
/// the sheet axis, A the largest patch beside them). w_v (Eq. 6.5–6.8) predicts, before any
/// removal, the valence of every base-complex edge the collapse makes by merging edges across
/// the sheet (Eq. 6.4: the union of their components minus the removed ones) and sums, per
/// merged group, how much farther from ideal the new edge is than each old one — ideal 4 inside,
/// 2φ/π at the boundary (there the relative error |1 − 2φ/(π·l)|, raised to η). The
/// dissertation prints the switch σ with its cases the other way round, which would reward
/// improvements in a term it calls a penalty; we follow the text's intent. Linear in the sheet.
double rank_sheet(const Structure& structure, const RankingGeometry& geometry, int32_t sheet, const RankingWeights& weights = {});

/// The same for chord `chord` collapsing along `diagonal` (see chord_diagonals): w_g by Eq. 6.3
/// (D the longest diagonal of the component's middle patches, A its largest side patch), w_v over
/// the edges the diagonal collapse merges (the long edges at the two merged corners, the two
/// pairs of cross-section edges at each end) and the long edges at the kept corners, which only
/// lose components. +∞ when the diagonal cannot be followed through the chord.
double rank_chord(const Structure& structure, const RankingGeometry& geometry, int32_t chord, int diagonal,
                  const RankingWeights& weights = {});

}  // namespace hxs
