// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/hex_cell_filter.hpp"

#include "core/io/unstructured_cell_types.hpp"

namespace hxs {
namespace {

constexpr int64_t kPolyhedron = 42;

}  // namespace

HexCellFilter::HexCellFilter(Layout layout, bool accept_hex_as_cell_type_10)
    : layout_(layout), accept_type_10_(accept_hex_as_cell_type_10) {}

std::optional<HexCellFilter::Problem> HexCellFilter::add(int64_t cell, int64_t type, const int64_t* ids, int64_t count,
                                                         int64_t num_vertices, int64_t vertex_base) {
  const std::string what = "cell " + std::to_string(cell);
  if (!vtk_cell::name(type)) return Problem{Part::Type, 0, what + " has unknown cell type " + std::to_string(type)};
  const bool hex_as_tetra = type == vtk_cell::kTetra && count == 8;
  if (hex_as_tetra && !accept_type_10_)
    return Problem{Part::Type, 0,
                   what + " has 8 ids under cell type 10 (VTK_TETRA, 4 ids); some writers store hexahedra this way. "
                          "To read such cells as hexahedra set ReadOptions::accept_hex_as_cell_type_10 "
                          "(hxs_read_options.accept_hex_as_cell_type_10, CLI flag --accept-cell-type-10)"};
  const int expected = vtk_cell::nodes(type);
  if (!hex_as_tetra && expected >= 0 && count != expected)
    return Problem{Part::Count, 0,
                   what + " of " + vtk_cell::describe(type) + " has " + std::to_string(count) + " ids; that type has " +
                       std::to_string(expected)};
  if (!(layout_ == Layout::Legacy && type == kPolyhedron))
    for (int64_t j = 0; j < count; ++j)
      if (ids[j] < 0 || ids[j] >= num_vertices)
        return Problem{Part::Vertex, j,
                       what + " uses vertex " + std::to_string(ids[j]) + " of " + std::to_string(num_vertices)};
  char hex = 1;
  if (type == vtk_cell::kHexahedron || hex_as_tetra) {
    for (int j = 0; j < 8; ++j) hexes_.push_back(vertex_base + ids[j]);
    if (hex_as_tetra) ++type10_;
  } else if (type == vtk_cell::kVoxel) {
    for (int j = 0; j < 8; ++j) hexes_.push_back(vertex_base + ids[vtk_cell::kVoxelToHex[j]]);
    ++voxels_;
  } else {
    hex = 0;
    ++skipped_[type];
  }
  kept_ += hex;
  is_hex_.push_back(hex);
  return std::nullopt;
}

void HexCellFilter::keep_hex_entries(DataArray& array) const {
  if (!array.on_cells || num_hexes() == num_cells()) return;
  const size_t width = static_cast<size_t>(array.components);
  std::vector<double> kept;
  kept.reserve(static_cast<size_t>(num_hexes()) * width);
  for (size_t c = 0; c < is_hex_.size() && (c + 1) * width <= array.values.size(); ++c)
    if (is_hex_[c]) kept.insert(kept.end(), array.values.begin() + c * width, array.values.begin() + (c + 1) * width);
  array.values = std::move(kept);
}

void HexCellFilter::append_notes(std::vector<std::string>& notes) const {
  for (const auto& [type, count] : skipped_)
    notes.push_back("skipped " + std::to_string(count) + " cells of " + vtk_cell::describe(type));
  if (voxels_ > 0)
    notes.push_back("read " + std::to_string(voxels_) + " cells of type 11 (voxel) as hexahedra, corners reordered");
  if (type10_ > 0)
    notes.push_back("read " + std::to_string(type10_) +
                    " cells of type 10 (tetra) with 8 ids as hexahedra (accept_hex_as_cell_type_10)");
  if (num_hexes() == 0) notes.push_back("the file has no hexahedra: the mesh is empty");
}

}  // namespace hxs
