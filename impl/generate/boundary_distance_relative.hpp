// SPDX-License-Identifier: BSD-3-Clause
// The two-sided distance between a hex mesh's boundary and a triangle surface: the farthest
// boundary vertex from the surface and the farthest surface vertex from the hex boundary (its
// quads split into triangles), whichever is larger, over the surface's bounding-box diagonal.
#pragma once
#include "core/hex_mesh.hpp"
#include "core/triangle_surface.hpp"
#include "generate/surface_tree.hpp"

namespace hxs {

/// `tree` is built over `surface`; `diagonal` > 0.
double boundary_distance_relative(const HexMesh& mesh, const TriangleSurface& surface, const SurfaceTree& tree,
                                  double diagonal);

}  // namespace hxs
