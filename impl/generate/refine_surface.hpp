// SPDX-License-Identifier: BSD-3-Clause
// Flat refinement of a triangle surface until no edge is longer than a bound: every long edge
// is split at its midpoint and each triangle re-triangulated by how many of its edges were
// split (red-green refinement), repeatedly. New points lie on the old triangles, so the shape is
// exactly the input's. §4.1 meshes the volume with "boundary triangles of similar sizes" as the
// tets (0.5 % of the diagonal): the level sets then meet the surface at that resolution rather
// than at the input's, which may be far coarser.
#pragma once
#include <cstdint>
#include <vector>

#include "core/triangle_surface.hpp"

namespace hxs {

struct RefinedSurface {
  TriangleSurface surface;      ///< the input's vertices first (same ids), then the added ones
  std::vector<int64_t> source;  ///< per triangle: the input triangle it lies on
};

/// max_edge > 0. Orientation is kept. Throws Error(InvalidArgument) when more than
/// `max_triangles` would be needed.
RefinedSurface refine_surface(const TriangleSurface& surface, double max_edge, int64_t max_triangles = 4000000);

}  // namespace hxs
