// SPDX-License-Identifier: BSD-3-Clause
// hxs_align.
#include <memory>
#include <string>

#include "align/align_mesh.hpp"
#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "optimize_options.hpp"

using hxs::capi::fail;

extern "C" {

hxs_status hxs_align(const hxs_mesh_t* mesh, const hxs_align_options* options, hxs_mesh_t** out_mesh,
                     hxs_align_report* report) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    hxs::capi::require(out_mesh, "out_mesh");
    hxs::capi::check_report(report, "report");
    const hxs_align_options o = hxs::capi::read_options(options, hxs_align_options_init, "options");
    if (o.max_corrections < -1) fail(hxs::ErrorCode::InvalidArgument, "max_corrections must be -1 (no limit) or >= 0");
    if (!(o.max_boundary_distance >= 0)) fail(hxs::ErrorCode::InvalidArgument, "max_boundary_distance must be >= 0");
    // Alignment re-parameterises like remesh (on a few refined layers more): its estimate.
    hxs::MemoryBudget(o.memory_limit_bytes)
        .require(2.0 * hxs::MemoryEstimate::remesh(m.mesh.num_vertices(), m.mesh.num_hexes(), o.target_hexes),
                 "alignment");
    hxs::AlignOptions ao;
    ao.max_corrections = o.max_corrections;
    ao.seed = static_cast<uint64_t>(o.seed);
    ao.max_boundary_distance = o.max_boundary_distance;
    ao.remesh = hxs::capi::to_remesh(o);
    ao.progress = ao.remesh.progress;  // the whole operation's
    hxs::AlignResult r = hxs::align_mesh(m.mesh, ao);
    hxs_align_report out{};
    out.struct_size = sizeof(out);
    out.candidates = r.report.candidates;
    out.corrections = r.report.corrections;
    out.components_before = r.report.components_before;
    out.components_after = r.report.components_after;
    out.singular_edges_before = r.report.singular_edges_before;
    out.singular_edges_after = r.report.singular_edges_after;
    out.singularity_graph_unchanged = r.report.singularity_graph_unchanged ? 1 : 0;
    out.hexes = r.report.hexes;
    hxs::capi::fill_quality(r.report.quality, out);
    out.seconds = r.report.seconds;
    hxs::capi::write_report(report, out);
    hxs::capi::check_untangled(r.report.quality.inverted, o.accept_inverted);
    *out_mesh = std::make_unique<hxs_mesh_s>(std::move(r.mesh)).release();
  });
}

}  // extern "C"
