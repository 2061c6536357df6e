// SPDX-License-Identifier: BSD-3-Clause
#include "quality/evaluate_mesh_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.hpp"
#include "fixtures/bad_mesh_fixtures.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "quality/evaluate_hex_metrics.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "quality/mean_hex_volume.hpp"
#include "quality/quality_statistic.hpp"

namespace hxs {
namespace {

std::vector<HexMetric> all_metrics() {
  std::vector<HexMetric> m;
  for (int k = 0; k < kNumHexMetrics; ++k) m.push_back(static_cast<HexMetric>(k));
  return m;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const QualityReport& a, const QualityReport& b) {
  EXPECT_EQ(a.num_hexes, b.num_hexes);
  EXPECT_TRUE(same_bits(a.reference_volume, b.reference_volume));
  for (int m = 0; m < kNumHexMetrics; ++m) {
    const MetricSummary &x = a.metrics[static_cast<size_t>(m)], &y = b.metrics[static_cast<size_t>(m)];
    EXPECT_TRUE(same_bits(x.min, y.min) && same_bits(x.max, y.max) && same_bits(x.mean, y.mean)) << m;
    EXPECT_EQ(x.min_hex, y.min_hex);
    EXPECT_EQ(x.max_hex, y.max_hex);
    EXPECT_EQ(x.num_degenerate, y.num_degenerate);
  }
}

// A perturbed 30^3 grid: 27000 hexes, several chunks of work.
const HexMesh& big_grid() {
  static const HexMesh mesh = fixtures::grid(30, 30, 30, 0.3, 5);
  return mesh;
}

TEST(EvaluateMeshQuality, BitForBitTheSameForAnyThreadCount) {
  QualityOptions one;
  one.threads = 1;
  const QualityReport base = evaluate_mesh_quality(big_grid(), one);
  for (int threads : {2, 3, 7, 0}) {
    QualityOptions o;
    o.threads = threads;
    expect_identical(evaluate_mesh_quality(big_grid(), o), base);
    const std::vector<double> a = evaluate_per_hex_metrics(big_grid(), all_metrics(), one);
    const std::vector<double> b = evaluate_per_hex_metrics(big_grid(), all_metrics(), o);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0) << threads;
  }
}

TEST(EvaluateMeshQuality, SummariesAreThoseOfThePerHexValues) {
  const HexMesh& mesh = big_grid();
  const QualityReport r = evaluate_mesh_quality(mesh);
  const int64_t n = mesh.num_hexes();
  ASSERT_EQ(r.num_hexes, n);
  const std::vector<double> values = evaluate_per_hex_metrics(mesh, all_metrics());
  for (int m = 0; m < kNumHexMetrics; ++m) {
    const double* v = values.data() + m * n;
    int64_t lo = 0, hi = 0;
    double sum = 0;
    for (int64_t h = 0; h < n; ++h) {
      sum += v[h];
      if (v[h] < v[lo]) lo = h;
      if (v[h] > v[hi]) hi = h;
    }
    const MetricSummary& s = r.metrics[static_cast<size_t>(m)];
    EXPECT_EQ(s.min, v[lo]) << m;
    EXPECT_EQ(s.max, v[hi]) << m;
    EXPECT_EQ(s.min_hex, HexId(lo)) << m;
    EXPECT_EQ(s.max_hex, HexId(hi)) << m;
    EXPECT_NEAR(s.mean, sum / static_cast<double>(n), 1e-13 * std::fabs(sum / static_cast<double>(n)) + 1e-300);
  }
  double volume_sum = 0;
  for (int64_t h = 0; h < n; ++h) volume_sum += values[static_cast<size_t>(int(HexMetric::Volume) * n + h)];
  EXPECT_EQ(r.reference_volume, volume_sum / static_cast<double>(n));  // hex order, as VTK sums
  EXPECT_EQ(mean_hex_volume(mesh, 3), r.reference_volume);
}

TEST(EvaluateMeshQuality, StatisticsPickMinimumMaximumOrAverage) {
  const QualityReport r = evaluate_mesh_quality(fixtures::grid(4, 3, 2, 0.2));
  for (int i = 0; i < kNumQualityStatistics; ++i) {
    const QualityStatisticInfo& info = quality_statistic_info(i);
    const MetricSummary& s = r.summary(info.metric);
    switch (info.kind) {
      case StatisticKind::Minimum:
        EXPECT_EQ(r.statistic(i), s.min);
        EXPECT_EQ(r.statistic_hex(i), s.min_hex);
        break;
      case StatisticKind::Maximum:
        EXPECT_EQ(r.statistic(i), s.max);
        EXPECT_EQ(r.statistic_hex(i), s.max_hex);
        break;
      case StatisticKind::Average:
        EXPECT_EQ(r.statistic(i), s.mean);
        EXPECT_FALSE(r.statistic_hex(i).valid());
        break;
    }
  }
}

TEST(EvaluateMeshQuality, CountsDegenerateHexes) {
  // Two unit cubes side by side, then one with a collapsed edge.
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1,
                             1, 1, 1, 0, 1, 1, 2, 0, 0, 2, 1, 0, 2, 0, 1, 2, 1, 1};
  std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7, 1, 8, 9, 2, 5, 10, 11, 6, 1, 8, 9, 2, 5, 10, 9, 6};
  const QualityReport r = evaluate_mesh_quality(HexMesh(xyz, hexes));
  ASSERT_EQ(r.num_hexes, 3);
  EXPECT_EQ(r.summary(HexMetric::ScaledJacobian).num_degenerate, 1);
  EXPECT_EQ(r.summary(HexMetric::ScaledJacobian).max_hex, HexId(2));  // its sentinel is the maximum
  EXPECT_EQ(r.summary(HexMetric::ScaledJacobian).min, 1.0);
  EXPECT_EQ(r.summary(HexMetric::EdgeRatio).num_degenerate, 1);
  EXPECT_EQ(r.summary(HexMetric::AspectFrobenius).num_degenerate, 1);
  EXPECT_EQ(r.summary(HexMetric::MeanAspectFrobenius).num_degenerate, 1);
  EXPECT_EQ(r.summary(HexMetric::Oddy).num_degenerate, 1);
  EXPECT_EQ(r.summary(HexMetric::Shear).num_degenerate, 0);  // 0 is a legal (worst) shear
  EXPECT_EQ(r.summary(HexMetric::Shear).min_hex, HexId(2));
  EXPECT_EQ(r.summary(HexMetric::Volume).num_degenerate, 0);
}

