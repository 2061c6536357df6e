// SPDX-License-Identifier: BSD-3-Clause
// hxs_quality_*, hxs_metric_*, hxs_statistic_*: the Verdict metrics and Table 3.1 statistics.
#include <algorithm>
#include <iterator>
#include <string>
#include <vector>

#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "quality/evaluate_hex_metrics.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "quality/quality_statistic.hpp"

static_assert(HXS_METRIC_COUNT == hxs::kNumHexMetrics, "metric ids");
static_assert(HXS_STATISTIC_COUNT == hxs::kNumQualityStatistics, "statistic ids");

using hxs::ErrorCode;
using hxs::capi::fail;
using hxs::capi::require;

namespace {

// The options, checked, with the memory budget applied to a pass over `hexes` hexes returning
// `per_hex_values` values.
hxs::QualityOptions to_impl(const hxs_quality_options* given, int64_t hexes, int64_t per_hex_values) {
  const hxs_quality_options o = hxs::capi::read_options(given, hxs_quality_options_init, "options");
  hxs::MemoryBudget(o.memory_limit_bytes).require(hxs::MemoryEstimate::quality(hexes, per_hex_values), "quality evaluation");
  if (o.threads < 0)
    fail(ErrorCode::InvalidArgument, "options.threads is negative (" + std::to_string(o.threads) + ")");
  hxs::QualityOptions q;
  q.threads = o.threads;
  q.progress = hxs::capi::to_progress(o.progress, o.user_data);
  if (o.use_reference_volume) q.reference_volume = o.reference_volume;
  return q;
}

hxs::HexMetric to_metric(hxs_metric metric) {
  hxs::hex_metric_info(static_cast<hxs::HexMetric>(metric));  // throws OutOfRange if unknown
  return static_cast<hxs::HexMetric>(metric);
}

// The size query needs no evaluation; the values are computed before anything is written, so
// a cancelled or failed call leaves the buffer untouched.
void per_hex(const hxs_mesh_t* mesh, const std::vector<hxs::HexMetric>& metrics, const hxs_quality_options* options,
             double* out_values, hxs_id capacity, hxs_id* out_required) {
  const hxs::HexMesh& m = hxs::capi::deref(mesh).mesh;
  const size_t count = metrics.size() * static_cast<size_t>(m.num_hexes());
  const hxs::QualityOptions q = to_impl(options, m.num_hexes(), static_cast<int64_t>(count));
  if (!out_values || capacity < 0 || static_cast<size_t>(capacity) < count) {
    const double* none = nullptr;
    hxs::capi::copy_out(none, count, out_values, capacity, out_required);
    return;
  }
  const std::vector<double> values = hxs::evaluate_per_hex_metrics(m, metrics, q);
  hxs::capi::copy_out(values.data(), values.size(), out_values, capacity, out_required);
}

}  // namespace

