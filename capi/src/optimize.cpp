// SPDX-License-Identifier: BSD-3-Clause
// hxs_optimize and hxs_remesh.
#include <memory>
#include <string>

#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "optimize/optimize_mesh.hpp"
#include "param/remesh.hpp"

using hxs::capi::fail;

namespace {

// The options both operations share, checked and converted.
template <class Options>
hxs::OptimizeOptions to_impl(const Options& o) {
  if (o.boundary < HXS_BOUNDARY_FIXED || o.boundary > HXS_BOUNDARY_SURFACE_FEATURES)
    fail(hxs::ErrorCode::OutOfRange, "unknown boundary mode " + std::to_string(o.boundary));
  if (o.threads < 0) fail(hxs::ErrorCode::InvalidArgument, "threads must be >= 0, not " + std::to_string(o.threads));
  if (o.accept_inverted != 0 && o.accept_inverted != 1)
    fail(hxs::ErrorCode::InvalidArgument, "accept_inverted must be 0 or 1");
  hxs::OptimizeOptions out;
  out.boundary = static_cast<hxs::BoundaryMode>(o.boundary);
  out.feature_angle_degrees = o.feature_angle_degrees;
  out.max_iterations = o.max_iterations;
  out.time_limit_seconds = o.time_limit_seconds;
  out.threads = o.threads;
  out.progress = hxs::capi::to_progress(o.progress, o.user_data);
  return out;
}

template <class Report>
void fill_quality(const hxs::OptimizeReport& r, Report& out) {
  out.min_scaled_jacobian_before = r.min_scaled_jacobian_before;
  out.avg_scaled_jacobian_before = r.avg_scaled_jacobian_before;
  out.inverted_before = r.inverted_before;
  out.min_scaled_jacobian = r.min_scaled_jacobian;
  out.avg_scaled_jacobian = r.avg_scaled_jacobian;
  out.inverted = r.inverted;
  out.hausdorff_relative = r.hausdorff_relative;
  out.iterations = r.iterations;
  out.seconds = r.seconds;
  out.stopped_by_limit = r.stopped_by_limit ? 1 : 0;
}

// Never hand back an inverted mesh as success: NOT_CONVERGED unless the caller accepts it.
void check_untangled(int64_t inverted, int32_t accept_inverted) {
  if (inverted > 0 && !accept_inverted)
    fail(hxs::ErrorCode::NotConverged, std::to_string(inverted) +
                                           " hexes are still inverted (scaled Jacobian <= 0); set accept_inverted to "
                                           "take the mesh anyway");
}

}  // namespace

extern "C" {

hxs_status hxs_optimize(const hxs_mesh_t* mesh, const hxs_optimize_options* options, hxs_mesh_t** out_mesh,
                        hxs_optimize_report* report) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    hxs::capi::require(out_mesh, "out_mesh");
    hxs::capi::check_report(report, "report");
    const hxs_optimize_options o = hxs::capi::read_options(options, hxs_optimize_options_init, "options");
    hxs::MemoryBudget(o.memory_limit_bytes)
        .require(hxs::MemoryEstimate::optimize(m.mesh.num_vertices(), m.mesh.num_hexes()), "optimisation");
    hxs::OptimizeResult r = hxs::optimize_mesh(m.mesh, to_impl(o));
    hxs_optimize_report out{};
    out.struct_size = sizeof(out);
    fill_quality(r.report, out);
    hxs::capi::write_report(report, out);
    check_untangled(r.report.inverted, o.accept_inverted);
    auto handle = std::make_unique<hxs_mesh_s>(std::move(r.mesh));
    handle->arrays = m.arrays;  // same vertices and hexes: the data still applies
    *out_mesh = handle.release();
  });
}

hxs_status hxs_remesh(const hxs_mesh_t* mesh, const hxs_remesh_options* options, hxs_mesh_t** out_mesh,
                      hxs_remesh_report* report) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    hxs::capi::require(out_mesh, "out_mesh");
    hxs::capi::check_report(report, "report");
    const hxs_remesh_options o = hxs::capi::read_options(options, hxs_remesh_options_init, "options");
    if (o.target_hexes < 0) fail(hxs::ErrorCode::InvalidArgument, "target_hexes must be >= 0");
    if (o.optimize != 0 && o.optimize != 1) fail(hxs::ErrorCode::InvalidArgument, "optimize must be 0 or 1");
    hxs::MemoryBudget(o.memory_limit_bytes)
        .require(hxs::MemoryEstimate::remesh(m.mesh.num_vertices(), m.mesh.num_hexes(), o.target_hexes), "remeshing");
    const hxs::OptimizeOptions shared = to_impl(o);
    hxs::RemeshOptions ro;
    ro.target_hexes = o.target_hexes;
    ro.optimize = o.optimize != 0;
    ro.boundary = shared.boundary;
    ro.feature_angle_degrees = shared.feature_angle_degrees;
    ro.max_iterations = shared.max_iterations;
    ro.time_limit_seconds = shared.time_limit_seconds;
    ro.threads = shared.threads;
    ro.progress = shared.progress;
    hxs::RemeshResult r = hxs::remesh(m.mesh, ro);
    hxs_remesh_report out{};
    out.struct_size = sizeof(out);
    out.hexes = r.report.hexes;
    out.components_before = r.report.components_before;
    out.components_after = r.report.components_after;
    fill_quality(r.report.quality, out);
    out.seconds = r.report.seconds;
    hxs::capi::write_report(report, out);
    check_untangled(r.report.quality.inverted, o.accept_inverted);
    *out_mesh = std::make_unique<hxs_mesh_s>(std::move(r.mesh)).release();
  });
}

}  // extern "C"
