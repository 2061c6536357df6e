// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/validate_data_arrays.hpp"

#include <set>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace hxs {

void validate_data_arrays(const HexMesh& mesh, const std::vector<DataArray>& arrays) {
  std::set<std::pair<bool, std::string>> seen;
  for (size_t i = 0; i < arrays.size(); ++i) {
    const DataArray& a = arrays[i];
    const std::string label = "data array " + std::to_string(i) + " '" + a.name + "'";
    if (a.name.empty()) throw Error(ErrorCode::InvalidArgument, "data array " + std::to_string(i) + " has no name");
    if (a.components < 1)
      throw Error(ErrorCode::InvalidArgument, label + " has " + std::to_string(a.components) + " components");
    const int64_t entries = a.on_cells ? mesh.num_hexes() : mesh.num_vertices();
    const uint64_t want = static_cast<uint64_t>(entries) * static_cast<uint64_t>(a.components);
    if (a.values.size() != want)
      throw Error(ErrorCode::InvalidArgument, label + " has " + std::to_string(a.values.size()) + " values; " +
                                                  std::to_string(entries) + (a.on_cells ? " hexes" : " vertices") +
                                                  " × " + std::to_string(a.components) + " components need " +
                                                  std::to_string(want));
    if (!seen.insert({a.on_cells, a.name}).second)
      throw Error(ErrorCode::InvalidArgument,
                  label + ": another " + (a.on_cells ? "cell" : "point") + " array has the same name");
  }
}

}  // namespace hxs
