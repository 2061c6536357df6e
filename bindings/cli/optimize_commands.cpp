// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct optimize IN OUT`, `hexstruct remesh IN OUT --elements N` and `hexstruct align IN
// OUT`: a new mesh written with its report; a mesh that keeps inverted hexes is written only
// with --force.
#include <cstdlib>
#include <iostream>
#include <string>

#include "cli.hpp"

namespace cli {
namespace {

// The number of base-complex components of a mesh, or -1 when its structure cannot be
// extracted (not manifold).
int64_t components_of(const hxs_mesh_t* mesh) {
  hxs_structure_t* s = nullptr;
  if (hxs_structure_extract(mesh, nullptr, &s) != HXS_OK) return -1;
  hxs_id n = -1;
  hxs_structure_num_components(s, &n);
  hxs_structure_destroy(s);
  return n;
}

template <class Options>
void common_options(const Args& args, Options& o, bool* quiet) {
  o.threads = threads_option(args);
  o.boundary = args.has("fix-boundary") ? HXS_BOUNDARY_FIXED
                                        : (args.has("no-features") ? HXS_BOUNDARY_SURFACE : HXS_BOUNDARY_SURFACE_FEATURES);
  o.feature_angle_degrees = number_option(args, "feature-angle", o.feature_angle_degrees);
  o.time_limit_seconds = number_option(args, "time-limit", o.time_limit_seconds);
  if (args.has("max-iterations")) o.max_iterations = static_cast<int32_t>(number_option(args, "max-iterations", 0));
  o.accept_inverted = args.has("force") ? 1 : 0;
  o.progress = progress_line;
  o.user_data = quiet;
}

// remesh and align: the optimisation options, --elements and --no-optimize.
template <class Options>
void remesh_options(const Args& args, Options& o, bool* quiet) {
  common_options(args, o, quiet);
  const double elements = number_option(args, "elements", 0);
  if (elements < 0 || elements > 1e12) throw UsageError{"--elements must be in [0, 1e12]"};
  o.target_hexes = static_cast<hxs_id>(elements);
  o.optimize = args.has("no-optimize") ? 0 : 1;
}

template <class Report>
void add_quality(Json& j, const Report& r) {
  j.add("min_scaled_jacobian_before", r.min_scaled_jacobian_before)
      .add("avg_scaled_jacobian_before", r.avg_scaled_jacobian_before)
      .add("inverted_before", static_cast<int64_t>(r.inverted_before))
      .add("min_scaled_jacobian", r.min_scaled_jacobian)
      .add("avg_scaled_jacobian", r.avg_scaled_jacobian)
      .add("inverted", static_cast<int64_t>(r.inverted))
      .add("hausdorff_relative", r.hausdorff_relative)
      .add("iterations", static_cast<int64_t>(r.iterations))
      .add("stopped_by_limit", r.stopped_by_limit != 0)
      .add("seconds", r.seconds);
}

template <class Report>
void print_quality(const Report& r) {
  std::cout << "scaled Jacobian   min " << r.min_scaled_jacobian_before << " -> " << r.min_scaled_jacobian << ", avg "
            << r.avg_scaled_jacobian_before << " -> " << r.avg_scaled_jacobian << "\n"
            << "inverted hexes    " << r.inverted_before << " -> " << r.inverted << "\n"
            << "boundary distance " << r.hausdorff_relative * 100.0 << " % of the diagonal\n"
            << "iterations        " << r.iterations << (r.stopped_by_limit ? " (stopped by the limit)" : "") << ", "
            << r.seconds << " s\n";
}

// Status of an operation that filled its report: NOT_CONVERGED becomes exit 1 naming the
// inverted count (no file written); other failures as usual.
int finish(hxs_status status, const std::string& what, int64_t inverted) {
  if (status == HXS_ERROR_NOT_CONVERGED) {
    std::cerr << "hexstruct: " << what << ": " << inverted
              << " hexes are still inverted; nothing written (--force writes the mesh anyway)\n";
    return kFailure;
  }
  check(status, what);
  return kOk;
}

int run_optimize(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"optimize takes IN and OUT"};
  const std::string &in = args.positional[0], &out = args.positional[1];
  MeshHandle mesh(read_mesh_or_throw(in, args));
  bool quiet = args.quiet || args.json;
  hxs_optimize_options o;
  hxs_optimize_options_init(&o);
  common_options(args, o, &quiet);
  hxs_optimize_report r;
  hxs_optimize_report_init(&r);
  hxs_mesh_t* result = nullptr;
  const hxs_status status = hxs_optimize(mesh.get(), &o, &result, &r);
  MeshHandle owned(result);
  if (const int code = finish(status, "optimising " + in, r.inverted)) return code;
  check(hxs_mesh_write(owned.get(), out.c_str(), nullptr), "writing " + out);
  hxs_id hexes = 0;
  check(hxs_mesh_num_hexes(owned.get(), &hexes), "counting");
  // The connectivity is the input's, so is the base-complex.
  const int64_t components = components_of(mesh.get());
  if (args.json) {
    Json j;
    j.add("input", in).add("output", out).add("hexes", static_cast<int64_t>(hexes))
        .add("components_before", components).add("components_after", components);
    add_quality(j, r);
    std::cout << j.str() << "\n";
  } else if (!args.quiet) {
    std::cout << "wrote " << out << " (" << hexes << " hexes)\n";
    print_quality(r);
  }
  return kOk;
}

int run_remesh(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"remesh takes IN and OUT"};
  const std::string &in = args.positional[0], &out = args.positional[1];
  MeshHandle mesh(read_mesh_or_throw(in, args));
  bool quiet = args.quiet || args.json;
  hxs_remesh_options o;
  hxs_remesh_options_init(&o);
  remesh_options(args, o, &quiet);
  hxs_remesh_report r;
  hxs_remesh_report_init(&r);
  hxs_mesh_t* result = nullptr;
  const hxs_status status = hxs_remesh(mesh.get(), &o, &result, &r);
  MeshHandle owned(result);
  if (const int code = finish(status, "remeshing " + in, r.inverted)) return code;
  check(hxs_mesh_write(owned.get(), out.c_str(), nullptr), "writing " + out);
  if (args.json) {
    Json j;
    j.add("input", in).add("output", out).add("target_hexes", static_cast<int64_t>(o.target_hexes))
        .add("hexes", static_cast<int64_t>(r.hexes)).add("components_before", static_cast<int64_t>(r.components_before))
        .add("components_after", static_cast<int64_t>(r.components_after));
    add_quality(j, r);
    std::cout << j.str() << "\n";
  } else if (!args.quiet) {
    std::cout << "wrote " << out << " (" << r.hexes << " hexes; base-complex components " << r.components_before
              << " -> " << r.components_after << ")\n";
    print_quality(r);
  }
  return kOk;
}

