// SPDX-License-Identifier: BSD-3-Clause
// The hexes of a (branching) sweep (§4.3-4.4): in every tube the five-patch grid of its counts
// is laid on each layer slice through the slice's mean-value square map, the inner quad from the
// slice's distance field (§4.2.3), and consecutive layers are joined into hexes. At a junction
// (Fig. 4.6) the parts' grids map onto the whole's junction layer: their inner quads and three
// side patches onto the matching halves of the whole's, the side patches facing each other onto
// the two sides of the saddle patch, a wall of nV × nR quads standing on the whole's grid line
// that splits it and reaching up to the surface between the branches (the separatrix arch).
// No T-junctions: the whole's grid line is a grid line of both halves.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/progress.hpp"
#include "generate/smooth_swept_mesh.hpp"
#include "generate/surface_tree.hpp"
#include "generate/sweep_corners.hpp"
#include "generate/sweep_graph.hpp"

namespace hxs {

struct SweptMesh {
  std::vector<double> coordinates;  ///< #vertices × 3
  std::vector<int64_t> hexes;       ///< #hexes × 8
  std::vector<SmoothKind> kinds;    ///< per vertex
  RimCurves rims;                   ///< the smooth rims of the u = 0 / u = 1 regions
  int64_t distance_field_layers = 0;
};

struct SweepLayout {
  const std::vector<std::vector<Slice>>* levels = nullptr;
  const std::vector<std::vector<std::vector<double>>>* flats = nullptr;  ///< [level][component]: flattening
  const SweepGraph* graph = nullptr;
  const SweepCorners* corners = nullptr;
  std::vector<std::array<int64_t, 2>> counts;      ///< per tube: nU, nV
  int64_t nr = 1;                                  ///< side-patch rings, every tube
  std::vector<std::vector<SliceRef>> layers;       ///< per tube: its layer slices, in increasing u
  std::array<bool, 2> sharp_rim{{false, false}};   ///< whether the u = 0 / u = 1 regions' rims are sharp
};

/// `surface` projects the arches of the junction walls. Orientation follows the slices (bottom
/// face towards lower u); callers check and flip if needed. Throws Error(Internal) when the
/// counts break a junction's rule.
SweptMesh assemble_swept_mesh(const SweepLayout& layout, const SurfaceTree& surface, const Progress& progress);

}  // namespace hxs
