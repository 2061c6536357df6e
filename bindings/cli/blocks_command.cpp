// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct blocks IN OUT`: the base-complex components as structured blocks.
#include <iostream>
#include <string>

#include "cli.hpp"

namespace cli {
namespace {

int run_blocks(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"blocks takes IN and OUT"};
  const std::string& in = args.positional[0];
  const std::string& out = args.positional[1];
  MeshHandle mesh(read_mesh_or_throw(in, args));
  hxs_structure_t* raw = nullptr;
  check(hxs_structure_extract(mesh.get(), nullptr, &raw), "extracting the structure of " + in);
  hxs_id components = 0, degenerate = 0, interfaces = 0;
  hxs_status s = hxs_structure_num_components(raw, &components);
  if (s == HXS_OK) s = hxs_structure_num_degenerate_components(raw, &degenerate);
  if (s == HXS_OK) s = hxs_structure_num_block_interfaces(raw, mesh.get(), &interfaces);
  if (s == HXS_OK) s = hxs_structure_write_blocks(raw, mesh.get(), out.c_str());
  hxs_structure_destroy(raw);
  check(s, "writing " + out);
  if (args.json) {
    Json j;
    j.add("input", in).add("output", out).add("blocks", static_cast<int64_t>(components - degenerate))
        .add("degenerate_components", static_cast<int64_t>(degenerate)).add("interfaces", static_cast<int64_t>(interfaces));
    std::cout << j.str() << "\n";
  } else if (!args.quiet) {
    std::cout << "wrote " << out << ": " << (components - degenerate) << " blocks, " << interfaces << " interfaces";
    if (degenerate > 0) std::cout << " (" << degenerate << " degenerate components left out)";
    std::cout << "\n";
  }
  return kOk;
}

}  // namespace

extern const Command kBlocksCommand = {
    "blocks", "write the base-complex components as structured blocks (.vtm or .cgns)",
    "usage: hexstruct blocks IN OUT [--accept-cell-type-10] [--json] [--quiet]\n"
    "  Every non-degenerate base-complex component of IN as a structured block, its hexes and\n"
    "  vertices in lattice order. OUT .vtm: a VTK multiblock file plus one structured grid\n"
    "  (.vts, point data vertex_id, cell data hex_id) per block in OUT_blocks/ (ParaView opens\n"
    "  it). OUT .cgns: one structured zone per block and the block interfaces as 1-to-1\n"
    "  connections with their index transforms.\n",
    {}, {}, run_blocks};

}  // namespace cli