extern "C" {

hxs_status hxs_metric_get_info(hxs_metric metric, hxs_metric_info* out_info) {
  return hxs::capi::guarded([&] {
    hxs::capi::check_report(out_info, "out_info");
    const hxs::HexMetricInfo& i = hxs::hex_metric_info(to_metric(metric));
    hxs_metric_info o{};
    o.struct_size = sizeof(o);
    o.name = i.name;
    o.title = i.title;
    o.vtk_name = i.vtk_name;
    o.trend = i.trend;
    o.length_dimension = i.length_dimension;
    o.range_min = i.table_range.lower, o.range_max = i.table_range.upper;
    o.bounds_min = i.table_bounds.lower, o.bounds_max = i.table_bounds.upper;
    o.acceptable_min = i.acceptable.lower, o.acceptable_max = i.acceptable.upper;
    o.normal_min = i.normal.lower, o.normal_max = i.normal.upper;
    o.full_min = i.full.lower, o.full_max = i.full.upper;
    o.unit_cube_value = i.unit_cube_value;
    o.worst_statistic = 2 * metric;  // Table 3.1: statistic 2m is the worst value of metric m,
    o.average_statistic = 2 * metric + 1;  // 2m+1 its average
    hxs::capi::write_report(out_info, o);
  });
}

hxs_status hxs_statistic_get_info(hxs_statistic statistic, hxs_statistic_info* out_info) {
  return hxs::capi::guarded([&] {
    hxs::capi::check_report(out_info, "out_info");
    const hxs::QualityStatisticInfo& i = hxs::quality_statistic_info(statistic);
    hxs_statistic_info o{};
    o.struct_size = sizeof(o);
    o.key = i.key;
    o.title = i.title;
    o.metric = static_cast<hxs_metric>(i.metric);
    o.kind = static_cast<hxs_statistic_kind>(i.kind);
    o.trend = i.trend;
    hxs::capi::write_report(out_info, o);
  });
}


hxs_status hxs_quality_evaluate(const hxs_mesh_t* mesh, const hxs_quality_options* options,
                                     hxs_quality_report* report) {
  return hxs::capi::guarded([&] {
    const hxs::HexMesh& m = hxs::capi::deref(mesh).mesh;
    hxs::capi::check_report(report, "report");
    const hxs::QualityReport r = hxs::evaluate_mesh_quality(m, to_impl(options, m.num_hexes(), 0));
    hxs_quality_report out{};
    out.struct_size = sizeof(out);
    // Entries past the counts hold no hex (0 values, HXS_ID_INVALID ids).
    std::fill(std::begin(out.min_hex), std::end(out.min_hex), HXS_ID_INVALID);
    std::fill(std::begin(out.max_hex), std::end(out.max_hex), HXS_ID_INVALID);
    std::fill(std::begin(out.statistic_hex), std::end(out.statistic_hex), HXS_ID_INVALID);
    out.num_hexes = r.num_hexes;
    out.reference_volume = r.reference_volume;
    for (int k = 0; k < HXS_METRIC_COUNT; ++k) {
      const hxs::MetricSummary& s = r.metrics[static_cast<size_t>(k)];
      out.min[k] = s.min, out.max[k] = s.max, out.mean[k] = s.mean;
      out.min_hex[k] = s.min_hex.value(), out.max_hex[k] = s.max_hex.value();
      out.num_degenerate[k] = s.num_degenerate;
    }
    for (int k = 0; k < HXS_STATISTIC_COUNT; ++k) {
      out.statistics[k] = r.statistic(k);
      out.statistic_hex[k] = r.statistic_hex(k).value();
    }
    hxs::capi::write_report(report, out);
  });
}

hxs_status hxs_quality_copy_per_hex(const hxs_mesh_t* mesh, hxs_metric metric, const hxs_quality_options* options,
                                    double* out_values, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] { per_hex(mesh, {to_metric(metric)}, options, out_values, capacity, out_required); });
}

hxs_status hxs_quality_copy_per_hex_all(const hxs_mesh_t* mesh, const hxs_quality_options* options, double* out_values,
                                   hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    std::vector<hxs::HexMetric> all;
    for (int k = 0; k < HXS_METRIC_COUNT; ++k) all.push_back(static_cast<hxs::HexMetric>(k));
    per_hex(mesh, all, options, out_values, capacity, out_required);
  });
}

hxs_status hxs_quality_hex_metrics(const double* corners, double reference_volume, double* out_values) {
  return hxs::capi::guarded([&] {
    require(corners, "corners");
    require(out_values, "out_values");
    hxs::HexCorners c;
    for (int k = 0; k < 8; ++k)
      for (int d = 0; d < 3; ++d) c[static_cast<size_t>(k)][static_cast<size_t>(d)] = corners[3 * k + d];
    const hxs::HexMetricValues v = hxs::evaluate_hex_metrics(c, reference_volume);
    for (int k = 0; k < HXS_METRIC_COUNT; ++k) out_values[k] = v.value[static_cast<size_t>(k)];
  });
}

}  // extern "C"
