// SPDX-License-Identifier: BSD-3-Clause
// hxs_optimize and hxs_remesh.
#include <memory>
#include <string>

#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "optimize_options.hpp"
#include "optimize/optimize_mesh.hpp"
#include "param/remesh.hpp"

using hxs::capi::check_untangled;
using hxs::capi::fail;
using hxs::capi::fill_quality;
using hxs::capi::to_impl;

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
    const hxs::RemeshOptions ro = hxs::capi::to_remesh(o);
    hxs::MemoryBudget(o.memory_limit_bytes)
        .require(hxs::MemoryEstimate::remesh(m.mesh.num_vertices(), m.mesh.num_hexes(), o.target_hexes), "remeshing");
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
