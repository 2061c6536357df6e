// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct convert IN OUT`: any supported format to any other, keeping data arrays.
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace cli {
namespace {

int run_convert(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"convert takes IN and OUT"};
  const std::string& in = args.positional[0];
  const std::string& out = args.positional[1];
  MeshHandle mesh(read_mesh_or_throw(in, args));

  // Carry the input's data arrays over.
  hxs_id count = 0;
  check(hxs_mesh_num_arrays(mesh.get(), &count), "arrays");
  std::vector<std::vector<double>> values(static_cast<size_t>(count));
  std::vector<hxs_data_array> arrays(static_cast<size_t>(count));
  for (hxs_id i = 0; i < count; ++i) {
    hxs_data_array& a = arrays[static_cast<size_t>(i)];
    check(hxs_mesh_get_array_info(mesh.get(), i, &a.name, &a.on_cells, &a.components), "arrays");
    hxs_id n = 0;
    check(hxs_mesh_copy_array(mesh.get(), i, nullptr, 0, &n), "arrays");
    values[static_cast<size_t>(i)].resize(static_cast<size_t>(n));
    check(hxs_mesh_copy_array(mesh.get(), i, values[static_cast<size_t>(i)].data(), n, &n), "arrays");
    a.values = values[static_cast<size_t>(i)].data();
  }
  hxs_write_options wo;
  hxs_write_options_init(&wo);
  wo.binary = args.has("binary") ? 1 : 0;
  wo.arrays = arrays.empty() ? nullptr : arrays.data();
  wo.num_arrays = count;
  check(hxs_mesh_write(mesh.get(), out.c_str(), &wo), "writing " + out);
  if (args.json) {
    hxs_id nv = 0, nh = 0;
    check(hxs_mesh_num_vertices(mesh.get(), &nv), "counting");
    check(hxs_mesh_num_hexes(mesh.get(), &nh), "counting");
    Json j;
    j.add("input", in).add("output", out).add("vertices", static_cast<int64_t>(nv)).add("hexes", static_cast<int64_t>(nh)).add("arrays", static_cast<int64_t>(count));
    std::cout << j.str() << "\n";
  } else if (!args.quiet) {
    std::cout << "wrote " << out << "\n";
  }
  return kOk;
}

}  // namespace

extern const Command kConvertCommand = {
    "convert", "convert between .vtk, .vtu, .mesh and .ovm",
    "usage: hexstruct convert IN OUT [--binary] [--accept-cell-type-10] [--json] [--quiet]\n"
    "  Formats come from the content (IN) and the extension (OUT): .vtk (legacy VTK),\n"
    "  .vtu (VTK XML), .mesh (MEDIT), .ovm (OpenVolumeMesh). Point and cell data are kept\n"
    "  where the output format can hold them. --binary writes a binary legacy VTK body.\n"
    "  --accept-cell-type-10 reads 8-node cells stored under VTK type 10 as hexes.\n",
    {}, {"binary"}, run_convert};

}  // namespace cli
