// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct structure FILE [--json] [--out FILE.vtk]`: singularity graph and base-complex
// counts, sheets and chords; --out writes the hexes with their component and (i,j,k), the
// singular edges and the base-complex wireframe for viewing.
#include <algorithm>
#include <array>
#include <cstdint>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cli.hpp"

namespace cli {
namespace {

class StructureHandle {
 public:
  StructureHandle() = default;
  StructureHandle(const StructureHandle&) = delete;
  StructureHandle& operator=(const StructureHandle&) = delete;
  ~StructureHandle() { hxs_structure_destroy(structure_); }
  hxs_structure_t** out() { return &structure_; }
  const hxs_structure_t* get() const { return structure_; }

 private:
  hxs_structure_t* structure_ = nullptr;
};

using CopyFn = hxs_status (*)(const hxs_structure_t*, hxs_id*, hxs_id, hxs_id*);

std::vector<hxs_id> copy_all(const hxs_structure_t* s, CopyFn fn, const char* what) {
  hxs_id n = 0;
  check(fn(s, nullptr, 0, &n), what);
  std::vector<hxs_id> values(static_cast<size_t>(n));
  if (n > 0) check(fn(s, values.data(), n, &n), what);
  return values;
}

// FILE.vtk -> FILE_<suffix>.vtk
std::string beside(const std::string& path, const std::string& suffix) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  const std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash) ? path.substr(0, dot) : path;
  return stem + "_" + suffix + ".vtk";
}

void write_outputs(const hxs_mesh_t* mesh, const hxs_structure_t* s, const std::string& out) {
  const std::vector<hxs_id> comp = copy_all(s, hxs_structure_copy_hex_components, "components");
  const std::vector<hxs_id> ijk = copy_all(s, hxs_structure_copy_hex_ijk, "ijk");
  hxs_id num_hexes = 0;
  check(hxs_mesh_num_hexes(mesh, &num_hexes), "counting");
  // Integer arrays (VTK "int", ParaView's categorical colouring); ids past int32 as int64.
  const bool fit32 = std::all_of(comp.begin(), comp.end(), [](hxs_id v) { return v <= INT32_MAX; }) &&
                     std::all_of(ijk.begin(), ijk.end(), [](hxs_id v) { return v <= INT32_MAX; });
  std::vector<int32_t> comp32, ijk32;  // hxs_id is int64_t: the int64 arrays are comp and ijk
  if (fit32) comp32.assign(comp.begin(), comp.end()), ijk32.assign(ijk.begin(), ijk.end());
  const hxs_data_type type = fit32 ? HXS_DATA_INT32 : HXS_DATA_INT64;
  hxs_data_array arrays[2] = {
      {"component_id", 1, 1, num_hexes, nullptr, type, comp32.data(), comp.data()},
      {"ijk", 1, 3, num_hexes, nullptr, type, ijk32.data(), ijk.data()}};
  hxs_write_options wo;
  hxs_write_options_init(&wo);
  wo.arrays = arrays;
  wo.num_arrays = 2;
  check(hxs_mesh_write(mesh, out.c_str(), &wo), "writing " + out);
  const std::string singular = beside(out, "singular"), wireframe = beside(out, "wireframe");
  check(hxs_structure_write_singular_edges(s, mesh, singular.c_str()), "writing " + singular);
  check(hxs_structure_write_wireframe(s, mesh, wireframe.c_str()), "writing " + wireframe);
}

