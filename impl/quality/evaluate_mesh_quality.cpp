// SPDX-License-Identifier: BSD-3-Clause
#include "quality/evaluate_mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/huge_page_allocator.hpp"
#include "quality/evaluate_hex_metrics.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/metric_scale.hpp"
#include "core/parallel_chunks.hpp"
#include "quality/quality_statistic.hpp"

namespace hxs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One metric over one chunk. Extremes keep the first hex attaining them (strict comparisons,
// ties to the smaller hex), so combining chunks in order gives the first hex of the mesh.
struct Partial {
  double min = kInf, max = -kInf, sum = 0;
  int64_t min_hex = -1, max_hex = -1;
  int64_t degenerate = 0;

  void take_min(double v, int64_t hex) {
    if (hex >= 0 && (min_hex < 0 || v < min || (v == min && hex < min_hex))) min = v, min_hex = hex;
  }
  void take_max(double v, int64_t hex) {
    if (hex >= 0 && (max_hex < 0 || v > max || (v == max && hex < max_hex))) max = v, max_hex = hex;
  }
  void merge(const Partial& o) {
    sum += o.sum;
    degenerate += o.degenerate;
    take_min(o.min, o.min_hex);
    take_max(o.max, o.max_hex);
  }
};

using ChunkPartials = std::array<Partial, kNumHexMetrics>;

// The lane statistics of a chunk's full blocks, into its partials (lanes in order).
void merge_lanes(const HexLaneStatistics& lanes, const bool (&use)[kNumHexMetrics], ChunkPartials& p) {
  for (int m = 0; m < kNumHexMetrics; ++m) {
    if (!use[m]) continue;
    Partial& q = p[static_cast<size_t>(m)];
    for (int l = 0; l < kHexBlockLanes; ++l) {
      q.sum += lanes.sum[m][l];
      q.degenerate += static_cast<int64_t>(lanes.degenerate[m][l]);
      q.take_min(lanes.min[m][l], static_cast<int64_t>(lanes.min_hex[m][l]));
      q.take_max(lanes.max[m][l], static_cast<int64_t>(lanes.max_hex[m][l]));
    }
  }
}

uint32_t mask_of(const bool (&use)[kNumHexMetrics]) {
  uint32_t mask = 0;
  for (int m = 0; m < kNumHexMetrics; ++m) mask |= use[m] ? 1u << m : 0u;
  return mask;
}

// Accumulates the first `count` lanes of a block (hexes first..first+count-1), for the metrics
// with use[m]: full blocks into the lane partials, a partial block straight into `tail`.
void add_values(const HexValueBlock& b, int64_t first, int count, const bool (&use)[kNumHexMetrics],
                HexLaneStatistics& lanes, ChunkPartials& tail) {
  if (count == kHexBlockLanes) {
    accumulate_hex_block(b, first, mask_of(use), lanes);
    return;
  }
  for (int m = 0; m < kNumHexMetrics; ++m) {
    if (!use[m]) continue;
    Partial& q = tail[static_cast<size_t>(m)];
    for (int l = 0; l < count; ++l) {
      const double v = b.value[m][l];
      q.sum += v;
      q.degenerate += is_degenerate_value(static_cast<HexMetric>(m), v, b.frobenius_sentinel[l] != 0.0);
      if (!std::isnan(v)) q.take_min(v, first + l), q.take_max(v, first + l);
    }
  }
}

// A chunk's statistics: its full blocks (lane partials), then its partial block, in that order
// so that the sums are always added alike.
void finish_chunk(const HexLaneStatistics& lanes, const ChunkPartials& tail, const bool (&use)[kNumHexMetrics],
                  ChunkPartials& out) {
  merge_lanes(lanes, use, out);
  for (int m = 0; m < kNumHexMetrics; ++m)
    if (use[m]) out[static_cast<size_t>(m)].merge(tail[static_cast<size_t>(m)]);
}

bool is_size_metric(int m) {
  return m == static_cast<int>(HexMetric::RelativeSizeSquared) || m == static_cast<int>(HexMetric::ShapeAndSize) ||
         m == static_cast<int>(HexMetric::ShearAndSize);
}

}  // namespace

double QualityReport::statistic(int index) const {
  const QualityStatisticInfo& info = quality_statistic_info(index);
  const MetricSummary& s = summary(info.metric);
  switch (info.kind) {
    case StatisticKind::Minimum:
      return s.min;
    case StatisticKind::Maximum:
      return s.max;
    case StatisticKind::Average:
      return s.mean;
  }
  return s.mean;
}

HexId QualityReport::statistic_hex(int index) const {
  const QualityStatisticInfo& info = quality_statistic_info(index);
  const MetricSummary& s = summary(info.metric);
  switch (info.kind) {
    case StatisticKind::Minimum:
      return s.min_hex;
    case StatisticKind::Maximum:
      return s.max_hex;
    case StatisticKind::Average:
      return HexId::invalid();
  }
  return HexId::invalid();
}

