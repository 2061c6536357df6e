// SPDX-License-Identifier: BSD-3-Clause
// Refuses surfaces the sweep cannot mesh: bad ids, non-finite coordinates, degenerate or
// repeated triangles, open (an edge in one triangle), non-manifold (an edge in more than two
// triangles, or a vertex whose triangles form more than one fan), inconsistently oriented, or
// in more than one connected part.
// Self-intersections are detected later by TetGen (tetgen_tetrahedralize.hpp).
#pragma once
#include "core/triangle_surface.hpp"

namespace hxs {

/// Throws Error(InvalidMesh) naming the first problem ("open surface: edge (3, 17) belongs to
/// one triangle only"); Error(OutOfRange) for a triangle's vertex id outside the vertices.
/// O(#triangles log #triangles).
void check_closed_surface(const TriangleSurface& surface);

}  // namespace hxs
