// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "align/zigzag_configuration.hpp"
#include "core/hex_mesh.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// The base-complex of a mesh laid out with as few hexes as possible (1, else 2, layers per
/// sheet, through resample_base_complex), with its own structure and the maps from the
/// original structure's nodes and edges to its own. Corrections tried on it cost |BC| hexes
/// instead of |H|, which is how the ranking learns N_B' without touching the mesh.
struct CoarseBaseComplex {
  HexMesh mesh;
  Structure structure;
  int64_t layers = 0;
  std::vector<int32_t> node_map;  ///< per node of the original: its node here
  std::vector<int32_t> edge_map;  ///< per base-complex edge of the original: its edge here
};

/// Builds it and checks that it has the original's base-complex counts and singularity graph
/// and that the maps are one-to-one; std::nullopt when neither 1 nor 2 layers reproduce the
/// structure (e.g. two base-complex edges between the same two nodes at 1 layer, or a
/// degenerate component).
std::optional<CoarseBaseComplex> coarse_base_complex(const HexMesh& mesh, const Structure& structure);

/// A configuration of the original structure carried over to the coarse one; std::nullopt when
/// its sheet does not map onto one coarse sheet of the same middle edges.
std::optional<ZigzagConfiguration> to_coarse(const CoarseBaseComplex& coarse, const Structure& original,
                                             const ZigzagConfiguration& configuration);

}  // namespace hxs
