// SPDX-License-Identifier: BSD-3-Clause
// hxs_simplify.
#include <algorithm>
#include <memory>
#include <string>

#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "simplify/simplify_mesh.hpp"

using hxs::capi::fail;

namespace {

hxs::SimplifyOptions to_impl(const hxs_simplify_options& o) {
  auto flag = [](int32_t v, const char* name) {
    if (v != 0 && v != 1) fail(hxs::ErrorCode::InvalidArgument, std::string(name) + " must be 0 or 1");
    return v != 0;
  };
  if (o.threads < 0) fail(hxs::ErrorCode::InvalidArgument, "threads must be >= 0, not " + std::to_string(o.threads));
  if (!(o.feature_angle_degrees > 0 && o.feature_angle_degrees < 180))
    fail(hxs::ErrorCode::InvalidArgument, "feature_angle_degrees must lie in (0, 180)");
  hxs::SimplifyOptions s;
  s.min_scaled_jacobian = o.min_scaled_jacobian;
  s.max_boundary_distance = o.max_boundary_distance;
  s.target_components = o.target_components;
  s.target_ratio = o.target_ratio;
  s.max_valence = o.max_valence;
  s.target_hexes = o.target_hexes;
  s.features = flag(o.features, "features");
  s.feature_angle_degrees = o.feature_angle_degrees;
  s.strict_features = flag(o.strict_features, "strict_features");
  s.max_removals = o.max_removals;
  s.max_candidates_per_step = o.max_candidates_per_step;
  s.optimize_iterations = o.optimize_iterations;
  s.optimize_time_limit_seconds = o.optimize_time_limit_seconds;
  s.time_limit_seconds = o.time_limit_seconds;
  s.memory_budget_bytes = o.memory_budget_bytes;
  s.seed = static_cast<uint64_t>(o.seed);
  s.threads = o.threads;
  s.progress = hxs::capi::to_progress(o.progress, o.user_data);
  return s;  // ranges of the rest are checked by simplify_mesh
}

void fill(const hxs::SimplifyReport& r, hxs_simplify_report& out) {
  out.components_before = r.components_before;
  out.components_after = r.components_after;
  out.hexes_before = r.hexes_before;
  out.hexes = r.hexes;
  out.removals = r.removals;
  out.sheet_removals = r.sheet_removals;
  out.chord_removals = r.chord_removals;
  out.chosen_index = r.chosen_index;
  out.rejected_removals = r.rejected_removals;
  out.min_scaled_jacobian_before = r.min_scaled_jacobian_before;
  out.avg_scaled_jacobian_before = r.avg_scaled_jacobian_before;
  out.min_scaled_jacobian = r.min_scaled_jacobian;
  out.avg_scaled_jacobian = r.avg_scaled_jacobian;
  out.hausdorff_relative = r.hausdorff_relative;
  out.seconds = r.seconds;
  out.stopped_by_limit = r.stopped_by_limit ? 1 : 0;
  const size_t n = std::min<size_t>(r.candidates.size(), HXS_SIMPLIFY_CANDIDATE_CAPACITY);
  out.num_candidates = static_cast<int32_t>(n);
  for (size_t k = 0; k < n; ++k) {
    const hxs::SimplifyCandidate& c = r.candidates[k];
    out.candidate_index[k] = c.index;
    out.candidate_components[k] = c.components;
    out.candidate_min_scaled_jacobian[k] = c.min_scaled_jacobian;
    out.candidate_hausdorff_relative[k] = c.hausdorff_relative;
    out.candidate_inverted[k] = c.inverted;
    out.candidate_passed[k] = c.passed ? 1 : 0;
  }
}

}  // namespace

extern "C" {

hxs_status hxs_simplify(const hxs_mesh_t* mesh, const hxs_simplify_options* options, hxs_mesh_t** out_mesh,
                        hxs_simplify_report* report) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    hxs::capi::require(out_mesh, "out_mesh");
    hxs::capi::check_report(report, "report");
    const hxs_simplify_options o = hxs::capi::read_options(options, hxs_simplify_options_init, "options");
    hxs::SimplifyOptions s = to_impl(o);
    if (o.memory_limit_bytes > 0) {
      // The working set first; the stored sequence gets what it leaves (at least two states).
      const int64_t target = o.target_hexes > 0 ? o.target_hexes : m.mesh.num_hexes();
      const double working = hxs::MemoryEstimate::simplify_working(m.mesh.num_vertices(), m.mesh.num_hexes(), target);
      const double state = hxs::MemoryEstimate::simplify_state(target);
      hxs::MemoryBudget(o.memory_limit_bytes).require(working + 2 * state, "simplification");
      const double left = static_cast<double>(o.memory_limit_bytes) - working;
      const double budget = s.memory_budget_bytes > 0 ? static_cast<double>(s.memory_budget_bytes) : double(int64_t(1) << 30);
      s.memory_budget_bytes = static_cast<int64_t>(std::min(budget, left));
    }
    hxs::SimplifyResult r = hxs::simplify_mesh(m.mesh, s);
    hxs_simplify_report out{};
    out.struct_size = sizeof(out);
    fill(r.report, out);
    hxs::capi::write_report(report, out);
    if (!r.report.passed) {
      std::string why = "no candidate passed the quality test";
      if (!r.report.candidates.empty()) why += " (the last tried: " + r.report.candidates.back().reason + ")";
      fail(hxs::ErrorCode::NotConverged, why);
    }
    *out_mesh = std::make_unique<hxs_mesh_s>(std::move(r.mesh)).release();
  });
}

}  // extern "C"
