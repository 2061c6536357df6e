// SPDX-License-Identifier: BSD-3-Clause
// Self-intersection test of a triangle surface, run before TetGen (whose own detection path
// in 1.5 frees its memory twice and crashes the process). Two triangles without a common
// vertex intersect when an edge of one crosses the other (orientation tests with a round-off
// tolerance of 1e-10 mean-edge³; touching and coplanar contacts are not reported). Candidate pairs come from a uniform grid of boxes.
#pragma once
#include "core/triangle_surface.hpp"

namespace hxs {

/// Throws Error(InvalidMesh) "self-intersecting surface: triangles 12 and 840 intersect".
void check_self_intersections(const TriangleSurface& surface);

}  // namespace hxs