int run_align(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"align takes IN and OUT"};
  const std::string &in = args.positional[0], &out = args.positional[1];
  MeshHandle mesh(read_mesh_or_throw(in, args));
  bool quiet = args.quiet || args.json;
  hxs_align_options o;
  hxs_align_options_init(&o);
  remesh_options(args, o, &quiet);
  const double p = number_option(args, "max-corrections", -1);
  if (p < -1 || p > 1e12 || p != static_cast<double>(static_cast<int64_t>(p)))
    throw UsageError{"--max-corrections must be a whole number >= -1 (-1: no limit)"};
  o.max_corrections = static_cast<hxs_id>(p);
  o.seed = static_cast<int64_t>(number_option(args, "seed", 1));
  o.max_boundary_distance = number_option(args, "max-distance", o.max_boundary_distance);
  if (!(o.max_boundary_distance >= 0)) throw UsageError{"--max-distance must be >= 0"};
  hxs_align_report r;
  hxs_align_report_init(&r);
  hxs_mesh_t* result = nullptr;
  const hxs_status status = hxs_align(mesh.get(), &o, &result, &r);
  MeshHandle owned(result);
  if (const int code = finish(status, "aligning " + in, r.inverted)) return code;
  check(hxs_mesh_write(owned.get(), out.c_str(), nullptr), "writing " + out);
  const double ratio = r.components_before > 0 ? static_cast<double>(r.components_before - r.components_after) /
                                                      static_cast<double>(r.components_before)
                                               : 0.0;
  if (args.json) {
    Json j;
    j.add("input", in).add("output", out).add("target_hexes", static_cast<int64_t>(o.target_hexes))
        .add("hexes", static_cast<int64_t>(r.hexes)).add("candidates", static_cast<int64_t>(r.candidates))
        .add("corrections", static_cast<int64_t>(r.corrections))
        .add("components_before", static_cast<int64_t>(r.components_before))
        .add("components_after", static_cast<int64_t>(r.components_after)).add("alignment_ratio", ratio)
        .add("singular_edges_before", static_cast<int64_t>(r.singular_edges_before))
        .add("singular_edges_after", static_cast<int64_t>(r.singular_edges_after))
        .add("singularity_graph_unchanged", r.singularity_graph_unchanged != 0);
    add_quality(j, r);
    std::cout << j.str() << "\n";
  } else if (!args.quiet) {
    std::cout << "wrote " << out << " (" << r.hexes << " hexes)\n"
              << "misalignments     " << r.corrections << " corrected of " << r.candidates << " candidates\n"
              << "components        " << r.components_before << " -> " << r.components_after << " (alignment ratio "
              << ratio << ")\n"
              << "singular edges    " << r.singular_edges_before << " -> " << r.singular_edges_after
              << (r.singularity_graph_unchanged ? " (same singularity graph)" : " (the singularity graph CHANGED)") << "\n";
    print_quality(r);
  }
  return kOk;
}

