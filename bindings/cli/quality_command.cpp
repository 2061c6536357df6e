// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct quality FILE [--json] [--metric NAME] [--histogram] [--out FILE.vtk]`: the 19
// Verdict hex metrics and the 38 statistics of dissertation Table 3.1; per-hex values as cell
// data for ParaView; text histograms.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace cli {
namespace {

hxs_metric_info metric_info(hxs_metric m) {
  hxs_metric_info info;
  hxs_metric_info_init(&info);
  check(hxs_metric_get_info(m, &info), "metric info");
  return info;
}

hxs_statistic_info statistic_info(int32_t s) {
  hxs_statistic_info info;
  hxs_statistic_info_init(&info);
  check(hxs_statistic_get_info(s, &info), "statistic info");
  return info;
}

// The metrics to show: all, or the one --metric names (snake_case or vtkMeshQuality's name).
std::vector<hxs_metric> selected_metrics(const Args& args) {
  std::vector<hxs_metric> all;
  for (hxs_metric m = 0; m < HXS_METRIC_COUNT; ++m) all.push_back(m);
  if (!args.has("metric")) return all;
  const std::string name = args.get("metric");
  for (hxs_metric m : all) {
    const hxs_metric_info info = metric_info(m);
    if (name == info.name || name == info.vtk_name) return {m};
  }
  std::string known;
  for (hxs_metric m : all) known += std::string(m ? ", " : "") + metric_info(m).name;
  throw UsageError{"unknown metric '" + name + "'; known: " + known};
}

bool degenerate_value(double v) { return !std::isfinite(v) || std::fabs(v) >= 1e30; }

// Equal-width bins over the non-degenerate values (sentinels and NaN counted apart).
struct Histogram {
  double lower = 0, upper = 0;
  std::vector<int64_t> counts;
  int64_t degenerate = 0;
};

Histogram histogram(const double* values, int64_t n, int bins) {
  Histogram h;
  h.counts.assign(static_cast<size_t>(bins), 0);
  bool any = false;
  for (int64_t i = 0; i < n; ++i) {
    if (degenerate_value(values[i])) continue;
    h.lower = any ? std::min(h.lower, values[i]) : values[i];
    h.upper = any ? std::max(h.upper, values[i]) : values[i];
    any = true;
  }
  const double width = (h.upper - h.lower) / bins;
  for (int64_t i = 0; i < n; ++i) {
    if (degenerate_value(values[i])) {
      ++h.degenerate;
      continue;
    }
    int b = width > 0 ? static_cast<int>((values[i] - h.lower) / width) : 0;
    b = std::min(std::max(b, 0), bins - 1);
    ++h.counts[static_cast<size_t>(b)];
  }
  return h;
}

std::string fixed(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, std::fabs(v) >= 1e5 || (v != 0 && std::fabs(v) < 1e-3) ? "%.4g" : "%.4f", v);
  return buf;
}

std::string range_text(double lo, double hi) {
  auto end = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fixed(v); };
  return "[" + end(lo) + ", " + end(hi) + "]";
}

void print_histogram(const hxs_metric_info& info, const Histogram& h) {
  std::cout << "  " << info.name << "\n";
  const int64_t peak = h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
  const double width = (h.upper - h.lower) / static_cast<double>(h.counts.size());
  for (size_t b = 0; b < h.counts.size(); ++b) {
    const int bar =
        peak > 0 ? static_cast<int>(std::lround(40.0 * static_cast<double>(h.counts[b]) / static_cast<double>(peak)))
                 : 0;
    char line[96];
    std::snprintf(line, sizeof line, "    [%10s, %10s) %9lld ", fixed(h.lower + width * b).c_str(),
                  fixed(h.lower + width * (b + 1)).c_str(), static_cast<long long>(h.counts[b]));
    std::cout << line << std::string(static_cast<size_t>(bar), '#') << "\n";
  }
  if (h.degenerate > 0) std::cout << "    degenerate (1e30 or NaN): " << h.degenerate << "\n";
}

