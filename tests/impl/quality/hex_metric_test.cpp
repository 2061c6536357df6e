// SPDX-License-Identifier: BSD-3-Clause
#include "quality/hex_metric.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

TEST(HexMetric, TableIsCompleteAndConsistent) {
  std::set<std::string> names, vtk_names;
  for (int m = 0; m < kNumHexMetrics; ++m) {
    const HexMetricInfo& info = hex_metric_info(static_cast<HexMetric>(m));
    EXPECT_EQ(static_cast<int>(info.metric), m);
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_TRUE(vtk_names.insert(info.vtk_name).second) << info.vtk_name;
    EXPECT_TRUE(info.trend == 1 || info.trend == -1) << info.name;
    EXPECT_TRUE(info.length_dimension == 0 || info.length_dimension == 1 || info.length_dimension == 3);
    for (const MetricRange& r : {info.table_range, info.table_bounds, info.acceptable, info.normal, info.full})
      EXPECT_LE(r.lower, r.upper) << info.name;
    // The unit cube is acceptable and within the full range.
    EXPECT_GE(info.unit_cube_value, info.acceptable.lower) << info.name;
    EXPECT_LE(info.unit_cube_value, info.acceptable.upper) << info.name;
    EXPECT_GE(info.unit_cube_value, info.full.lower) << info.name;
    EXPECT_LE(info.unit_cube_value, info.full.upper) << info.name;
    // The acceptable range lies in the normal one, and that in the full one.
    EXPECT_GE(info.acceptable.lower, info.normal.lower) << info.name;
    EXPECT_LE(info.acceptable.upper, info.normal.upper) << info.name;
    EXPECT_GE(info.normal.lower, info.full.lower) << info.name;
    EXPECT_LE(info.normal.upper, info.full.upper) << info.name;
  }
  EXPECT_EQ(names.size(), 19u);
}

TEST(HexMetric, PinnedIdsAndSelectedFacts) {
  EXPECT_EQ(static_cast<int>(HexMetric::Diagonal), 0);
  EXPECT_EQ(static_cast<int>(HexMetric::ScaledJacobian), 10);
  EXPECT_EQ(static_cast<int>(HexMetric::Volume), 18);
  const HexMetricInfo& sj = hex_metric_info(HexMetric::ScaledJacobian);
  EXPECT_STREQ(sj.name, "scaled_jacobian");
  EXPECT_EQ(sj.table_range.lower, -1);  // Table 3.1: [-1, 1], user bounds [0, 1], up is better
  EXPECT_EQ(sj.table_bounds.lower, 0);
  EXPECT_EQ(sj.trend, 1);
  EXPECT_EQ(sj.acceptable.lower, 0.5);  // Verdict manual
  EXPECT_EQ(hex_metric_info(HexMetric::Oddy).trend, -1);
  EXPECT_TRUE(std::isinf(hex_metric_info(HexMetric::Jacobian).table_range.lower));
  EXPECT_STREQ(hex_metric_info(HexMetric::AspectFrobenius).vtk_name, "MaxAspectFrobenius");
  EXPECT_STREQ(hex_metric_info(HexMetric::MeanAspectFrobenius).vtk_name, "MedAspectFrobenius");
}

TEST(HexMetric, LookupByNameAndRejectsUnknownIds) {
  EXPECT_EQ(hex_metric_from_name("shape_and_size"), HexMetric::ShapeAndSize);
  EXPECT_EQ(hex_metric_from_name("ShearAndSize"), HexMetric::ShearAndSize);
  EXPECT_FALSE(hex_metric_from_name("warpage").has_value());
  EXPECT_FALSE(hex_metric_from_name("").has_value());
  EXPECT_THROW(hex_metric_info(static_cast<HexMetric>(19)), Error);
  EXPECT_THROW(hex_metric_info(static_cast<HexMetric>(-1)), Error);
}

}  // namespace
}  // namespace hxs
