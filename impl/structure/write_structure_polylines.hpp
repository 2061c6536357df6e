// SPDX-License-Identifier: BSD-3-Clause
// Viewing the structure in ParaView: the singular edges and the base-complex wireframe as
// legacy VTK polydata (ASCII, one polyline per singular edge / base-complex edge, a closed
// chain repeats its first point). Written atomically (temporary file, then rename), so a
// failed write leaves an existing file untouched.
#pragma once
#include <string>

#include "core/hex_mesh.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// Cell data: "valence" (hexes around), "boundary" (0/1), "closed" (0/1), "singular_edge" (id).
/// Throws Error(InvalidArgument) if `mesh` is not the mesh the structure was extracted from
/// (different vertex or hex count), Error(Io) if the file cannot be written.
void write_singular_edges_vtk(const std::string& path, const HexMesh& mesh, const Structure& structure);

/// Cell data: "valence" (components around the edge), "singular_valence" (valence of the
/// singular edge it lies on, 0 if regular), "sheet" (the sheet whose SEm holds it), "boundary"
/// (0/1), "edge" (id). Errors as write_singular_edges_vtk().
void write_base_complex_wireframe_vtk(const std::string& path, const HexMesh& mesh, const Structure& structure);

}  // namespace hxs
