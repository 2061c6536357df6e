// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// One integer layer count per base-complex sheet, so that neighbouring components stay
/// conforming, chosen for about `target_hexes` hexes in all (dissertation §5.3.2): each sheet's
/// representative length δ = (Σ_t l_Et / l̄) / n_c over its n_c edges (Eq. 5.3, l̄ the mean mesh
/// edge length), scaled by w = ∛(N_H / Σ_c δ_i δ_j δ_k) (Eq. 5.4) and rounded (≥ 1); w is then
/// adjusted by bisection so the rounded total Σ_c n_i n_j n_k is as close to N_H as rounding
/// allows. Requires every component to be non-degenerate (Error(InvalidMesh) otherwise).
/// Result: per sheet of `structure.sheets`. O(#base-complex edges · log N_H).
std::vector<int64_t> sheet_layer_counts(const HexMesh& mesh, const Structure& structure, int64_t target_hexes);

/// The sheet holding each axis of component c: {sheet of its i edges, j edges, k edges}.
std::array<int32_t, 3> component_axis_sheets(const Structure& structure, int64_t component);

}  // namespace hxs
