// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <vector>

namespace hxs {

using Displacement = std::array<double, 3>;

/// Fills the interior of an (n0+1) × (n1+1) lattice of displacements (index i + (n0+1)·j) from
/// its border by bilinear transfinite (Coons) interpolation in index space, so a shift of one
/// side fades linearly to the opposite one. Border values are read, interior ones written.
void fill_patch_interior(int64_t n0, int64_t n1, std::vector<Displacement>& values);

/// The same for an (n0+1) × (n1+1) × (n2+1) block (index i + (n0+1)·(j + (n1+1)·k)) from its six
/// faces: trilinear transfinite interpolation (faces minus edges plus corners).
void fill_block_interior(int64_t n0, int64_t n1, int64_t n2, std::vector<Displacement>& values);

}  // namespace hxs
