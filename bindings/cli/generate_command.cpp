// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct generate SURFACE OUT [--min P --max P | --min-ids F --max-ids F] [--slices N]
// [--resolution U,V,W | --elements N] [--json]`: sweep hex-meshing (libhexstruct_generate).
// P is "x,y,z" or "x,y,z,radius"; F a text file of 0-based surface vertex ids. Built without
// the generate library, the command reports UNSUPPORTED.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#ifdef HXS_CLI_HAVE_GENERATE
#include "hexstruct/generate.h"
#endif

namespace cli {
namespace {

std::vector<double> numbers(const std::string& text, const char* what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw UsageError{std::string(what) + ": '" + text + "' is not a list of numbers"};
    values.push_back(v);
  }
  return values;
}

#ifdef HXS_CLI_HAVE_GENERATE
// "x,y,z[,radius];x,y,z[,radius];...": the points, 3 per entry; the radius of the last entry
// that gives one applies to all (the C API has one radius per end).
std::vector<double> points(const std::string& text, const char* what, double& radius) {
  std::vector<double> xyz;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const std::vector<double> p = numbers(item, what);
    if (p.size() != 3 && p.size() != 4) throw UsageError{std::string(what) + " takes x,y,z or x,y,z,radius (several separated by ';')"};
    xyz.insert(xyz.end(), p.begin(), p.begin() + 3);
    if (p.size() == 4) radius = p[3];
  }
  if (xyz.empty()) throw UsageError{std::string(what) + " needs a point"};
  return xyz;
}

std::vector<hxs_id> read_ids(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError{"cannot read vertex id file " + path};
  std::vector<hxs_id> ids;
  long long id = 0;
  while (in >> id) ids.push_back(id);
  if (!in.eof()) throw UsageError{path + ": not a list of integer vertex ids"};
  if (ids.empty()) throw UsageError{path + ": no vertex ids"};
  return ids;
}

class SurfaceHandle {
 public:
  SurfaceHandle() = default;
  SurfaceHandle(const SurfaceHandle&) = delete;
  SurfaceHandle& operator=(const SurfaceHandle&) = delete;
  ~SurfaceHandle() { hxs_surface_destroy(surface_); }
  hxs_surface_t** out() { return &surface_; }
  const hxs_surface_t* get() const { return surface_; }

 private:
  hxs_surface_t* surface_ = nullptr;
};
#endif

int run_generate(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"generate takes SURFACE and OUT"};
  if (args.has("min") != args.has("max") || args.has("min-ids") != args.has("max-ids"))
    throw UsageError{"give --min with --max, or --min-ids with --max-ids"};
  if (args.has("min") && args.has("min-ids")) throw UsageError{"--min/--max and --min-ids/--max-ids exclude each other"};
  if (args.has("resolution") && args.has("elements")) throw UsageError{"--resolution and --elements exclude each other"};
#ifndef HXS_CLI_HAVE_GENERATE
  std::cerr << "hexstruct generate: built without libhexstruct_generate (TetGen and CGAL) ("
            << hxs_status_string(HXS_ERROR_UNSUPPORTED) << ")\n";
  return kBadInput;
