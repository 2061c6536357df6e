// SPDX-License-Identifier: BSD-3-Clause
// The volume inside a closed triangle surface as tetrahedra, by TetGen 1.5 (Si 2015; AGPL-3,
// which is why this lives in libhexstruct_generate). Dissertation §4.1: target edge about
// 0.5 % of the bounding-box diagonal.
#pragma once
#include "core/triangle_surface.hpp"
#include "generate/tet_mesh.hpp"

namespace hxs {

/// Quality tetrahedralisation (radius-edge ≤ 1.5) of the volume; the boundary triangles are
/// refined with points on them (TetMesh::boundary, each face knowing its input triangle), the
/// first surface.num_vertices() vertices are the surface's, in order. Edges are about `boundary_edge` at the surface and
/// grow inwards by half the distance to it up to `interior_edge` (TetGen's -m sizing from a
/// background mesh: a first, unsized tetrahedralisation); interior_edge <= boundary_edge gives
/// one uniform size (volume ≤ that of a regular tet with that edge). The grading keeps §4.1's
/// 0.5 % edge where slices meet the surface without filling the whole volume at that size.
/// The surface must pass check_closed_surface() and use all its vertices.
/// Throws Error(InvalidMesh) for a self-intersecting surface (TetGen's detection, with the
/// message saying so), Error(NotConverged) for other TetGen failures.
TetMesh tetgen_tetrahedralize(const TriangleSurface& surface, double boundary_edge, double interior_edge = 0);

}  // namespace hxs