int run_structure(const Args& args) {
  if (args.positional.size() != 1) throw UsageError{"structure takes exactly one FILE"};
  const std::string& path = args.positional[0];
  if (args.has("out") && args.get("out").empty()) throw UsageError{"--out needs a file name"};
  MeshHandle mesh(read_mesh_or_throw(path, args));
  hxs_structure_options options;
  hxs_structure_options_init(&options);
  bool quiet = args.quiet || args.json;
  options.progress = progress_line;
  options.user_data = &quiet;
  StructureHandle s;
  check(hxs_structure_extract(mesh.get(), &options, s.out()), "extracting the structure of " + path);

  hxs_structure_summary sum;
  hxs_structure_summary_init(&sum);
  check(hxs_structure_get_summary(s.get(), &sum), "summarising the structure");
  std::map<int64_t, int64_t> by_valence;
  for (int32_t valence = 1; valence <= sum.max_singular_valence; ++valence) {
    hxs_id n = 0;
    check(hxs_structure_num_singular_edges_of_valence(s.get(), valence, &n), "singular edges by valence");
    if (n > 0) by_valence[valence] = n;
  }
  size_t problems_size = 0;
  check(hxs_structure_copy_problems(s.get(), nullptr, 0, &problems_size), "problems");
  std::string problems(problems_size, '\0');
  check(hxs_structure_copy_problems(s.get(), &problems[0], problems_size, &problems_size), "problems");
  problems.resize(problems_size - 1);
  const int64_t components = sum.num_components, patches = sum.num_patches, edges = sum.num_edges;
  const int64_t nodes = sum.num_nodes, singular_edges = sum.num_singular_edges;
  const int64_t singular_nodes = sum.num_singular_nodes, closed = sum.num_closed_singular_edges;
  const int64_t sheets = sum.num_sheets, chords = sum.num_chords, degenerate = sum.num_degenerate_components;
  const int64_t hexes = sum.num_hexes;
  const std::array<int64_t, 3> sheet_kinds = {sum.num_closed_sheets, sum.num_regular_sheets, sum.num_tangled_sheets};
  const std::array<int64_t, 3> chord_kinds = {sum.num_closed_chords, sum.num_regular_chords, sum.num_tangled_chords};

  if (args.has("out")) write_outputs(mesh.get(), s.get(), args.get("out"));

  if (args.json) {
    Json valences;
    for (const auto& [valence, n] : by_valence) valences.add(std::to_string(valence), n);
    std::vector<std::string> lines;
    Json j;
    j.add("file", path).add("hexes", hexes);
    j.add("components", components).add("patches", patches).add("edges", edges).add("nodes", nodes);
    j.add("singular_edges", singular_edges).add("singular_nodes", singular_nodes);
    j.add_raw("singular_edges_by_valence", valences.str());
    j.add("closed_singular_edges", closed);
    j.add("sheets", sheets).add("chords", chords);
    j.add("closed_sheets", sheet_kinds[0]).add("regular_sheets", sheet_kinds[1]).add("tangled_sheets", sheet_kinds[2]);
    j.add("closed_chords", chord_kinds[0]).add("regular_chords", chord_kinds[1]).add("tangled_chords", chord_kinds[2]);
    j.add("degenerate_components", degenerate);
    j.add("problems", problems);
    if (args.has("out")) j.add("out", args.get("out"));
    std::cout << j.str() << "\n";
    return kOk;
  }
  if (args.quiet) return kOk;
  std::cout << path << "\n"
            << "  singular edges  " << singular_edges << " (valence";
  for (const auto& [valence, n] : by_valence) std::cout << " " << valence << ": " << n;
  std::cout << "; " << closed << " closed)\n"
            << "  singular nodes  " << singular_nodes << "\n"
            << "  base-complex    " << nodes << " nodes, " << edges << " edges, " << patches << " patches, "
            << components << " components\n"
            << "  sheets          " << sheets << " (" << sheet_kinds[0] << " closed, " << sheet_kinds[1] << " regular, "
            << sheet_kinds[2] << " tangled)\n"
            << "  chords          " << chords << " (" << chord_kinds[0] << " closed, " << chord_kinds[1] << " regular, "
            << chord_kinds[2] << " tangled)\n";
  if (degenerate > 0) std::cout << "  degenerate      " << degenerate << " components\n" << problems;
  if (args.has("out"))
    std::cout << "  wrote           " << args.get("out") << ", " << beside(args.get("out"), "singular") << ", "
              << beside(args.get("out"), "wireframe") << "\n";
  return kOk;
}

}  // namespace

extern const Command kStructureCommand = {
    "structure", "singularity graph, base-complex, sheets and chords",
    "usage: hexstruct structure FILE [--json] [--out FILE.vtk] [--quiet]\n"
    "  Extracts the singularity graph (singular edges by valence, singular nodes), the\n"
    "  base-complex (nodes, edges, patches, components) and its sheets and chords.\n"
    "  --json prints one JSON object with keys components, patches, edges, nodes,\n"
    "  singular_edges, singular_nodes, singular_edges_by_valence, sheets, chords, ...\n"
    "  --out FILE.vtk writes the hexes with cell data component_id and ijk, and beside it\n"
    "  FILE_singular.vtk (singular edges as polylines with their valence) and\n"
    "  FILE_wireframe.vtk (base-complex edges) for ParaView.\n",
    {"out"}, {}, run_structure};

}  // namespace cli
