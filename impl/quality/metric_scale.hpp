// SPDX-License-Identifier: BSD-3-Clause
// Scale-free evaluation of the Verdict metrics. Verdict compares lengths, determinants and
// denominators with absolute thresholds (1e-30, 1e30) and forms products up to length^6, so a
// perfect grid scaled by 1e300 overflows (NaN dimension and distortion, every hex
// "degenerate") and one scaled by 1e-160 underflows. A mesh whose extent lies outside
// [2^-30, 2^64] is therefore evaluated in coordinates multiplied by a power of two that
// brings its extent into [0.5, 1): exact, so the scale-free metrics are Verdict's on the
// scaled mesh, and the dimensional ones (volume, Jacobian: length^3; dimension: length) are
// scaled back and clamped to Verdict's +-1e30. Inside the window nothing is scaled, so
// ordinary meshes keep Verdict's bits.
#pragma once
#include <cstddef>

#include "core/hex_mesh.hpp"
#include "core/unit_scale.hpp"
#include "quality/hex_metric_kernel.hpp"

namespace hxs {

/// The exponent e by which coordinates are scaled (x * 2^e) before the kernel: the one of
/// core/unit_scale.hpp (0 inside [2^-30, 2^64]).
inline int metric_scale_exponent(const double* xyz, size_t count) { return unit_scale_exponent(xyz, count); }
inline int metric_scale_exponent(const HexMesh& mesh) { return unit_scale_exponent(mesh); }

/// Multiplies every corner of `block` by 2^exponent (exact).
void scale_hex_block(HexCornerBlock& block, int exponent);

/// A value of length dimension `dimension` (0, 1 or 3) measured on coordinates scaled by
/// 2^exponent, in the caller's units; volumes and Jacobians clamped as Verdict clamps them.
double unscale_metric(double value, int dimension, int exponent);

/// unscale_metric() of the dimensional metrics of all lanes of `values` (volume, Jacobian,
/// dimension); det_sum stays scaled (the size metrics compare it with a scaled reference).
void unscale_hex_block(HexValueBlock& values, int exponent);

}  // namespace hxs
