// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct simplify IN OUT`: the simplest mesh of the removal sequence that passes the quality
// test after optimisation, written with its report.
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace cli {
namespace {

int64_t integer_option(const Args& args, const std::string& name, double low, double high) {
  const double v = number_option(args, name, 0);
  if (v < low || v > high || v != static_cast<double>(static_cast<int64_t>(v)))
    throw UsageError{"--" + name + " needs a whole number in [" + Json::number(low) + ", " + Json::number(high) + "]"};
  return static_cast<int64_t>(v);
}

std::string candidates_json(const hxs_simplify_report& r) {
  std::string out = "[";
  for (int32_t k = 0; k < r.num_candidates; ++k) {
    Json c;
    c.add("index", static_cast<int64_t>(r.candidate_index[k]))
        .add("components", static_cast<int64_t>(r.candidate_components[k]))
        .add("min_scaled_jacobian", r.candidate_min_scaled_jacobian[k])
        .add("hausdorff_relative", r.candidate_hausdorff_relative[k])
        .add("inverted", static_cast<int64_t>(r.candidate_inverted[k]))
        .add("passed", r.candidate_passed[k] != 0);
    out += (k ? "," : "") + c.str();
  }
  return out + "]";
}

int run_simplify(const Args& args) {
  if (args.positional.size() != 2) throw UsageError{"simplify takes IN and OUT"};
  const std::string &in = args.positional[0], &out = args.positional[1];
  if (args.has("target-components") && args.has("ratio")) throw UsageError{"give --target-components or --ratio, not both"};
  MeshHandle mesh(read_mesh_or_throw(in, args));
  bool quiet = args.quiet || args.json;
  hxs_simplify_options o;
  hxs_simplify_options_init(&o);
  o.min_scaled_jacobian = number_option(args, "min-sj", o.min_scaled_jacobian);
  o.max_boundary_distance = number_option(args, "max-distance", o.max_boundary_distance);
  if (args.has("target-components")) o.target_components = integer_option(args, "target-components", 1, 1e12);
  o.target_ratio = number_option(args, "ratio", o.target_ratio);
  if (args.has("max-valence")) o.max_valence = static_cast<int32_t>(integer_option(args, "max-valence", 1, 1e6));
  if (args.has("elements")) o.target_hexes = integer_option(args, "elements", 1, 1e12);
  if (args.has("max-removals")) o.max_removals = static_cast<int32_t>(integer_option(args, "max-removals", 1, 1e9));
  o.feature_angle_degrees = number_option(args, "feature-angle", o.feature_angle_degrees);
  o.features = args.has("no-features") ? 0 : 1;
  o.strict_features = args.has("strict-features") ? 1 : 0;
  o.time_limit_seconds = number_option(args, "time-limit", o.time_limit_seconds);
  if (args.has("seed")) o.seed = integer_option(args, "seed", 0, 9e15);
  o.threads = threads_option(args);
  o.progress = progress_line;
  o.user_data = &quiet;
  hxs_simplify_report r;
  hxs_simplify_report_init(&r);
  hxs_mesh_t* result = nullptr;
  const hxs_status status = hxs_simplify(mesh.get(), &o, &result, &r);
  MeshHandle owned(result);
  if (status == HXS_ERROR_NOT_CONVERGED) {
    std::cerr << "hexstruct: simplifying " << in << ": " << hxs_last_error() << "; nothing written\n";
    if (args.json) std::cout << Json().add("input", in).add("passed", false).add_raw("candidates", candidates_json(r)).str() << "\n";
    return kFailure;
  }
  check(status, "simplifying " + in);
  check(hxs_mesh_write(owned.get(), out.c_str(), nullptr), "writing " + out);
  if (args.json) {
    Json j;
    j.add("input", in).add("output", out).add("passed", true)
        .add("components_before", static_cast<int64_t>(r.components_before))
        .add("components_after", static_cast<int64_t>(r.components_after))
        .add("hexes_before", static_cast<int64_t>(r.hexes_before)).add("hexes", static_cast<int64_t>(r.hexes))
        .add("removals", static_cast<int64_t>(r.removals)).add("sheet_removals", static_cast<int64_t>(r.sheet_removals))
        .add("chord_removals", static_cast<int64_t>(r.chord_removals))
        .add("chosen_index", static_cast<int64_t>(r.chosen_index))
        .add("rejected_removals", static_cast<int64_t>(r.rejected_removals))
        .add("min_scaled_jacobian_before", r.min_scaled_jacobian_before)
        .add("avg_scaled_jacobian_before", r.avg_scaled_jacobian_before)
        .add("min_scaled_jacobian", r.min_scaled_jacobian).add("avg_scaled_jacobian", r.avg_scaled_jacobian)
        .add("hausdorff_relative", r.hausdorff_relative).add("stopped_by_limit", r.stopped_by_limit != 0)
        .add("seconds", r.seconds).add_raw("candidates", candidates_json(r));
    std::cout << j.str() << "\n";
  } else if (!args.quiet) {
    std::cout << "wrote " << out << " (" << r.hexes << " hexes)\n"
              << "base-complex      " << r.components_before << " -> " << r.components_after << " components\n"
              << "removals          " << r.removals << " (" << r.sheet_removals << " sheets, " << r.chord_removals
              << " chords), chosen " << r.chosen_index << " after " << r.num_candidates << " optimised candidates\n"
              << "scaled Jacobian   min " << r.min_scaled_jacobian_before << " -> " << r.min_scaled_jacobian << ", avg "
              << r.avg_scaled_jacobian_before << " -> " << r.avg_scaled_jacobian << "\n"
              << "boundary distance " << r.hausdorff_relative * 100.0 << " % of the diagonal\n"
              << "time              " << r.seconds << " s\n";
  }
  return kOk;
}

const std::string kSimplifyUsage =
    "usage: hexstruct simplify IN OUT [--min-sj X] [--max-distance D] [--target-components N | --ratio R]\n"
    "                          [--elements N] [--max-valence V] [--max-removals N] [--no-features]\n"
    "                          [--strict-features] [--feature-angle DEG] [--time-limit S] [--seed N]\n"
    "                          [--threads N] [--json]\n"
    "  Removes base-complex sheets and chords as long as the topology allows, then writes the simplest\n"
    "  mesh of that sequence that passes the test after optimisation: no inverted hex, min scaled\n"
    "  Jacobian above --min-sj (default 0), boundary distance at most --max-distance (fraction of\n"
    "  the bounding-box diagonal, default 0.01). --target-components / --ratio stop the removals\n"
    "  early; --elements sets the hex count of every state (default: as many as IN); --max-valence\n"
    "  relaxes the largest edge valence allowed (default: 1 + the input's); --strict-features never\n"
    "  merges two feature corners or curves; --time-limit bounds the removal phase. When no candidate\n"
    "  passes, nothing is written and the exit code is 1.\n";

}  // namespace

extern const Command kSimplifyCommand = {
    "simplify", "collapse base-complex sheets and chords: the simplest mesh passing the quality test",
    kSimplifyUsage.c_str(),
    {"min-sj", "max-distance", "target-components", "ratio", "elements", "max-valence", "max-removals",
     "feature-angle", "time-limit", "seed", "threads"},
    {"no-features", "strict-features"},
    run_simplify};

}  // namespace cli
