// SPDX-License-Identifier: BSD-3-Clause
#include "quality/quality_statistic.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

TEST(QualityStatistic, KeysAreExactlyTable31sInOrder) {
  const std::string expected =
      "min_diagonal avg_diagonal max_dimension avg_dimension min_distortion avg_distortion max_edge_ratio "
      "avg_edge_ratio min_jacobian avg_jacobian max_max_edge_ratio avg_max_edge_ratio max_aspect_frobenius "
      "avg_aspect_frobenius max_mean_aspect_frobenius avg_mean_aspect_frobenius max_oddy avg_oddy "
      "min_relative_size_squared avg_relative_size_squared min_scaled_jacobian avg_scaled_jacobian min_shape "
      "avg_shape min_shape_and_size avg_shape_and_size min_shear avg_shear min_shear_and_size avg_shear_and_size "
      "max_skew avg_skew min_stretch avg_stretch max_taper avg_taper min_volume max_volume";
  std::istringstream in(expected);
  std::vector<std::string> keys;
  for (std::string k; in >> k;) keys.push_back(k);
  ASSERT_EQ(keys.size(), static_cast<size_t>(kNumQualityStatistics));
  for (int i = 0; i < kNumQualityStatistics; ++i) {
    const QualityStatisticInfo& info = quality_statistic_info(i);
    EXPECT_EQ(info.index, i);
    EXPECT_EQ(keys[static_cast<size_t>(i)], info.key);
    EXPECT_EQ(static_cast<int>(info.metric), i / 2) << info.key;  // statistics 2m, 2m+1 of metric m
    const std::string stem = hex_metric_info(info.metric).name;
    const std::string prefix = info.kind == StatisticKind::Minimum   ? "min_"
                               : info.kind == StatisticKind::Maximum ? "max_"
                                                                     : "avg_";
    EXPECT_EQ(prefix + stem, info.key);
    EXPECT_TRUE(info.trend == 1 || info.trend == -1);
  }
}

TEST(QualityStatistic, WorstStatisticFollowsTheMetricsTrend) {
  for (int i = 0; i < kNumQualityStatistics; i += 2) {
    const QualityStatisticInfo& info = quality_statistic_info(i);
    const int trend = hex_metric_info(info.metric).trend;
    EXPECT_EQ(info.kind, trend > 0 ? StatisticKind::Minimum : StatisticKind::Maximum) << info.key;
  }
  EXPECT_THROW(quality_statistic_info(38), Error);
  EXPECT_THROW(quality_statistic_info(-1), Error);
}

}  // namespace
}  // namespace hxs
