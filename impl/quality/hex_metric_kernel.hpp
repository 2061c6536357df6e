// SPDX-License-Identifier: BSD-3-Clause
// The fused kernel: all 19 Verdict hex metrics of a block of hexes from one read of their
// corners, in structure-of-arrays layout so that the compiler vectorises across hexes.
//
// Every metric follows Verdict's definition (V_HexMetric.cpp as shipped in VTK 9.1), with its
// operation order where that decides the last bits, its VERDICT_DBL_MIN/MAX thresholds and its
// clamping to [-1e30, 1e30]; intermediate quantities (edge vectors, corner Jacobians, the
// principal axes at the centre) are computed once and shared between metrics. The one
// deliberate difference: the edge ratio is the longest over the shortest of all 12 edges
// (Verdict takes the longest of only 6 edges, a slip in its code).
#pragma once

#include <cstdint>

#include "core/hex_mesh.hpp"
#include "quality/hex_metric.hpp"

namespace hxs {

/// Hexes per block: the kernel evaluates this many at once.
inline constexpr int kHexBlockLanes = 8;

/// Hexes per chunk of the multi-threaded loops: fixed, so that per-chunk partial results and
/// their combination in chunk order do not depend on the number of threads.
inline constexpr int64_t kQualityChunkHexes = 4096;

/// Corner coordinates of kHexBlockLanes hexes: x[c][l] is corner c of lane l.
struct HexCornerBlock {
  double x[8][kHexBlockLanes];
  double y[8][kHexBlockLanes];
  double z[8][kHexBlockLanes];
};

/// The kernel's output for one block.
struct HexValueBlock {
  double value[kNumHexMetrics][kHexBlockLanes];  ///< indexed by HexMetric
  /// 1 where a corner Jacobian <= 1e-30 put Verdict's 1e30 sentinel into the (mean) aspect
  /// Frobenius, which the division by 3 or 24 hides in the value; else 0.
  double frobenius_sentinel[kHexBlockLanes];
  /// The sum of the 8 corner Jacobians, from which verdict_relative_size_squared() gives the
  /// relative size squared for any reference volume.
  double det_sum[kHexBlockLanes];
  // Working space of the scalar stage (powers do not vectorise).
  double shape_det[kHexBlockLanes], shape_sum[kHexBlockLanes], shape_zero[kHexBlockLanes];
  double oddy_num[kHexBlockLanes], oddy_det[kHexBlockLanes], oddy_sentinel[kHexBlockLanes];
};

/// Running statistics of the metric values of many blocks, kept per metric and lane (lane l
/// sees hex first + l of every block added), as doubles: hex ids below 2^53 and counts are
/// exact. Extremes start at +-inf and move on strictly smaller/larger values, so NaN values
/// never become extremes and ties keep the earlier hex.
struct HexLaneStatistics {
  double min[kNumHexMetrics][kHexBlockLanes], max[kNumHexMetrics][kHexBlockLanes];
  double min_hex[kNumHexMetrics][kHexBlockLanes], max_hex[kNumHexMetrics][kHexBlockLanes];  // -1: none yet
  double sum[kNumHexMetrics][kHexBlockLanes];
  double degenerate[kNumHexMetrics][kHexBlockLanes];  ///< values as is_degenerate_value() counts them
  HexLaneStatistics();
};

/// Adds all kHexBlockLanes lanes of `values` (hexes first, first+1, ...) to `stats`, for the
/// metrics m whose bit (1 << m) is set in `metrics`.
void accumulate_hex_block(const HexValueBlock& values, int64_t first, uint32_t metrics, HexLaneStatistics& stats);

/// Verdict's weighted reference determinant for the size metrics: the cube of
/// pow(reference_volume, 0.33333333333) (sic), 0 for a zero reference volume.
double verdict_reference_determinant(double reference_volume);

/// Verdict's relative size squared from a hex's corner-Jacobian sum and the reference
/// determinant: the same bits as value[HexMetric::RelativeSizeSquared] of the kernel.
double verdict_relative_size_squared(double det_sum, double reference_determinant);

/// Verdict's final clamp to [-1e30, 1e30] (a NaN becomes -1e30), as applied to shape and size
/// (relative size squared times shape) and shear and size.
double verdict_clamp(double value);

/// Loads hexes [first, first + count) of `mesh` (count in 1..kHexBlockLanes) into lanes
/// 0..count-1; the remaining lanes repeat the first hex so that they hold a valid element.
void gather_hex_block(const HexMesh& mesh, int64_t first, int count, HexCornerBlock& block);

/// Verdict's hex volume of one lane (the Jacobian at the centre, clamped to +-1e30): the same
/// bits as value[HexMetric::Volume] of evaluate_hex_block(), at a fraction of the cost.
double verdict_hex_volume(const HexCornerBlock& block, int lane);

/// Evaluates all lanes of `corners`; `reference_determinant` comes from
/// verdict_reference_determinant(). Deterministic: the same corners give the same bits.
void evaluate_hex_block(const HexCornerBlock& corners, double reference_determinant, HexValueBlock& out);

}  // namespace hxs