const std::string kBoundaryHelp =
    "  Boundary vertices slide on the input surface; feature-curve vertices (sharp edges,\n"
    "  dihedral angle above --feature-angle DEG, default 35) along their curve; corners stay.\n"
    "  --fix-boundary keeps every boundary vertex; --no-features lets all slide on the surface.\n"
    "  --max-iterations N and --time-limit S bound the optimisation; --threads N (0 = all cores).\n"
    "  A mesh that keeps inverted hexes is written only with --force (else exit 1).\n";

// Defined before the commands below, which point into them (same translation unit: initialised
// in order).
const std::string kOptimizeUsage =
    "usage: hexstruct optimize IN OUT [--fix-boundary | --no-features] [--feature-angle DEG]\n"
    "                          [--max-iterations N] [--time-limit S] [--threads N] [--force] [--json]\n" +
    kBoundaryHelp;
const std::string kRemeshUsage =
    "usage: hexstruct remesh IN OUT [--elements N] [--no-optimize] [--fix-boundary | --no-features]\n"
    "                        [--feature-angle DEG] [--max-iterations N] [--time-limit S] [--threads N]\n"
    "                        [--force] [--json]\n"
    "  --elements N: about N hexes (default: as many as IN), one layer count per base-complex sheet;\n"
    "  --no-optimize returns the re-sampled mesh as laid.\n" +
    kBoundaryHelp;

const std::string kAlignUsage =
    "usage: hexstruct align IN OUT [--max-corrections P] [--elements N] [--max-distance D] [--seed S]\n"
    "                       [--no-optimize]\n"
    "                       [--fix-boundary | --no-features] [--feature-angle DEG] [--max-iterations N]\n"
    "                       [--time-limit S] [--threads N] [--force] [--json]\n"
    "  Removes misalignment candidates (sheets of components between misaligned singular edges) by\n"
    "  zig-zag face sheets, keeping the singularity graph, then re-parameterises to about N hexes\n"
    "  (--elements, default: as many as IN) and optimises. --max-corrections P stops after P\n"
    "  corrections (default -1: until none is left); a correction that takes the boundary more than\n"
    "  D (default 0.01; 0: no limit) times the diagonal from the input surface is not made; --seed\n"
    "  picks among equally good configurations.\n" +
    kBoundaryHelp;

}  // namespace

extern const Command kAlignCommand = {
    "align", "fewer components by aligning misaligned singularities (same singularity graph)",
    kAlignUsage.c_str(),
    {"max-corrections", "elements", "max-distance", "seed", "feature-angle", "max-iterations", "time-limit", "threads"},
    {"no-optimize", "fix-boundary", "no-features", "force"},
    run_align};

extern const Command kOptimizeCommand = {
    "optimize", "untangle and improve a hex mesh, its boundary kept on its surface",
    kOptimizeUsage.c_str(),
    {"feature-angle", "max-iterations", "time-limit", "threads"},
    {"fix-boundary", "no-features", "force"},
    run_optimize};

extern const Command kRemeshCommand = {
    "remesh", "change a structured mesh's resolution, keeping its base-complex",
    kRemeshUsage.c_str(),
    {"elements", "feature-angle", "max-iterations", "time-limit", "threads"},
    {"no-optimize", "fix-boundary", "no-features", "force"},
    run_remesh};

}  // namespace cli