QualityReport evaluate_mesh_quality(const HexMesh& mesh, const QualityOptions& options) {
  QualityReport report;
  const int64_t n = mesh.num_hexes();
  report.num_hexes = n;
  if (n == 0) {
    report.reference_volume = options.reference_volume.value_or(0.0);
    return report;
  }
  bool sizeless[kNumHexMetrics], sized[kNumHexMetrics];
  for (int m = 0; m < kNumHexMetrics; ++m) sized[m] = is_size_metric(m), sizeless[m] = !sized[m];

  // One read of the corners: every metric but the three size metrics, whose reference (the
  // mean volume) is known only at the end; for those keep the few values they need.
  // One block, not zeroed (the pass writes every entry) and on huge pages where the system
  // offers them: zeroing and page faults of 32 bytes per hex cost more than the pass's stores.
  const size_t un = static_cast<size_t>(n), bytes = 4 * un * sizeof(double);
  const std::unique_ptr<double, std::function<void(double*)>> kept(static_cast<double*>(allocate_large_block(bytes)),
                                                                   [bytes](double* p) { free_large_block(p, bytes); });
  double* const volume = options.reference_volume ? nullptr : kept.get();
  double* const det_sum = kept.get() + un;
  double* const shape = kept.get() + 2 * un;
  double* const shear = kept.get() + 3 * un;
  const int64_t chunks = (n + kQualityChunkHexes - 1) / kQualityChunkHexes;
  const int exponent = metric_scale_exponent(mesh);  // 0 for ordinary meshes (metric_scale.hpp)
  std::vector<ChunkPartials> partials(static_cast<size_t>(chunks));
  const Progress pass1 = options.progress.slice(0.0, 0.95), pass2 = options.progress.slice(0.95, 1.0);
  parallel_chunks(chunks, options.threads, pass1, "hex metrics", [&](int64_t chunk) {
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    HexCornerBlock block;
    HexValueBlock values;
    HexLaneStatistics lanes;
    ChunkPartials tail;
    for (int64_t first = chunk * kQualityChunkHexes; first < end; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<int64_t>(kHexBlockLanes, end - first));
      gather_hex_block(mesh, first, count, block);
      if (exponent != 0) scale_hex_block(block, exponent);
      evaluate_hex_block(block, 0.0, values);
      for (int l = 0; l < count; ++l) {  // (the volumes of the reference stay scaled)
        const size_t h = static_cast<size_t>(first + l);
        if (volume) volume[h] = values.value[static_cast<int>(HexMetric::Volume)][l];
        det_sum[h] = values.det_sum[l];
        shape[h] = values.value[static_cast<int>(HexMetric::Shape)][l];
        shear[h] = values.value[static_cast<int>(HexMetric::Shear)][l];
      }
      unscale_hex_block(values, exponent);
      add_values(values, first, count, sizeless, lanes, tail);
    }
    finish_chunk(lanes, tail, sizeless, partials[static_cast<size_t>(chunk)]);
  });

  // The reference: the mean volume summed in hex order, as vtkMeshQuality does.
  double scaled_reference = 0;
  if (options.reference_volume) {
    report.reference_volume = *options.reference_volume;
    scaled_reference = std::ldexp(*options.reference_volume, 3 * exponent);
  } else {
    double sum = 0;
    for (size_t h = 0; h < un; ++h) sum += volume[h];
    scaled_reference = sum / static_cast<double>(n);
    report.reference_volume = unscale_metric(scaled_reference, 3, exponent);
  }
  const double detw = verdict_reference_determinant(scaled_reference);
  parallel_chunks(chunks, options.threads, pass2, "size metrics", [&](int64_t chunk) {
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    HexValueBlock values;
    for (double& f : values.frobenius_sentinel) f = 0;
    HexLaneStatistics lanes;
    ChunkPartials tail;
    for (int64_t first = chunk * kQualityChunkHexes; first < end; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<int64_t>(kHexBlockLanes, end - first));
      for (int l = 0; l < count; ++l) {
        const size_t h = static_cast<size_t>(first + l);
        const double size = verdict_relative_size_squared(det_sum[h], detw);
        values.value[static_cast<int>(HexMetric::RelativeSizeSquared)][l] = size;
        values.value[static_cast<int>(HexMetric::ShapeAndSize)][l] = verdict_clamp(size * shape[h]);
        values.value[static_cast<int>(HexMetric::ShearAndSize)][l] = verdict_clamp(shear[h] * size);
      }
      add_values(values, first, count, sized, lanes, tail);
    }
    finish_chunk(lanes, tail, sized, partials[static_cast<size_t>(chunk)]);
  });

  ChunkPartials total;
  for (const ChunkPartials& p : partials)
    for (int m = 0; m < kNumHexMetrics; ++m) total[static_cast<size_t>(m)].merge(p[static_cast<size_t>(m)]);
  for (int m = 0; m < kNumHexMetrics; ++m) {
    const Partial& t = total[static_cast<size_t>(m)];
    MetricSummary& s = report.metrics[static_cast<size_t>(m)];
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Only infinities on one side (e.g. every value +inf): that side's extreme is the other's.
    const int64_t min_hex = t.min_hex >= 0 ? t.min_hex : t.max_hex, max_hex = t.max_hex >= 0 ? t.max_hex : t.min_hex;
    s.min = t.min_hex >= 0 ? t.min : t.max_hex >= 0 ? t.max : nan;
    s.max = t.max_hex >= 0 ? t.max : t.min_hex >= 0 ? t.min : nan;
    s.min_hex = HexId(min_hex);
    s.max_hex = HexId(max_hex);
    s.mean = t.sum / static_cast<double>(n);
    s.num_degenerate = t.degenerate;
  }
  return report;
}

}  // namespace hxs
