// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_topology.hpp"
#include "core/progress.hpp"
#include "structure/base_complex.hpp"

namespace hxs {

/// Extracts the base-complex components (Algorithm 1, "label hex elements that fall in
/// different cuboid regions separated by BF using a flooding algorithm"): hexes connected
/// through quads that are in no patch, numbered in the order of their smallest hex. Fills
/// hex_component, component_hex_offsets/hexes, component_patch_offsets/patches,
/// patch_components and the fans around every base-complex edge (edge_patch_offsets/patches,
/// edge_component_offsets/components). `quad_patch` is extract_patches()'s result. Linear.
void extract_components(const HexTopology& topology, const std::vector<int32_t>& quad_patch, BaseComplex& bc,
                        const Progress& progress);

}  // namespace hxs
