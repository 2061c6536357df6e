// SPDX-License-Identifier: BSD-3-Clause
// The last pass over a swept mesh's boundary: input-surface points that the hex boundary
// misses by more than a tolerance pull their nearest boundary vertex out onto them. A bump
// narrower than a cell (the bunny's tail, the tips of its front paws) falls between the grid
// points of the layer slices and between the quads' chords; the smoothing and the optimiser
// keep boundary vertices near where the sweep put them, so nothing else brings one there.
// Moves are shortened (down to 1/8) until the vertex's hexes keep a minimum corner scaled
// Jacobian of at least min(their old minimum, `quality_floor`); the interior then relaxes by
// the quality-guarded Laplacian smoothing and the next round may move further. The round whose
// farthest miss is smallest is kept.
#pragma once
#include <cstdint>
#include <vector>

#include "core/triangle_surface.hpp"
#include "generate/smooth_swept_mesh.hpp"
#include "generate/surface_tree.hpp"

namespace hxs {

struct CoverResult {
  int64_t moved = 0;       ///< boundary vertex moves made, all rounds
  double before = 0;       ///< largest input-vertex distance to the hex boundary, before
  double after = 0;        ///< and after (absolute lengths): the best round's, which is kept
};

/// coordinates (#vertices × 3) updated; hexes #hexes × 8; kinds per vertex (Fixed vertices
/// stay). `tree` is over `surface`. Deterministic.
CoverResult cover_surface(std::vector<double>& coordinates, const std::vector<int64_t>& hexes,
                          const std::vector<SmoothKind>& kinds, const TriangleSurface& surface, const SurfaceTree& tree,
                          double tolerance, double quality_floor, int rounds);

}  // namespace hxs
