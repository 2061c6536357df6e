// SPDX-License-Identifier: BSD-3-Clause
// Hand-written strict, bounded readers of triangle surfaces, over the whole file in memory
// (OpenMesh's readers crashed, aborted or hung on corrupted PLY and OBJ files). Each reads
// what its format's writers write and refuses the rest with Error(Format, "file:line:
// problem") (binary bodies name the byte offset): declared counts are checked against the
// bytes left before anything is allocated, coordinates must be finite, faces must be
// triangles with three distinct vertex ids in range (polygons are refused, not split), and
// the surface must have at least one triangle. Coordinates are read as doubles (binary STL
// and float PLY properties are 32-bit floats in the file). Closedness is not checked here.
//   OFF  "OFF" (also COFF, NOFF, STOFF...; not 4OFF/nOFF or binary OFF), counts, one vertex
//        per line (extra values such as colours ignored), faces "3 i j k" (0-based).
//   OBJ  "v x y z" lines (extra values ignored) and "f" lines with 3 corners "i", "i/t",
//        "i/t/n" or "i//n", 1-based or negative (relative); other statements are ignored.
//   STL  binary (84-byte header, count, 50 bytes per triangle; recognised by its size) or
//        ASCII (solid/facet/outer loop/vertex/endloop/endfacet/endsolid). Equal corner
//        positions become one vertex, numbered in order of first appearance.
//   PLY  ascii, binary_little_endian, binary_big_endian; element "vertex" with x, y, z of
//        any numeric type, element "face" with a list "vertex_indices" (or "vertex_index");
//        other elements and properties are read over and ignored.
#pragma once
#include <string>
#include <string_view>

#include "core/triangle_surface.hpp"

namespace hxs {

/// `file` names the input in messages; `bytes` is its whole content.
TriangleSurface read_off(const std::string& file, std::string_view bytes);
TriangleSurface read_obj(const std::string& file, std::string_view bytes);
TriangleSurface read_stl(const std::string& file, std::string_view bytes);
TriangleSurface read_ply(const std::string& file, std::string_view bytes);

/// The checks every reader ends with: at least one triangle, ids in range and distinct in
/// each triangle, finite coordinates. Throws Error(Format, "file: problem").
void check_triangle_surface(const std::string& file, const TriangleSurface& surface);

}  // namespace hxs
