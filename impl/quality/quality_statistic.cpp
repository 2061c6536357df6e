// SPDX-License-Identifier: BSD-3-Clause
#include "quality/quality_statistic.hpp"

#include <array>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

using K = StatisticKind;
using M = HexMetric;

// Keys, wording and trends as in Table 3.1 (including its "mean dimension ↑").
const std::array<QualityStatisticInfo, kNumQualityStatistics> kStatistics = {{
    {0, "min_diagonal", "minimum diagonal", M::Diagonal, K::Minimum, +1},
    {1, "avg_diagonal", "average diagonal", M::Diagonal, K::Average, +1},
    {2, "max_dimension", "maximum dimension", M::Dimension, K::Maximum, -1},
    {3, "avg_dimension", "mean dimension", M::Dimension, K::Average, +1},
    {4, "min_distortion", "minimum distortion", M::Distortion, K::Minimum, +1},
    {5, "avg_distortion", "average distortion", M::Distortion, K::Average, +1},
    {6, "max_edge_ratio", "maximum edge ratio", M::EdgeRatio, K::Maximum, -1},
    {7, "avg_edge_ratio", "average edge ratio", M::EdgeRatio, K::Average, -1},
    {8, "min_jacobian", "minimum Jacobian", M::Jacobian, K::Minimum, +1},
    {9, "avg_jacobian", "average Jacobian", M::Jacobian, K::Average, +1},
    {10, "max_max_edge_ratio", "maximum maximum-edge-ratio", M::MaxEdgeRatio, K::Maximum, -1},
    {11, "avg_max_edge_ratio", "average maximum-edge-ratio", M::MaxEdgeRatio, K::Average, -1},
    {12, "max_aspect_frobenius", "maximum aspect Frobenius", M::AspectFrobenius, K::Maximum, -1},
    {13, "avg_aspect_frobenius", "average aspect Frobenius", M::AspectFrobenius, K::Average, -1},
    {14, "max_mean_aspect_frobenius", "maximum mean-aspect-Frobenius", M::MeanAspectFrobenius, K::Maximum, -1},
    {15, "avg_mean_aspect_frobenius", "average mean-aspect-Frobenius", M::MeanAspectFrobenius, K::Average, -1},
    {16, "max_oddy", "maximum Oddy", M::Oddy, K::Maximum, -1},
    {17, "avg_oddy", "average Oddy", M::Oddy, K::Average, -1},
    {18, "min_relative_size_squared", "smallest relative size squared", M::RelativeSizeSquared, K::Minimum, +1},
    {19, "avg_relative_size_squared", "average relative size squared", M::RelativeSizeSquared, K::Average, +1},
    {20, "min_scaled_jacobian", "minimum Scaled Jacobian", M::ScaledJacobian, K::Minimum, +1},
    {21, "avg_scaled_jacobian", "average Scaled Jacobian", M::ScaledJacobian, K::Average, +1},
    {22, "min_shape", "smallest shape", M::Shape, K::Minimum, +1},
    {23, "avg_shape", "average shape", M::Shape, K::Average, +1},
    {24, "min_shape_and_size", "smallest shape size", M::ShapeAndSize, K::Minimum, +1},
    {25, "avg_shape_and_size", "average shape size", M::ShapeAndSize, K::Average, +1},
    {26, "min_shear", "smallest shear", M::Shear, K::Minimum, +1},
    {27, "avg_shear", "average shear", M::Shear, K::Average, +1},
    {28, "min_shear_and_size", "smallest shear size", M::ShearAndSize, K::Minimum, +1},
    {29, "avg_shear_and_size", "average shear size", M::ShearAndSize, K::Average, +1},
    {30, "max_skew", "largest skew", M::Skew, K::Maximum, -1},
    {31, "avg_skew", "average skew", M::Skew, K::Average, -1},
    {32, "min_stretch", "smallest stretch", M::Stretch, K::Minimum, +1},
    {33, "avg_stretch", "average stretch", M::Stretch, K::Average, +1},
    {34, "max_taper", "largest taper", M::Taper, K::Maximum, -1},
    {35, "avg_taper", "average taper", M::Taper, K::Average, -1},
    {36, "min_volume", "smallest volume", M::Volume, K::Minimum, +1},
    {37, "max_volume", "largest volume", M::Volume, K::Maximum, -1},
}};

}  // namespace

const QualityStatisticInfo& quality_statistic_info(int index) {
  if (index < 0 || index >= kNumQualityStatistics)
    throw Error(ErrorCode::OutOfRange, "unknown quality statistic " + std::to_string(index));
  return kStatistics[static_cast<size_t>(index)];
}

}  // namespace hxs
