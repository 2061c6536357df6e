// SPDX-License-Identifier: BSD-3-Clause
// The types every mesh reader and writer shares: formats, data arrays, read and write options
// and the read result. They sit below the readers (read_legacy_vtk.hpp, read_vtu.hpp, ...),
// which sit below the dispatcher (mesh_io.hpp: detection, read_hex_mesh, write_hex_mesh), so
// a reader never depends on the dispatcher that chooses it (impl/check_layering.cmake checks).
#pragma once
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_sets.hpp"

namespace hxs {

enum class MeshFormat {
  Auto = 0,       ///< by content, then by extension
  VtkLegacy = 1,  ///< legacy .vtk unstructured grid, ASCII or binary
  Vtu = 2,        ///< VTK XML unstructured grid (writing needs VTK)
  Medit = 3,      ///< MEDIT .mesh (Vertices / Hexahedra, 1-based)
  Ovm = 4,        ///< OpenVolumeMesh .ovm text
  Gmsh = 5,       ///< Gmsh .msh ASCII, versions 2.2 and 4.1 (written as 4.1 unless gmsh_version = 2)
  Exodus = 6,     ///< Exodus II .exo/.e/.g (needs libexodusii)
  Cgns = 7,       ///< CGNS .cgns, one unstructured hex zone (needs libcgns)
  Abaqus = 8,     ///< Abaqus .inp, written only
};

/// How the values of a DataArray are typed in files. Integer arrays hold whole numbers
/// (exact in a double up to 2^53) and are written with an integer type.
enum class DataType {
  Float64 = 0,
  Int32 = 1,
  Int64 = 2,
};

/// A named per-vertex or per-hex array of `components` doubles per entry.
struct DataArray {
  std::string name;
  bool on_cells = true;  ///< per hex if true, per vertex if false
  int components = 1;
  std::vector<double> values;  ///< #entries × components
  DataType type = DataType::Float64;  ///< integer arrays read as Int32/Int64 and written so
};

struct ReadOptions {
  MeshFormat format = MeshFormat::Auto;
  /// Some published VTK files store 8-node hexes under cell type 10 (VTK_TETRA). Refused by
  /// default with a message saying so; accepted as hexes when true. Cells of type 10 with 4
  /// ids are tetrahedra either way (skipped with a note).
  bool accept_hex_as_cell_type_10 = false;
};

struct ReadResult {
  HexMesh mesh;
  /// Point and cell data found in the file, in file order. Cell data hold the entries of the
  /// hexes read only (skipped cells' entries are dropped), in hex order.
  std::vector<DataArray> arrays;
  /// Node sets, side sets and element blocks the file carries (MEDIT refs, Gmsh physical
  /// groups, Exodus sets and blocks, CGNS boundary conditions); empty for formats without.
  MeshSets sets;
  /// What was skipped or interpreted ("skipped 836 cells of type 9 (quad)", "skipped 1200
  /// Quadrilaterals (line 3185)", "the file has no hexahedra: the mesh is empty").
  std::vector<std::string> notes;
  MeshFormat format = MeshFormat::Auto;  ///< the format actually read
};

struct WriteOptions {
  MeshFormat format = MeshFormat::Auto;  ///< Auto: from the extension
  bool binary = false;                   ///< legacy VTK only: binary (big-endian) body; ignored otherwise
  /// Written as point/cell data by the VTK formats; MEDIT and OVM files carry no arrays, so
  /// these are ignored there. Checked for every format: non-empty names unique per
  /// association, components >= 1, exactly #entries × components values, else
  /// Error(InvalidArgument).
  std::vector<DataArray> arrays;
  /// Written by the formats that carry them (MEDIT, Gmsh, Exodus, CGNS, Abaqus; the VTK
  /// formats write element blocks as an Int32 cell array "block_id"), checked by
  /// validate_mesh_sets for every format.
  MeshSets sets;
  /// Gmsh only: 4 (default, writes 4.1) or 2 (writes 2.2).
  int gmsh_version = 4;
};

}  // namespace hxs