int run_quality(const Args& args) {
  if (args.positional.size() != 1) throw UsageError{"quality takes exactly one FILE"};
  const std::string& path = args.positional[0];
  if (args.has("out") && args.get("out").empty()) throw UsageError{"--out needs a file name"};
  const std::vector<hxs_metric> shown = selected_metrics(args);
  MeshHandle mesh(read_mesh_or_throw(path, args));

  bool quiet = args.quiet || args.json;
  hxs_quality_options options;
  hxs_quality_options_init(&options);
  options.threads = threads_option(args);
  options.progress = progress_line;
  options.user_data = &quiet;
  hxs_quality_report r;
  hxs_quality_report_init(&r);
  check(hxs_quality_evaluate(mesh.get(), &options, &r), "evaluating the quality of " + path);

  // Per-hex values (one more pass) only when a histogram or a file needs them.
  std::vector<double> per_hex;
  const bool want_histogram = args.has("histogram");
  if (want_histogram || args.has("out")) {
    options.progress = nullptr;
    options.use_reference_volume = 1;  // the same reference as the report, without recomputing it
    options.reference_volume = r.reference_volume;
    hxs_id n = 0;
    check(hxs_quality_copy_per_hex_all(mesh.get(), &options, nullptr, 0, &n), "per-hex values");
    per_hex.resize(static_cast<size_t>(n));
    if (n > 0) check(hxs_quality_copy_per_hex_all(mesh.get(), &options, per_hex.data(), n, &n), "per-hex values");
  }
  auto values = [&](hxs_metric m) {
    return per_hex.data() + static_cast<size_t>(m) * static_cast<size_t>(r.num_hexes);
  };

  if (args.has("out")) {
    std::vector<hxs_metric_info> infos;
    std::vector<hxs_data_array> arrays;
    for (hxs_metric m : shown) infos.push_back(metric_info(m));
    for (size_t k = 0; k < shown.size(); ++k)
      arrays.push_back({infos[k].name, 1, 1, r.num_hexes, values(shown[k]), HXS_DATA_FLOAT64, nullptr, nullptr});
    hxs_write_options wo;
    hxs_write_options_init(&wo);
    wo.arrays = arrays.data();
    wo.num_arrays = static_cast<hxs_id>(arrays.size());
    check(hxs_mesh_write(mesh.get(), args.get("out").c_str(), &wo), "writing " + args.get("out"));
  }

  if (args.json) {
    Json j, worst, degenerate, metrics, histograms;
    j.add("file", path).add("hexes", static_cast<int64_t>(r.num_hexes));
    for (int32_t s = 0; s < HXS_STATISTIC_COUNT; ++s) {
      const hxs_statistic_info info = statistic_info(s);
      j.add(info.key, r.statistics[s]);
      if (info.kind != HXS_STATISTIC_AVERAGE) worst.add(info.key, static_cast<int64_t>(r.statistic_hex[s]));
    }
    j.add("reference_volume", r.reference_volume);
    j.add_raw("worst_hex", worst.str());
    for (hxs_metric m = 0; m < HXS_METRIC_COUNT; ++m)
      degenerate.add(metric_info(m).name, static_cast<int64_t>(r.num_degenerate[m]));
    j.add_raw("degenerate", degenerate.str());
    for (hxs_metric m : shown) {
      const hxs_metric_info info = metric_info(m);
      Json one;
      one.add("min", r.min[m]).add("avg", r.mean[m]).add("max", r.max[m]);
      one.add("min_hex", static_cast<int64_t>(r.min_hex[m])).add("max_hex", static_cast<int64_t>(r.max_hex[m]));
      one.add("degenerate", static_cast<int64_t>(r.num_degenerate[m]));
      one.add("trend", info.trend > 0 ? "up" : "down");
      one.add_array("acceptable", std::vector<double>{info.acceptable_min, info.acceptable_max});
      metrics.add_raw(info.name, one.str());
      if (want_histogram) {
        const Histogram h = histogram(values(m), r.num_hexes, 10);
        Json hj;
        hj.add("lower", h.lower).add("upper", h.upper).add_array("counts", h.counts).add("degenerate", h.degenerate);
        histograms.add_raw(info.name, hj.str());
      }
    }
    j.add_raw("metrics", metrics.str());
    if (want_histogram) j.add_raw("histograms", histograms.str());
    if (args.has("out")) j.add("out", args.get("out"));
    std::cout << j.str() << "\n";
    return kOk;
  }
  if (args.quiet) return kOk;

  std::cout << path << ": " << r.num_hexes << " hexes, reference volume " << fixed(r.reference_volume) << "\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-24s %11s %11s %11s %10s %-16s %s\n", "metric", "min", "avg", "max", "worst hex",
                "acceptable", "degenerate");
  std::cout << line;
  for (hxs_metric m : shown) {
    const hxs_metric_info info = metric_info(m);
    const hxs_id worst = info.trend > 0 ? r.min_hex[m] : r.max_hex[m];
    std::snprintf(line, sizeof line, "  %-22s %s %11s %11s %11s %10lld %-16s %lld\n", info.name,
                  info.trend > 0 ? "\u2191" : "\u2193", fixed(r.min[m]).c_str(), fixed(r.mean[m]).c_str(),
                  fixed(r.max[m]).c_str(), static_cast<long long>(worst),
                  range_text(info.acceptable_min, info.acceptable_max).c_str(),
                  static_cast<long long>(r.num_degenerate[m]));
    std::cout << line;
  }
  if (want_histogram) {
    std::cout << "histograms (10 bins between the smallest and largest non-degenerate value)\n";
    for (hxs_metric m : shown) print_histogram(metric_info(m), histogram(values(m), r.num_hexes, 10));
  }
  if (args.has("out")) std::cout << "  wrote " << args.get("out") << "\n";
  return kOk;
}

}  // namespace

extern const Command kQualityCommand = {
    "quality",
    "the 19 Verdict hex metrics and the 38 statistics of Table 3.1",
    "usage: hexstruct quality FILE [--json] [--metric NAME] [--histogram] [--out FILE.vtk]\n"
    "                         [--threads N] [--quiet]\n"
    "  Evaluates the 19 Verdict hexahedron metrics on every hex (values as VTK's\n"
    "  vtkMeshQuality gives them, except the edge ratio, taken over all 12 edges) and prints\n"
    "  each metric's minimum, average, maximum, worst hex and Verdict's acceptable range.\n"
    "  --json prints one JSON object with the 38 statistics of Table 3.1 (min_diagonal,\n"
    "  avg_diagonal, ..., min_scaled_jacobian, ..., min_volume, max_volume), hexes,\n"
    "  reference_volume, worst_hex (the hex attaining each min/max statistic), degenerate\n"
    "  (hexes per metric with Verdict's 1e30 sentinel or a non-finite value) and metrics.\n"
    "  --metric NAME restricts the table, histograms and --out to one metric (e.g.\n"
    "  scaled_jacobian or ScaledJacobian). --histogram adds a 10-bin histogram per metric.\n"
    "  --out FILE.vtk writes the mesh with the per-hex values as cell data, one array per\n"
    "  metric named after it. --threads N uses N threads (0, the default: all cores); the\n"
    "  numbers do not depend on it.\n",
    {"metric", "out", "threads"},
    {"histogram"},
    run_quality};

}  // namespace cli