#else
  const std::string& in_path = args.positional[0];
  const std::string& out_path = args.positional[1];
  hxs_generate_options o;
  hxs_generate_options_init(&o);
  std::vector<double> min_point, max_point;
  std::vector<hxs_id> min_ids, max_ids;
  double min_radius = 0, max_radius = 0;
  if (args.has("min")) {
    min_point = points(args.get("min"), "--min", min_radius);
    max_point = points(args.get("max"), "--max", max_radius);
    o.min_points = min_point.data(), o.num_min_points = static_cast<hxs_id>(min_point.size() / 3), o.min_radius = min_radius;
    o.max_points = max_point.data(), o.num_max_points = static_cast<hxs_id>(max_point.size() / 3), o.max_radius = max_radius;
  }
  if (args.has("min-ids")) {
    min_ids = read_ids(args.get("min-ids"));
    max_ids = read_ids(args.get("max-ids"));
    o.min_vertex_ids = min_ids.data(), o.num_min_vertex_ids = static_cast<hxs_id>(min_ids.size());
    o.max_vertex_ids = max_ids.data(), o.num_max_vertex_ids = static_cast<hxs_id>(max_ids.size());
  }
  if (args.has("slices")) {
    const std::vector<double> n = numbers(args.get("slices"), "--slices");
    if (n.size() != 1 || n[0] < 3 || n[0] != static_cast<double>(static_cast<hxs_id>(n[0])))
      throw UsageError{"--slices takes an integer >= 3"};
    o.slices = static_cast<hxs_id>(n[0]);
  }
  if (args.has("resolution")) {
    const std::vector<double> r = numbers(args.get("resolution"), "--resolution");
    if (r.size() != 3) throw UsageError{"--resolution takes U,V,W"};
    for (int d = 0; d < 3; ++d) {
      if (r[d] < 1 || r[d] != static_cast<double>(static_cast<hxs_id>(r[d]))) throw UsageError{"--resolution takes positive integers"};
      o.resolution[d] = static_cast<hxs_id>(r[d]);
    }
  }
  if (args.has("elements")) {
    const std::vector<double> n = numbers(args.get("elements"), "--elements");
    if (n.size() != 1 || n[0] < 10) throw UsageError{"--elements takes an integer >= 10"};
    o.target_hexes = static_cast<hxs_id>(n[0]);
  }
  if (args.has("edge")) {
    const std::vector<double> e = numbers(args.get("edge"), "--edge");
    if (e.size() != 1) throw UsageError{"--edge takes one fraction of the diagonal"};
    o.edge_fraction = e[0];
  }
  if (args.has("interior-edge")) {
    const std::vector<double> e = numbers(args.get("interior-edge"), "--interior-edge");
    if (e.size() != 1) throw UsageError{"--interior-edge takes one fraction of the diagonal"};
    o.interior_edge_fraction = e[0];
  }
  if (args.has("padding")) {
    const std::string& p = args.get("padding");
    if (p == "auto") o.padding = -1;
    else if (p == "on") o.padding = 1;
    else if (p == "off") o.padding = 0;
    else throw UsageError{"--padding takes auto, on or off"};
  }
  o.threads = threads_option(args);
  bool quiet = args.quiet || args.json;
  o.progress = progress_line;
  o.user_data = &quiet;
  SurfaceHandle surface;
  check(hxs_surface_read(in_path.c_str(), surface.out()), "reading " + in_path);
  hxs_generate_report report;
  hxs_generate_report_init(&report);
  hxs_mesh_t* raw = nullptr;
  const hxs_status status = hxs_generate_sweep(surface.get(), &o, &raw, &report);
  if (status != HXS_OK) {
    std::cerr << "hexstruct: generating from " << in_path << ": " << hxs_last_error() << " ("
              << hxs_status_string(status) << ")\n";
    return status == HXS_ERROR_INVALID_MESH || status == HXS_ERROR_UNSUPPORTED || status == HXS_ERROR_INVALID_ARGUMENT ||
                   status == HXS_ERROR_OUT_OF_RANGE
               ? kBadInput
               : kFailure;
  }
  MeshHandle mesh(raw);
  check(hxs_mesh_write(mesh.get(), out_path.c_str(), nullptr), "writing " + out_path);
  if (args.json) {
    Json j;
    j.add("hexes", static_cast<int64_t>(report.hexes))
        .add("components", static_cast<int64_t>(report.components))
        .add("min_scaled_jacobian", report.min_scaled_jacobian)
        .add("avg_scaled_jacobian", report.avg_scaled_jacobian)
        .add("hausdorff_relative", report.hausdorff_relative)
        .add("seconds", report.seconds)
        .add("tets", static_cast<int64_t>(report.num_tets))
        .add("slices", static_cast<int64_t>(report.num_slices))
        .add("saddles", static_cast<int64_t>(report.num_saddles))
        .add("padded", report.padded != 0)
        .add("junctions", static_cast<int64_t>(report.junctions))
        .add("tubes", static_cast<int64_t>(report.tubes))
        .add("medial_axis_slices", static_cast<int64_t>(report.medial_axis_slices))
        .add("distance_field_layers", static_cast<int64_t>(report.distance_field_layers))
        .add_array("resolution", std::vector<int64_t>{report.resolution[0], report.resolution[1], report.resolution[2]})
        .add_array("seconds_per_stage",
                   std::vector<double>{report.seconds_tetrahedralize, report.seconds_harmonic, report.seconds_slicing,
                                       report.seconds_corners, report.seconds_parameterize, report.seconds_smoothing,
                                       report.seconds_checks});
    std::cout << j.str() << "\n";
  } else {
    std::cout << out_path << ": " << report.hexes << " hexes, " << report.components << " components, scaled Jacobian min "
              << report.min_scaled_jacobian << " avg " << report.avg_scaled_jacobian << ", boundary distance "
              << report.hausdorff_relative << " of the diagonal, " << report.seconds << " s\n";
  }
  return kOk;
#endif
}

}  // namespace

extern const Command kGenerateCommand = {
    "generate", "hex-mesh a closed surface by sweeping along a harmonic field",
    "usage: hexstruct generate SURFACE OUT [--min P --max P | --min-ids F --max-ids F] [--slices N]\n"
    "                          [--resolution U,V,W | --elements N] [--edge FRACTION]\n"
    "                          [--interior-edge FRACTION] [--padding auto|on|off] [--json]\n"
    "  SURFACE  closed triangle surface (OFF, OBJ, STL, PLY); OUT hex mesh (.vtk, .mesh, ...)\n"
    "  --min P, --max P      where the sweep starts and ends: x,y,z or x,y,z,radius, several\n"
    "                        separated by ';' (e.g. both ear tips of a bunny)\n"
    "  --min-ids F, --max-ids F  files of 0-based surface vertex ids\n"
    "                        (default: the two ends of the principal axis)\n"
    "  --slices N            level sets, ends included (default 120)\n"
    "  --resolution U,V,W    cells across (U, V) and along (W); or --elements N (default 8000)\n"
    "  --threads N           for the checks and the optimiser (default 0 = all cores)\n"
    "  --edge FRACTION       TetGen edge at the surface as a fraction of the bounding-box\n"
    "                        diagonal (default 0.005, as in the dissertation)\n"
    "  --interior-edge FRACTION  the edge grows inwards up to this (default 0.02; <= --edge:\n"
    "                        uniform)\n"
    "  --padding auto|on|off one hex layer over the boundary (default auto: where an end\n"
    "                        region's rim is smooth)\n"
    "  --json                hexes, components, min/avg scaled Jacobian, hausdorff_relative, seconds\n"
    "Needs libhexstruct_generate (TetGen AGPL-3, CGAL GPL-3); otherwise reports unsupported.\n",
    {"min", "max", "min-ids", "max-ids", "slices", "resolution", "elements", "edge", "interior-edge", "padding",
     "threads"},
    {},
    run_generate};

}  // namespace cli
