// SPDX-License-Identifier: BSD-3-Clause
// Closed triangle surfaces (OFF, OBJ, STL ASCII/binary, PLY ASCII/binary) through OpenMesh's
// readers; built only with OpenMesh (the header includes none of it). OpenMesh parses into an
// importer of ours that records vertices and face corner lists as given (no topology is
// built, so non-manifold input is not silently altered); the result is then checked: every
// face a triangle with three distinct in-range ids, every coordinate finite, at least one
// triangle, and for OFF, PLY and binary STL the counts the header declares.
#pragma once
#include <string>

#include "core/triangle_surface.hpp"

namespace hxs {

/// Throws Error(Io) if the file cannot be opened, Error(Format, "file: problem") if it is
/// malformed, not made of triangles, or has NaN/Inf coordinates, Error(InvalidArgument) for
/// an extension OpenMesh does not read.
TriangleSurface read_triangle_surface_openmesh(const std::string& path);

}  // namespace hxs
