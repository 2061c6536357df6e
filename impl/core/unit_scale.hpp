// SPDX-License-Identifier: BSD-3-Clause
// Exact rescaling of meshes far from unit size. Lengths up to the 6th power (Verdict's
// products, squared distances, energies) overflow for a mesh at 1e300 and underflow at 1e-160,
// and absolute thresholds (Verdict's 1e-30) misjudge such meshes. An operation may therefore
// work on coordinates multiplied by a power of two — exact for normal numbers, so every
// scale-free result is the same and lengths scale back exactly — whenever the mesh's extent is
// outside [2^-30, 2^64]; inside that window nothing is scaled, so ordinary meshes keep their
// bits.
#pragma once
#include <cstddef>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hxs {

/// The exponent e by which coordinates are scaled (x * 2^e): 0 when the largest axis extent of
/// the points is zero or in [2^-30, 2^64], else the power of two that brings it into [0.5, 1).
/// `xyz`: count points, xyz interleaved.
int unit_scale_exponent(const double* xyz, size_t count);
inline int unit_scale_exponent(const HexMesh& mesh) {
  return unit_scale_exponent(mesh.coordinates().data(), static_cast<size_t>(mesh.num_vertices()));
}

/// Every value times 2^exponent (exact unless it leaves the range of normal numbers).
std::vector<double> scale_by_power_of_two(std::vector<double> values, int exponent);

/// The mesh with its coordinates times 2^exponent, the same hexes.
HexMesh scale_by_power_of_two(const HexMesh& mesh, int exponent);

/// An operation's result computed on a mesh scaled by 2^exponent, with its `mesh` scaled back
/// (its reported lengths being relative, nothing else changes).
template <class Result>
Result with_mesh_scaled_back(Result result, int exponent) {
  result.mesh = scale_by_power_of_two(result.mesh, -exponent);
  return result;
}

}  // namespace hxs
