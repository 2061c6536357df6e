// SPDX-License-Identifier: BSD-3-Clause
// What hxs_optimize, hxs_remesh and hxs_align share at the boundary: their optimisation and
// re-parameterisation options checked and converted, their quality report filled, and the refusal of inverted results.
#pragma once
#include <cstdint>
#include <string>

#include "guard.hpp"
#include "optimize/optimize_mesh.hpp"
#include "param/remesh.hpp"

namespace hxs::capi {

// The optimisation options the operations share, checked and converted.
template <class Options>
hxs::OptimizeOptions to_impl(const Options& o) {
  if (o.boundary < HXS_BOUNDARY_FIXED || o.boundary > HXS_BOUNDARY_SURFACE_FEATURES)
    hxs::capi::fail(hxs::ErrorCode::OutOfRange, "unknown boundary mode " + std::to_string(o.boundary));
  if (o.threads < 0)
    hxs::capi::fail(hxs::ErrorCode::InvalidArgument, "threads must be >= 0, not " + std::to_string(o.threads));
  if (o.accept_inverted != 0 && o.accept_inverted != 1)
    hxs::capi::fail(hxs::ErrorCode::InvalidArgument, "accept_inverted must be 0 or 1");
  hxs::OptimizeOptions out;
  out.boundary = static_cast<hxs::BoundaryMode>(o.boundary);
  out.feature_angle_degrees = o.feature_angle_degrees;
  out.max_iterations = o.max_iterations;
  out.time_limit_seconds = o.time_limit_seconds;
  out.threads = o.threads;
  out.progress = hxs::capi::to_progress(o.progress, o.user_data);
  return out;
}

// The re-parameterisation options of hxs_remesh and hxs_align (target_hexes, optimize and the
// optimisation fields), checked and converted.
template <class Options>
hxs::RemeshOptions to_remesh(const Options& o) {
  if (o.target_hexes < 0) hxs::capi::fail(hxs::ErrorCode::InvalidArgument, "target_hexes must be >= 0");
  if (o.optimize != 0 && o.optimize != 1) hxs::capi::fail(hxs::ErrorCode::InvalidArgument, "optimize must be 0 or 1");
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
  return ro;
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
inline void check_untangled(int64_t inverted, int32_t accept_inverted) {
  if (inverted > 0 && !accept_inverted)
    hxs::capi::fail(hxs::ErrorCode::NotConverged,
                    std::to_string(inverted) +
                        " hexes are still inverted (scaled Jacobian <= 0); set accept_inverted to take the mesh anyway");
}

}  // namespace hxs::capi
