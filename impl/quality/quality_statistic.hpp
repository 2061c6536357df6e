// SPDX-License-Identifier: BSD-3-Clause
// The 38 mesh statistics of dissertation Table 3.1: for each of the 19 metrics its worst
// value (minimum or maximum) and its average; for the volume its minimum and maximum.
// Statistic 2m and 2m+1 belong to metric m (HexMetric numbering).
#pragma once

#include "quality/hex_metric.hpp"

namespace hxs {

enum class StatisticKind : int { Minimum = 0, Maximum = 1, Average = 2 };

inline constexpr int kNumQualityStatistics = 38;

struct QualityStatisticInfo {
  int index;           ///< 0..37
  const char* key;     ///< JSON key: "min_scaled_jacobian"
  const char* title;   ///< Table 3.1 wording: "minimum Scaled Jacobian"
  HexMetric metric;
  StatisticKind kind;
  int trend;           ///< Table 3.1 trend of this statistic: +1 larger is better, -1 smaller
};

/// Static information of statistic `index`; throws Error(OutOfRange) outside 0..37.
const QualityStatisticInfo& quality_statistic_info(int index);

}  // namespace hxs
