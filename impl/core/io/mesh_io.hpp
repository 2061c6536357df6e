// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing hex meshes and triangle surfaces. Readers are strict and bounded: a
// malformed file (truncated, wrong counts, ids out of range, NaN/Inf, unknown cell types,
// sizes larger than the file could hold) throws Error(Format) naming file, line and problem;
// a file that cannot be opened throws Error(Io). Writers write atomically (temp file in the
// target's folder, then rename), so a failed write leaves any existing file untouched.
#pragma once
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/triangle_surface.hpp"

namespace hxs {

enum class MeshFormat {
  Auto = 0,       ///< by content, then by extension
  VtkLegacy = 1,  ///< legacy .vtk unstructured grid, ASCII or binary
  Vtu = 2,        ///< VTK XML unstructured grid (needs VTK)
  Medit = 3,      ///< MEDIT .mesh (Vertices / Hexahedra, 1-based)
  Ovm = 4,        ///< OpenVolumeMesh .ovm text
};

/// A named per-vertex or per-hex array of `components` doubles per entry.
struct DataArray {
  std::string name;
  bool on_cells = true;  ///< per hex if true, per vertex if false
  int components = 1;
  std::vector<double> values;  ///< #entries × components
};

struct ReadOptions {
  MeshFormat format = MeshFormat::Auto;
  /// Some published VTK files store 8-node hexes under cell type 10 (VTK_TETRA). Refused by
  /// default with a message saying so; accepted as hexes when true.
  bool accept_hex_as_cell_type_10 = false;
};

struct ReadResult {
  HexMesh mesh;
  std::vector<DataArray> arrays;   ///< point and cell data found in the file
  std::vector<std::string> notes;  ///< what was skipped ("skipped 836 Quadrilaterals"), etc.
  MeshFormat format = MeshFormat::Auto;  ///< the format actually read
};

struct WriteOptions {
  MeshFormat format = MeshFormat::Auto;  ///< Auto: from the extension
  bool binary = false;                   ///< legacy VTK only: binary (big-endian) body
  std::vector<DataArray> arrays;         ///< written as point/cell data (VTK formats only)
};

/// Format from the file's first bytes, falling back to its extension; throws Error(Format)
/// if neither tells.
MeshFormat detect_mesh_format(const std::string& path);
MeshFormat mesh_format_from_extension(const std::string& path);
const char* mesh_format_name(MeshFormat format);

ReadResult read_hex_mesh(const std::string& path, const ReadOptions& options = {});
void write_hex_mesh(const std::string& path, const HexMesh& mesh, const WriteOptions& options = {});

/// OFF, OBJ, STL (ASCII/binary), PLY through OpenMesh; throws Error(Unsupported) when built
/// without OpenMesh, Error(Format) for a malformed or non-triangle file.
TriangleSurface read_triangle_surface(const std::string& path);

}  // namespace hxs
