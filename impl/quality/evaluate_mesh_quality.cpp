// SPDX-License-Identifier: BSD-3-Clause
#include "quality/evaluate_mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "quality/evaluate_hex_metrics.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/mean_hex_volume.hpp"
#include "quality/parallel_chunks.hpp"
#include "quality/quality_statistic.hpp"

namespace hxs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One metric over one chunk. Extremes keep the first hex attaining them (strict comparisons,
// hexes in order), so combining chunks in order gives the first hex of the whole mesh.
struct Partial {
  double min = kInf, max = -kInf, sum = 0;
  int64_t min_hex = -1, max_hex = -1;
  int64_t degenerate = 0;

  void add(double v, int64_t hex, bool degenerate_value) {
    sum += v;
    degenerate += degenerate_value ? 1 : 0;
    if (std::isnan(v)) return;
    if (v < min || min_hex < 0) min = v, min_hex = hex;
    if (v > max || max_hex < 0) max = v, max_hex = hex;
  }
  void merge(const Partial& o) {
    sum += o.sum;
    degenerate += o.degenerate;
    if (o.min_hex >= 0 && (min_hex < 0 || o.min < min)) min = o.min, min_hex = o.min_hex;
    if (o.max_hex >= 0 && (max_hex < 0 || o.max > max)) max = o.max, max_hex = o.max_hex;
  }
};

using ChunkPartials = std::array<Partial, kNumHexMetrics>;

}  // namespace

double QualityReport::statistic(int index) const {
  const QualityStatisticInfo& info = quality_statistic_info(index);
  const MetricSummary& s = summary(info.metric);
  switch (info.kind) {
    case StatisticKind::Minimum: return s.min;
    case StatisticKind::Maximum: return s.max;
    case StatisticKind::Average: return s.mean;
  }
  return s.mean;
}

HexId QualityReport::statistic_hex(int index) const {
  const QualityStatisticInfo& info = quality_statistic_info(index);
  const MetricSummary& s = summary(info.metric);
  switch (info.kind) {
    case StatisticKind::Minimum: return s.min_hex;
    case StatisticKind::Maximum: return s.max_hex;
    case StatisticKind::Average: return HexId::invalid();
  }
  return HexId::invalid();
}

QualityReport evaluate_mesh_quality(const HexMesh& mesh, const QualityOptions& options) {
  QualityReport report;
  const int64_t n = mesh.num_hexes();
  report.num_hexes = n;
  // The volume pass is light: a tenth of the progress range.
  const Progress volumes = progress_range(options.progress, 0.0, 0.1);
  const Progress metrics = progress_range(options.progress, options.reference_volume ? 0.0 : 0.1, 1.0);
  report.reference_volume =
      options.reference_volume ? *options.reference_volume : mean_hex_volume(mesh, options.threads, volumes);
  if (n == 0) return report;
  const double detw = verdict_reference_determinant(report.reference_volume);

  const int64_t chunks = (n + kQualityChunkHexes - 1) / kQualityChunkHexes;
  std::vector<ChunkPartials> partials(static_cast<size_t>(chunks));
  parallel_chunks(chunks, options.threads, metrics, "hex metrics", [&](int64_t chunk) {
    ChunkPartials& p = partials[static_cast<size_t>(chunk)];
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    HexCornerBlock block;
    HexValueBlock values;
    for (int64_t first = chunk * kQualityChunkHexes; first < end; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<int64_t>(kHexBlockLanes, end - first));
      gather_hex_block(mesh, first, count, block);
      evaluate_hex_block(block, detw, values);
      for (int m = 0; m < kNumHexMetrics; ++m) {
        const HexMetric metric = static_cast<HexMetric>(m);
        for (int l = 0; l < count; ++l) {
          const double v = values.value[m][l];
          p[static_cast<size_t>(m)].add(v, first + l,
                                        is_degenerate_value(metric, v, values.frobenius_sentinel[l] != 0.0));
        }
      }
    }
  });

  ChunkPartials total;
  for (const ChunkPartials& p : partials)
    for (int m = 0; m < kNumHexMetrics; ++m) total[static_cast<size_t>(m)].merge(p[static_cast<size_t>(m)]);
  for (int m = 0; m < kNumHexMetrics; ++m) {
    const Partial& t = total[static_cast<size_t>(m)];
    MetricSummary& s = report.metrics[static_cast<size_t>(m)];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.min = t.min_hex >= 0 ? t.min : nan;
    s.max = t.max_hex >= 0 ? t.max : nan;
    s.min_hex = HexId(t.min_hex);
    s.max_hex = HexId(t.max_hex);
    s.mean = t.sum / static_cast<double>(n);
    s.num_degenerate = t.degenerate;
  }
  return report;
}

}  // namespace hxs
