// SPDX-License-Identifier: BSD-3-Clause
// The volume inside a closed triangle surface as tetrahedra, by TetGen 1.5 (Si 2015; AGPL-3,
// which is why this lives in libhexstruct_generate). Dissertation §4.1: target edge about
// 0.5 % of the bounding-box diagonal (at the surface; see refine_surface).
#pragma once
#include "core/triangle_surface.hpp"
#include "generate/tet_mesh.hpp"

namespace hxs {

/// Quality tetrahedralisation (radius-edge ≤ 2, no tet larger than a regular one of edge
/// `max_edge`) keeping the boundary triangles as given (no Steiner points on it), so the first
/// surface.num_vertices() vertices are the surface's and the boundary faces are its triangles
/// (TetMesh::boundary). Near the surface the tets take the size of its triangles (refine_surface
/// sets that), growing inwards. The surface must pass check_closed_surface() and use all its
/// vertices. Throws Error(InvalidMesh) for a self-intersecting surface (TetGen's detection, with
/// the message saying so), Error(NotConverged) for other TetGen failures, including an abort in
/// one of its assertions: TetGen runs in a forked child process (POSIX), so that ends the child,
/// not the caller.
TetMesh tetgen_tetrahedralize(const TriangleSurface& surface, double max_edge);

}  // namespace hxs
