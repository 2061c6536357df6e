// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing hex meshes and triangle surfaces. Readers are strict and bounded: a
// malformed file (truncated, wrong counts, ids out of range, NaN/Inf coordinates, unknown
// cell types, sizes larger than the file could hold, garbage tokens) throws Error(Format,
// "file:line: problem") — legacy VTK, MEDIT and OVM are read by hand-written parsers over the
// whole file in memory, and so are VTU (XML through expat, zlib for compressed data) and the
// triangle surfaces (OFF, OBJ, STL, PLY); binary data are located by byte offset. A file that cannot be opened
// or read throws Error(Io, "path: cannot open: <errno text>"). Declared counts are checked
// against the bytes left in the file before anything is allocated. Writers write atomically
// (a uniquely named temporary file in the target's folder, flushed, synced and closed with
// every step checked, then renamed over the target), so a failed write leaves any existing
// file untouched; doubles are written as %.17g (or as raw binary), so they read back exactly.
//
// Formats (details in the per-format headers read_legacy_vtk.hpp, read_medit.hpp,
// read_ovm.hpp, read_vtu.hpp, vtk_unstructured_grid_io.hpp, surface_readers.hpp):
//   .vtk  legacy VTK unstructured grid, versions 2.0-5.1, ASCII or BINARY; point and cell
//         data are read (SCALARS, VECTORS, FIELD, ...) and written (doubles: one-component
//         arrays as SCALARS, others as FIELD arrays).
//   .vtu  VTK XML unstructured grid (read_vtu.hpp; writing needs the VTK part,
//         Error(Unsupported) without it); point and cell data are read and written.
//   .mesh MEDIT ASCII (Vertices, Hexahedra, End; other sections skipped with a note). No data
//         arrays are written; vertex/hex references are read as Int32 "ref" arrays when non-zero.
//   .ovm  OpenVolumeMesh ASCII. No data arrays are read or written.
//   .msh  Gmsh ASCII 2.2 / 4.1 (gmsh_io.hpp): physical groups as sets.
//   .exo/.e Exodus II (exodus_mesh_io.hpp, needs libexodusii): blocks, sets, variables.
//   .cgns CGNS (cgns_mesh_io.hpp, needs libcgns): unstructured hex zone, BCs as sets.
//   .inp  Abaqus (write_abaqus.hpp), written only.
// Sets (mesh_sets.hpp: node sets, side sets as (hex, face), element blocks) travel in
// ReadResult::sets and WriteOptions::sets wherever the format can carry them.
// Files may hold other cells (boundary quads, lines, tets, ...): they are skipped and counted
// in ReadResult::notes; a file with no hexahedra gives an empty mesh and a note.
#pragma once
#include <string>

#include "core/io/mesh_io_types.hpp"
#include "core/triangle_surface.hpp"

namespace hxs {

/// Format from the file's first bytes ("# vtk DataFile", "<?xml"/"<VTKFile",
/// "MeshVersionFormatted" after any '#' comment lines, "OVM"), falling back to its extension.
/// "$MeshFormat" (Gmsh), NetCDF "CDF" (Exodus), HDF5 (CGNS for .cgns, else Exodus), ADF (CGNS).
/// Throws Error(Io) if the file cannot be read, Error(Unsupported) for formats recognised but
/// not read (MFEM, binary .meshb), Error(Format) if neither content nor extension tells.
MeshFormat detect_mesh_format(const std::string& path);
/// Format from the extension (case-insensitive .vtk .vtu .mesh .ovm .msh .exo .e .ex2 .g .gen
/// .cgns .inp); Auto if unknown.
MeshFormat mesh_format_from_extension(const std::string& path);
/// "vtk", "vtu", "medit", "ovm", "gmsh", "exodus", "cgns", "abaqus", "auto"; "unknown" for
/// values outside the enum.
const char* mesh_format_name(MeshFormat format);

/// Reads a hex mesh (format from options, else detected). Errors as described above;
/// Error(InvalidArgument) for an options.format outside the enum.
ReadResult read_hex_mesh(const std::string& path, const ReadOptions& options = {});
/// Writes atomically. Error(InvalidArgument) for an unknown extension with format Auto or a
/// bad array; Error(Io) on any write failure; Error(Unsupported) for .vtu without VTK or a
/// binary legacy VTK body too large for its 32-bit ids; Error(InvalidMesh) for an OVM write
/// of a hex that repeats a vertex.
void write_hex_mesh(const std::string& path, const HexMesh& mesh, const WriteOptions& options = {});

/// OFF, OBJ, STL (ASCII/binary), PLY (ASCII/binary) by our own readers (surface_readers.hpp),
/// chosen by the extension (case-insensitive): Error(Format) for a malformed or non-triangle
/// file (NaN/Inf, polygons, counts that disagree with the header or cannot fit in the file,
/// ids out of range or repeated in a triangle, no triangles), Error(Unsupported) for binary
/// OFF, Error(Io) if it cannot be read, Error(InvalidArgument) for another extension.
/// Coordinates keep full double precision (float where the file stores floats).
/// Closedness is not checked here.
TriangleSurface read_triangle_surface(const std::string& path);

}  // namespace hxs
