// SPDX-License-Identifier: BSD-3-Clause
// The 19 Verdict hexahedron metrics (dissertation Table 3.1; C. Stimpson et al., "The Verdict
// Geometric Quality Library", SAND2007-1751, 2007) and what is known about each: name,
// ranges, the value on the unit cube and which direction is better.
#pragma once
#include <optional>
#include <string>

namespace hxs {

/// The metrics, in the order of Table 3.1. The numeric values are the C ABI's HXS_METRIC_*
/// ids and are pinned.
enum class HexMetric : int {
  Diagonal = 0,
  Dimension = 1,
  Distortion = 2,
  EdgeRatio = 3,
  Jacobian = 4,
  MaxEdgeRatio = 5,
  AspectFrobenius = 6,      ///< Verdict "max aspect Frobenius"
  MeanAspectFrobenius = 7,  ///< Verdict "med aspect Frobenius" (the mean of the 8 corners)
  Oddy = 8,
  RelativeSizeSquared = 9,
  ScaledJacobian = 10,
  Shape = 11,
  ShapeAndSize = 12,
  Shear = 13,
  ShearAndSize = 14,
  Skew = 15,
  Stretch = 16,
  Taper = 17,
  Volume = 18,
};

inline constexpr int kNumHexMetrics = 19;

/// Verdict's sentinel for degenerate elements (VERDICT_DBL_MAX): values are clamped to
/// [-kVerdictHuge, kVerdictHuge] and degenerate configurations return +kVerdictHuge.
inline constexpr double kVerdictHuge = 1.0e30;
/// Verdict's threshold below which a length, determinant or denominator counts as zero
/// (VERDICT_DBL_MIN).
inline constexpr double kVerdictTiny = 1.0e-30;

/// A closed interval; infinite ends are +-infinity.
struct MetricRange {
  double lower;
  double upper;
};

struct HexMetricInfo {
  HexMetric metric;
  const char* name;          ///< snake_case key stem: "scaled_jacobian"
  const char* title;         ///< "scaled Jacobian"
  const char* vtk_name;      ///< vtkMeshQuality measure: "ScaledJacobian"
  int length_dimension;      ///< the metric scales as length^k: 0 (scale-free), 1 or 3
  int trend;                 ///< +1: larger is better, -1: smaller is better (Table 3.1)
  MetricRange table_range;   ///< Table 3.1 "Range" (the actual bounds)
  MetricRange table_bounds;  ///< Table 3.1 "Range?" (user-specified bounds of the study)
  MetricRange acceptable;    ///< Verdict manual: well-behaved elements
  MetricRange normal;        ///< Verdict manual: all but degenerate elements
  MetricRange full;          ///< Verdict manual: all elements including degenerate ones
  double unit_cube_value;    ///< the value on the unit cube (reference volume 1)
};

/// Static information of a metric.
const HexMetricInfo& hex_metric_info(HexMetric metric);

/// The metric whose name (HexMetricInfo::name, e.g. "shape_and_size") or VTK measure name
/// (e.g. "ShapeAndSize") is `name`; nullopt if none.
std::optional<HexMetric> hex_metric_from_name(const std::string& name);

}  // namespace hxs