TEST(EvaluateMeshQuality, EmptyMeshHasZeroStatistics) {
  const QualityReport r = evaluate_mesh_quality(HexMesh({}, {}));
  EXPECT_EQ(r.num_hexes, 0);
  EXPECT_EQ(r.reference_volume, 0);
  for (const MetricSummary& s : r.metrics) {
    EXPECT_EQ(s.mean, 0);
    EXPECT_FALSE(s.min_hex.valid());
  }
}

TEST(EvaluateMeshQuality, GivenReferenceVolumeDrivesTheSizeMetrics) {
  QualityOptions o;
  o.reference_volume = 8.0;
  const QualityReport r = evaluate_mesh_quality(fixtures::grid(2, 2, 2), o);
  EXPECT_EQ(r.reference_volume, 8.0);
  // Unit cubes against 8: tau = 1/8 with Verdict's reference weight (8^0.33333333333)^3.
  const double s = std::pow(8.0, 0.33333333333), tau = 1 / (s * s * s);
  EXPECT_NEAR(r.summary(HexMetric::RelativeSizeSquared).max, tau * tau, 1e-16);
  const std::vector<double> rss =
      evaluate_per_hex_metrics(fixtures::grid(2, 2, 2), {HexMetric::RelativeSizeSquared}, o);
  for (double v : rss) EXPECT_NEAR(v, tau * tau, 1e-16);
}

TEST(EvaluateMeshQuality, ProgressCancels) {
  int calls = 0;
  QualityOptions o;
  o.threads = 2;
  o.progress = Progress([&](double, const char*) { return ++calls == 4; });
  try {
    evaluate_mesh_quality(big_grid(), o);
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
  // Every pass reports at its start and end, so a callback cancelling at once always hits.
  o.progress = Progress([](double, const char*) { return true; });
  EXPECT_THROW(evaluate_per_hex_metrics(big_grid(), {HexMetric::Shape}, o), Error);
}

TEST(EvaluateMeshQuality, PerHexRejectsUnknownMetrics) {
  EXPECT_THROW(evaluate_per_hex_metrics(fixtures::unit_cube(), {static_cast<HexMetric>(40)}), Error);
}

}  // namespace
}  // namespace hxs

// ---- issue 14, defect 3: metrics finite and scale-free far outside Verdict's thresholds

namespace hxs {
namespace {

TEST(EvaluateMeshQuality, HugeAndTinyGridsGiveTheUnitGridsScaleFreeMetrics) {
  const HexMesh unit = fixtures::grid(3, 3, 3);
  const QualityReport base = evaluate_mesh_quality(unit);
  struct Case {
    const char* name;
    double scale;
    bool exact;  // a power of two scales exactly
  };
  for (const Case c : {Case{"huge_power_of_two", std::ldexp(1.0, 1000), true}, Case{"huge_1e300", 1e300, false},
                       Case{"tiny_1e-160", 1e-160, false}}) {
    const fixtures::BadMesh& m = fixtures::bad_mesh(c.name);
    const QualityReport r = evaluate_mesh_quality(HexMesh(m.xyz, m.hexes));
    for (int k = 0; k < kNumHexMetrics; ++k) {
      const HexMetric metric = static_cast<HexMetric>(k);
      const MetricSummary& s = r.summary(metric);
      const MetricSummary& b = base.summary(metric);
      const char* name = hex_metric_info(metric).name;
      EXPECT_TRUE(std::isfinite(s.min) && std::isfinite(s.max) && std::isfinite(s.mean)) << c.name << " " << name;
      const int dim = hex_metric_info(metric).length_dimension;
      // The size metrics carry Verdict's reference weight pow(v0, 0.33333333333)^3, which is
      // not exactly v0: they drift by about 6e-11 |ln v0| with the (scaled) hex volume.
      const bool sized = metric == HexMetric::RelativeSizeSquared || metric == HexMetric::ShapeAndSize ||
                         metric == HexMetric::ShearAndSize;
      if (dim == 0) {
        EXPECT_EQ(s.num_degenerate, b.num_degenerate) << c.name << " " << name;
        if (c.exact && !sized) EXPECT_EQ(s.mean, b.mean) << c.name << " " << name;
        EXPECT_NEAR(s.mean, b.mean, (sized ? 1e-9 : 1e-12) * std::fabs(b.mean) + 1e-14) << c.name << " " << name;
      } else if (dim == 1) {  // dimension: scales as a length
        EXPECT_NEAR(s.mean / c.scale, b.mean, 1e-12 * b.mean) << c.name << " " << name;
      } else if (c.scale > 1) {  // volume, Jacobian: length^3 is past Verdict's clamp
        EXPECT_EQ(s.min, kVerdictHuge) << c.name << " " << name;
        EXPECT_EQ(s.max, kVerdictHuge) << c.name << " " << name;
      }
    }
  }
}

}  // namespace
}  // namespace hxs
