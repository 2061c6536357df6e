// SPDX-License-Identifier: BSD-3-Clause
#include "study/hex_statistics_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/metric_scale.hpp"

namespace hxs {
namespace {

constexpr int kPerHex = kNumHexMetrics + 1;  // the 19 values and the corner-Jacobian sum

struct Summary {
  double min, max, mean;
};

// One metric's min, max and mean over the hexes as evaluate_mesh_quality() forms them (see the
// header): the sum in its chunk/lane order, the extremes skipping NaN, ties to the first hex.
Summary summarise_values(const double* v, int64_t n) {
  double total = 0;
  for (int64_t start = 0; start < n; start += kQualityChunkHexes) {
    const int64_t end = std::min(n, start + kQualityChunkHexes);
    double lane[kHexBlockLanes] = {};
    int64_t first = start;
    for (; end - first >= kHexBlockLanes; first += kHexBlockLanes)
      for (int l = 0; l < kHexBlockLanes; ++l) lane[l] += v[first + l];
    double chunk = 0;
    for (double s : lane) chunk += s;
    double tail = 0;
    for (; first < end; ++first) tail += v[first];
    chunk += tail;
    total += chunk;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double lo = nan, hi = nan;
  int64_t h = 0;
  while (h < n && std::isnan(v[h])) ++h;
  if (h < n) {
    lo = hi = v[h];
    for (++h; h < n; ++h) {
      const double x = v[h];  // a NaN fails both comparisons
      if (x < lo) lo = x;
      if (x > hi) hi = x;
    }
  }
  return {lo, hi, total / static_cast<double>(n)};
}

HexStatisticsTracker::Statistics statistics_of(const QualityReport& r) {
  HexStatisticsTracker::Statistics s;
  for (int i = 0; i < kNumQualityStatistics; ++i) s[static_cast<size_t>(i)] = r.statistic(i);
  return s;
}

constexpr size_t index_of(HexMetric m) { return static_cast<size_t>(m); }

}  // namespace

HexStatisticsTracker::HexStatisticsTracker(const HexMesh& mesh)
    : mesh_(&mesh),
      num_hexes_(mesh.num_hexes()),
      value_(static_cast<size_t>(kNumHexMetrics * mesh.num_hexes())),
      det_sum_(static_cast<size_t>(mesh.num_hexes())),
      touched_(static_cast<size_t>(mesh.num_hexes()), 0),
      fresh_(static_cast<size_t>(mesh.num_hexes()), 0),
      listed_(static_cast<size_t>(mesh.num_hexes()), 0) {
  mesh.topology();
}

bool HexStatisticsTracker::evaluated_in_full(const std::vector<double>& xyz) {
  if (metric_scale_exponent(xyz.data(), xyz.size() / 3) == 0 && num_hexes_ > 0) return false;
  QualityOptions q;
  q.threads = 1;
  statistics_ = statistics_of(evaluate_mesh_quality(HexMesh(xyz, mesh_->hexes()), q));
  per_hex_valid_ = false;
  return true;
}

void HexStatisticsTracker::reset(const std::vector<double>& xyz) {
  undo_valid_ = false;
  if (evaluated_in_full(xyz)) return;
  std::vector<int64_t> all(static_cast<size_t>(num_hexes_));
  for (int64_t h = 0; h < num_hexes_; ++h) all[static_cast<size_t>(h)] = h;
  evaluate_hexes(xyz, all, false);
  undo_hexes_.clear();
  undo_values_.clear();
  per_hex_valid_ = true;
  summarise();
}

void HexStatisticsTracker::begin_update(bool most_hexes) {
  undo_valid_ = true;
  undo_per_hex_valid_ = per_hex_valid_;
  undo_statistics_ = statistics_;
  undo_hexes_.clear();
  undo_values_.clear();
  undo_all_ = most_hexes;
  if (most_hexes) undo_value_all_ = value_, undo_det_sum_all_ = det_sum_;
  if (++stamp_ == 0) {  // wrapped: clear the marks once
    for (auto* marks : {&touched_, &fresh_, &listed_}) std::fill(marks->begin(), marks->end(), 0u);
    stamp_ = 1;
  }
}

void HexStatisticsTracker::save_undo(size_t h) {
  if (undo_all_ || touched_[h] == stamp_) return;
  touched_[h] = stamp_;
  const size_t n = static_cast<size_t>(num_hexes_);
  undo_hexes_.push_back(static_cast<int64_t>(h));
  const size_t at = undo_values_.size();
  undo_values_.resize(at + kPerHex);
  double* old = &undo_values_[at];
  for (int m = 0; m < kNumHexMetrics; ++m) old[m] = value_[static_cast<size_t>(m) * n + h];
  old[kNumHexMetrics] = det_sum_[h];
}

void HexStatisticsTracker::set_hex(int64_t hex, const HexValueBlock& values, int lane) {
  const size_t h = static_cast<size_t>(hex), n = static_cast<size_t>(num_hexes_);
  save_undo(h);
  for (int m = 0; m < kNumHexMetrics; ++m) value_[static_cast<size_t>(m) * n + h] = values.value[m][lane];
  det_sum_[h] = values.det_sum[lane];
  fresh_[h] = stamp_;
}

void HexStatisticsTracker::forget_hex(int64_t hex) { fresh_[static_cast<size_t>(hex)] = 0; }

void HexStatisticsTracker::end_update(const std::vector<double>& xyz, const std::vector<int64_t>& moved) {
  if (evaluated_in_full(xyz)) return;
  // The hexes to evaluate, in ascending order: those of the moved vertices (all if the
  // per-hex values are stale) without values from set_hex().
  std::vector<int64_t> hexes;
  auto wanted = [&](size_t h) { return fresh_[h] != stamp_ && listed_[h] != stamp_; };
  if (!per_hex_valid_) {
    for (int64_t h = 0; h < num_hexes_; ++h)
      if (wanted(static_cast<size_t>(h))) hexes.push_back(h);
  } else {
    const HexTopology& topo = mesh_->topology();
    for (int64_t v : moved)
      for (HexId h : topo.vertex_hexes(VertexId(v)))
        if (wanted(static_cast<size_t>(h.value()))) listed_[static_cast<size_t>(h.value())] = stamp_, hexes.push_back(h.value());
    std::sort(hexes.begin(), hexes.end());
  }
  evaluate_hexes(xyz, hexes, true);
  per_hex_valid_ = true;
  summarise();
}

void HexStatisticsTracker::revert() {
  if (!undo_valid_) throw Error(ErrorCode::Internal, "HexStatisticsTracker::revert() without an update()");
  const size_t n = static_cast<size_t>(num_hexes_);
  if (undo_all_) value_.swap(undo_value_all_), det_sum_.swap(undo_det_sum_all_);
  for (size_t i = 0; i < undo_hexes_.size(); ++i) {
    const size_t h = static_cast<size_t>(undo_hexes_[i]);
    const double* old = &undo_values_[kPerHex * i];
    for (int m = 0; m < kNumHexMetrics; ++m) value_[static_cast<size_t>(m) * n + h] = old[m];
    det_sum_[h] = old[kNumHexMetrics];
  }
  // The size metrics of the other hexes still follow the reverted reference volume; every
  // summarise() recomputes them all, so only the statistics need restoring.
  per_hex_valid_ = undo_per_hex_valid_;
  statistics_ = undo_statistics_;
  undo_valid_ = false;
}

void HexStatisticsTracker::evaluate_hexes(const std::vector<double>& xyz, const std::vector<int64_t>& hexes,
                                          bool keep_undo) {
  const size_t n = static_cast<size_t>(num_hexes_);
  const int64_t* ids = mesh_->hexes().data();
  if (keep_undo)
    for (int64_t h : hexes) save_undo(static_cast<size_t>(h));
  HexCornerBlock block;
  HexValueBlock out;
  for (size_t first = 0; first < hexes.size(); first += kHexBlockLanes) {
    const int count = static_cast<int>(std::min<size_t>(kHexBlockLanes, hexes.size() - first));
    // As gather_hex_block(), for any hexes: unused lanes repeat the first (lanes are independent).
    for (int l = 0; l < kHexBlockLanes; ++l) {
      const int64_t* corner = ids + 8 * hexes[first + static_cast<size_t>(l < count ? l : 0)];
      for (int c = 0; c < 8; ++c) {
        const double* p = xyz.data() + 3 * corner[c];
        block.x[c][l] = p[0];
        block.y[c][l] = p[1];
        block.z[c][l] = p[2];
      }
    }
    // Reference determinant 0 as in evaluate_mesh_quality()'s first pass: the size metrics
    // are formed in summarise() once the reference volume is known.
    evaluate_hex_block(block, 0.0, out);
    for (int l = 0; l < count; ++l) {
      const size_t h = static_cast<size_t>(hexes[first + static_cast<size_t>(l)]);
      for (int m = 0; m < kNumHexMetrics; ++m) value_[static_cast<size_t>(m) * n + h] = out.value[m][l];
      det_sum_[h] = out.det_sum[l];
    }
  }
}

void HexStatisticsTracker::summarise() {
  const int64_t n = num_hexes_;
  const size_t un = static_cast<size_t>(n);
  double* v = value_.data();
  // The reference volume: the mean volume summed in hex order, as evaluate_mesh_quality().
  const double* volume = v + index_of(HexMetric::Volume) * un;
  double sum = 0;
  for (size_t h = 0; h < un; ++h) sum += volume[h];
  const double detw = verdict_reference_determinant(sum / static_cast<double>(n));
  const double* shape = v + index_of(HexMetric::Shape) * un;
  const double* shear = v + index_of(HexMetric::Shear) * un;
  double* size = v + index_of(HexMetric::RelativeSizeSquared) * un;
  double* shape_and_size = v + index_of(HexMetric::ShapeAndSize) * un;
  double* shear_and_size = v + index_of(HexMetric::ShearAndSize) * un;
  for (size_t h = 0; h < un; ++h) {
    const double s = verdict_relative_size_squared(det_sum_[h], detw);
    size[h] = s;
    shape_and_size[h] = verdict_clamp(s * shape[h]);
    shear_and_size[h] = verdict_clamp(shear[h] * s);
  }
  std::array<Summary, kNumHexMetrics> summary;
  for (int m = 0; m < kNumHexMetrics; ++m) summary[static_cast<size_t>(m)] = summarise_values(v + static_cast<size_t>(m) * un, n);
  for (int i = 0; i < kNumQualityStatistics; ++i) {
    const QualityStatisticInfo& info = quality_statistic_info(i);
    const Summary& s = summary[index_of(info.metric)];
    statistics_[static_cast<size_t>(i)] =
        info.kind == StatisticKind::Minimum ? s.min : info.kind == StatisticKind::Maximum ? s.max : s.mean;
  }
}

}  // namespace hxs
