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
  if (args.has("component-blocks")) {
    // One element block per base-complex component (block id = component id + 1).
    hxs_structure_t* structure = nullptr;
    check(hxs_structure_extract(mesh.get(), nullptr, &structure), "extracting the structure of " + in);
    hxs_id nh = 0, n = 0;
    hxs_status s = hxs_mesh_num_hexes(mesh.get(), &nh);
    std::vector<hxs_id> components(static_cast<size_t>(nh));
    if (s == HXS_OK) s = hxs_structure_copy_hex_components(structure, components.data(), nh, &n);
    hxs_structure_destroy(structure);
    check(s, "component ids");
    hxs_mesh_t* labelled = nullptr;
    check(hxs_mesh_with_blocks_from_labels(mesh.get(), components.data(), nh, 1, "component_", &labelled), "blocks");
    mesh.reset(labelled);
  }

  hxs_write_options wo;
  hxs_write_options_init(&wo);
  wo.binary = args.has("binary") ? 1 : 0;
  wo.keep_read_arrays = 1;  // the input's point/cell data, with their types; sets always go along
  if (args.has("gmsh22")) wo.gmsh_version = 2;
  hxs_id count = 0;
  check(hxs_mesh_num_arrays(mesh.get(), &count), "arrays");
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
    "convert", "convert between .vtk, .vtu, .mesh, .ovm, .msh, .exo, .cgns (and write .inp)",
    "usage: hexstruct convert IN OUT [--binary] [--gmsh22] [--component-blocks] [--accept-cell-type-10]\n"
    "                         [--json] [--quiet]\n"
    "  Formats come from the content (IN) and the extension (OUT): .vtk (legacy VTK),\n"
    "  .vtu (VTK XML), .mesh (MEDIT), .ovm (OpenVolumeMesh), .msh (Gmsh 4.1; --gmsh22 writes\n"
    "  2.2), .exo/.e (Exodus II), .cgns (CGNS), .inp (Abaqus, output only). Point and cell\n"
    "  data, node sets, side sets and element blocks are kept where the output format can\n"
    "  hold them. --binary writes a binary legacy VTK body. --component-blocks makes every\n"
    "  base-complex component an element block (id = component + 1, name component_<id>).\n"
    "  --accept-cell-type-10 reads 8-node cells stored under VTK type 10 as hexes.\n",
    {}, {"binary", "gmsh22", "component-blocks"}, run_convert};

}  // namespace cli
