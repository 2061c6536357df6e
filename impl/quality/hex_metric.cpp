// SPDX-License-Identifier: BSD-3-Clause
#include "quality/hex_metric.hpp"

#include <array>
#include <limits>

#include "core/error.hpp"

namespace hxs {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ranges: Table 3.1 of the dissertation (Range, Range?) and the hexahedron table of the
// Verdict manual (acceptable, normal, full). Verdict gives no acceptable range for the edge
// ratio; its normal range stands in.
const std::array<HexMetricInfo, kNumHexMetrics> kInfo = {{
    {HexMetric::Diagonal, "diagonal", "diagonal", "Diagonal", 0, +1,
     {0, 1}, {0, 1}, {0.65, 1}, {0, 1}, {0, kInf}, 1.0},
    {HexMetric::Dimension, "dimension", "dimension", "Dimension", 1, -1,
     {0, kInf}, {0, kInf}, {0, kInf}, {0, kInf}, {0, kInf}, 0.57735026918962573},
    {HexMetric::Distortion, "distortion", "distortion", "Distortion", 0, +1,
     {-kInf, kInf}, {0, 1}, {0.5, 1}, {0, 1}, {-kInf, kInf}, 1.0},
    {HexMetric::EdgeRatio, "edge_ratio", "edge ratio", "EdgeRatio", 0, -1,
     {1, kInf}, {1, kInf}, {1, kInf}, {1, kInf}, {1, kInf}, 1.0},
    {HexMetric::Jacobian, "jacobian", "Jacobian", "Jacobian", 3, +1,
     {-kInf, kInf}, {0, kInf}, {0, kInf}, {0, kInf}, {-kInf, kInf}, 1.0},
    {HexMetric::MaxEdgeRatio, "max_edge_ratio", "maximum edge ratio", "MaxEdgeRatio", 0, -1,
     {1, kInf}, {1, kInf}, {1, 1.3}, {1, kInf}, {1, kInf}, 1.0},
    {HexMetric::AspectFrobenius, "aspect_frobenius", "maximum aspect Frobenius", "MaxAspectFrobenius", 0, -1,
     {1, kInf}, {1, kInf}, {1, 3}, {1, kInf}, {1, kInf}, 1.0},
    {HexMetric::MeanAspectFrobenius, "mean_aspect_frobenius", "mean aspect Frobenius", "MedAspectFrobenius", 0, -1,
     {1, kInf}, {1, kInf}, {1, 3}, {1, kInf}, {1, kInf}, 1.0},
    {HexMetric::Oddy, "oddy", "Oddy", "Oddy", 0, -1,
     {0, kInf}, {0, kInf}, {0, 0.5}, {0, kInf}, {0, kInf}, 0.0},
    {HexMetric::RelativeSizeSquared, "relative_size_squared", "relative size squared", "RelativeSizeSquared", 0, +1,
     {0, 1}, {0, 1}, {0.5, 1}, {0, 1}, {0, 1}, 1.0},
    {HexMetric::ScaledJacobian, "scaled_jacobian", "scaled Jacobian", "ScaledJacobian", 0, +1,
     {-1, 1}, {0, 1}, {0.5, 1}, {-1, 1}, {-1, kInf}, 1.0},
    {HexMetric::Shape, "shape", "shape", "Shape", 0, +1,
     {0, 1}, {0, 1}, {0.3, 1}, {0, 1}, {0, 1}, 1.0},
    {HexMetric::ShapeAndSize, "shape_and_size", "shape and size", "ShapeAndSize", 0, +1,
     {0, 1}, {0, 1}, {0.2, 1}, {0, 1}, {0, 1}, 1.0},
    {HexMetric::Shear, "shear", "shear", "Shear", 0, +1,
     {0, 1}, {0, 1}, {0.3, 1}, {0, 1}, {0, 1}, 1.0},
    {HexMetric::ShearAndSize, "shear_and_size", "shear and size", "ShearAndSize", 0, +1,
     {0, 1}, {0, 1}, {0.2, 1}, {0, 1}, {0, 1}, 1.0},
    {HexMetric::Skew, "skew", "skew", "Skew", 0, -1,
     {0, 1}, {0, 1}, {0, 0.5}, {0, 1}, {0, kInf}, 0.0},
    {HexMetric::Stretch, "stretch", "stretch", "Stretch", 0, +1,
     {0, 1}, {0, 1}, {0.25, 1}, {0, 1}, {0, kInf}, 1.0},
    {HexMetric::Taper, "taper", "taper", "Taper", 0, -1,
     {0, kInf}, {0, kInf}, {0, 0.5}, {0, kInf}, {0, kInf}, 0.0},
    {HexMetric::Volume, "volume", "volume", "Volume", 3, +1,
     {-kInf, kInf}, {0, kInf}, {0, kInf}, {0, kInf}, {-kInf, kInf}, 1.0},
}};

}  // namespace

const HexMetricInfo& hex_metric_info(HexMetric metric) {
  const int index = static_cast<int>(metric);
  if (index < 0 || index >= kNumHexMetrics)
    throw Error(ErrorCode::OutOfRange, "unknown hex metric " + std::to_string(index));
  return kInfo[static_cast<size_t>(index)];
}

std::optional<HexMetric> hex_metric_from_name(const std::string& name) {
  for (const HexMetricInfo& info : kInfo)
    if (name == info.name || name == info.vtk_name) return info.metric;
  return std::nullopt;
}

}  // namespace hxs
