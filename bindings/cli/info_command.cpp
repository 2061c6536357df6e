// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct info FILE`: counts, bounding box, validation summary, Euler characteristics, genus.
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace cli {
namespace {

const char* const kProblemKeys[HXS_PROBLEM_COUNT] = {
    "degenerate_hexes",      "inverted_hexes",     "duplicate_hexes",     "duplicate_vertices",
    "unreferenced_vertices", "non_manifold_quads", "non_manifold_edges",  "non_manifold_vertices",
    "open_boundary_edges",   "inconsistent_quads"};

std::vector<int64_t> first_problems(const hxs_mesh_t* mesh, hxs_problem kind, hxs_id limit) {
  hxs_id n = 0;
  check(hxs_mesh_copy_problems(mesh, kind, nullptr, 0, &n), "listing problems");
  std::vector<hxs_id> ids(static_cast<size_t>(n));
  if (n > 0) check(hxs_mesh_copy_problems(mesh, kind, ids.data(), n, &n), "listing problems");
  if (static_cast<hxs_id>(ids.size()) > limit) ids.resize(static_cast<size_t>(limit));
  return std::vector<int64_t>(ids.begin(), ids.end());
}

int run_info(const Args& args) {
  if (args.positional.size() != 1) throw UsageError{"info takes exactly one FILE"};
  const std::string& path = args.positional[0];
  MeshHandle mesh(read_mesh_or_throw(path, args));
  hxs_id nv = 0, nh = 0;
  check(hxs_mesh_num_vertices(mesh.get(), &nv), "counting");
  check(hxs_mesh_num_hexes(mesh.get(), &nh), "counting");
  double box[6];
  check(hxs_mesh_get_bounding_box(mesh.get(), box), "bounding box");
  hxs_validation_report r;
  hxs_validation_report_init(&r);
  check(hxs_mesh_validate(mesh.get(), &r), "validating " + path);
  size_t notes_size = 0;
  check(hxs_mesh_copy_read_notes(mesh.get(), nullptr, 0, &notes_size), "notes");
  std::string notes(notes_size, '\0');
  check(hxs_mesh_copy_read_notes(mesh.get(), &notes[0], notes_size, &notes_size), "notes");
  notes.resize(notes_size - 1);

  std::vector<std::string> problem_lines;
  Json problems;
  for (hxs_problem k = 0; k < HXS_PROBLEM_COUNT; ++k) {
    if (r.num_problems[k] == 0) continue;
    const auto first = first_problems(mesh.get(), k, 10);
    Json p;
    p.add("count", static_cast<int64_t>(r.num_problems[k])).add_array("first_ids", first);
    problems.add_raw(kProblemKeys[k], p.str());
    std::string line = std::to_string(r.num_problems[k]) + " " + hxs_problem_string(k) + (r.num_problems[k] > 1 ? "s" : "") + " (ids";
    for (int64_t id : first) line += " " + std::to_string(id);
    problem_lines.push_back(line + (r.num_problems[k] > 10 ? " ...)" : ")"));
  }

  if (args.json) {
    Json j;
    j.add("file", path).add("vertices", static_cast<int64_t>(nv)).add("hexes", static_cast<int64_t>(nh));
    j.add("edges", static_cast<int64_t>(r.num_edges)).add("quads", static_cast<int64_t>(r.num_quads));
    j.add("boundary_vertices", static_cast<int64_t>(r.num_boundary_vertices));
    j.add("boundary_edges", static_cast<int64_t>(r.num_boundary_edges));
    j.add("boundary_quads", static_cast<int64_t>(r.num_boundary_quads));
    j.add_array("bounding_box", std::vector<double>(box, box + 6));
    j.add("valid", r.valid != 0).add("valid_for_structure", r.valid_for_structure != 0);
    j.add("topology_checked", r.topology_checked != 0);
    j.add("euler_volume", static_cast<int64_t>(r.euler_volume));
    j.add("euler_boundary", static_cast<int64_t>(r.euler_boundary));
    j.add("boundary_components", static_cast<int64_t>(r.boundary_components));
    j.add("genus", static_cast<int64_t>(r.genus));
    j.add_raw("problems", problems.str());
    j.add("notes", notes);
    std::cout << j.str() << "\n";
    return kOk;
  }
  if (args.quiet) return kOk;
  std::cout << path << "\n"
            << "  vertices        " << nv << "\n"
            << "  hexes           " << nh << "\n"
            << "  edges / quads   " << r.num_edges << " / " << r.num_quads << "\n"
            << "  boundary        " << r.num_boundary_quads << " quads, " << r.num_boundary_edges << " edges, "
            << r.num_boundary_vertices << " vertices, " << r.boundary_components << " component(s)\n"
            << "  bounding box    [" << box[0] << ", " << box[3] << "] x [" << box[1] << ", " << box[4] << "] x ["
            << box[2] << ", " << box[5] << "]\n"
            << "  Euler χ         volume " << r.euler_volume << ", boundary " << r.euler_boundary << "\n"
            << "  genus           " << r.genus << "\n"
            << "  valid           " << (r.valid ? "yes" : "no") << "\n"
            << "  structure       " << (r.valid_for_structure ? "valid for structure" : "not valid for structure")
            << "\n";
  for (const std::string& line : problem_lines) std::cout << "    " << line << "\n";
  if (!notes.empty()) std::cout << "  notes\n    " << notes.substr(0, notes.size() - 1) << "\n";
  return kOk;
}

}  // namespace

extern const Command kInfoCommand = {
    "info", "counts, bounding box, validation, Euler characteristics, genus",
    "usage: hexstruct info FILE [--json] [--quiet]\n"
    "  Reads a hex mesh (.vtk, .vtu, .mesh, .ovm) and prints its counts, bounding box,\n"
    "  validation summary (problem kinds with their first ids), Euler characteristics and\n"
    "  boundary genus. 'valid for structure' is what `hexstruct structure` (and remesh,\n"
    "  optimize) accept; 'valid' adds no inverted or degenerate hex. --json prints one JSON\n"
    "  object with keys vertices, hexes, boundary_quads, genus, valid, valid_for_structure,\n"
    "  problems, ...\n",
    {}, {}, run_info};

}  // namespace cli
