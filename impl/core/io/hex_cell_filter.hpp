// SPDX-License-Identifier: BSD-3-Clause
// What the VTK readers (legacy .vtk and XML .vtu) do with each cell of a file, written once:
// check its type, id count and vertex ids; keep the hexahedra (VTK_HEXAHEDRON as they are,
// VTK_VOXEL with its corners reordered, 8-id cells of type 10 when the caller accepts them);
// skip every other cell, counting it by type for the read notes; and cut cell data down to
// the entries of the cells kept. The readers differ only in where a problem lies in their
// files, so a problem comes back with the part of the cell it concerns.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

class HexCellFilter {
 public:
  /// Legacy files interleave a polyhedron's face sizes with its ids, so those ids are not
  /// vertex ids and are not range checked; XML files list faces apart.
  enum class Layout { Legacy, Xml };
  /// The part of a cell a problem concerns: its type code, its number of ids, or one id.
  enum class Part { Type, Count, Vertex };
  struct Problem {
    Part part;
    int64_t id_index;  ///< for Part::Vertex: which of the cell's ids (0-based)
    std::string message;  ///< "cell 7 uses vertex 90 of 12", without file or line
  };

  HexCellFilter(Layout layout, bool accept_hex_as_cell_type_10);

  /// Cell number `cell` of the file (for messages), of VTK type `type`, with `count` ids
  /// `ids` into a list of `num_vertices` vertices. A hex is kept with `vertex_base` added to
  /// its ids (a later piece's vertices follow the earlier ones). A problem keeps nothing.
  std::optional<Problem> add(int64_t cell, int64_t type, const int64_t* ids, int64_t count, int64_t num_vertices,
                             int64_t vertex_base = 0);

  int64_t num_cells() const { return static_cast<int64_t>(is_hex_.size()); }
  int64_t num_hexes() const { return kept_; }
  /// 8 ids per kept hex, VTK_HEXAHEDRON order; moved out (call once, after the last add).
  std::vector<int64_t> take_hexes() { return std::move(hexes_); }
  /// A cell array read for every cell keeps the entries of the cells kept, in order; point
  /// arrays are left alone.
  void keep_hex_entries(DataArray& array) const;
  /// "skipped 3 cells of type 9 (quad)", voxels and type-10 cells read as hexahedra, and
  /// an empty mesh.
  void append_notes(std::vector<std::string>& notes) const;

 private:
  Layout layout_;
  bool accept_type_10_;
  std::vector<int64_t> hexes_;
  std::vector<char> is_hex_;  // one flag per cell added
  std::map<int64_t, int64_t> skipped_;  // type → count
  int64_t kept_ = 0, voxels_ = 0, type10_ = 0;
};

}  // namespace hxs
