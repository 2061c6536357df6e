// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "align/misalignment_candidates.hpp"
#include "align/zigzag_configuration.hpp"
#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "structure/structure.hpp"

namespace hxs {

struct RankingOptions {
  double alpha = 1.0;  ///< α of Eq. 5.2: weight of the geometric term
  double beta = 6.0;   ///< β of Eq. 5.1: weight of the squared thickness
  uint64_t seed = 1;   ///< for the configuration choices left open
};

struct RankedCandidate {
  MisalignmentCandidate candidate;
  ZigzagConfiguration configuration;
  double geometry = 0;           ///< G_m = A_m + β·T_m² (Eq. 5.1)
  int64_t components_after = 0;  ///< N_B': components once it is corrected
  double weight = 0;             ///< W_m = α·G_m + N_B' (Eq. 5.2); smaller goes first
};

/// Whether a structure obtained by a correction is acceptable: every component a topological
/// cube and the singularity graph equal to `reference` (compare_singularity_graphs).
bool keeps_structure(const Structure& corrected, const SingularityGraph& reference);

/// Ranks misalignment candidates (dissertation §5.2.2). For each, chooses its zig-zag
/// configuration and corrects it on the coarse base-complex (coarse_base_complex: |BC| hexes)
/// to learn N_B' and whether the result keeps the singularity graph `reference` with cuboid
/// components; the mesh itself is not touched. (When no coarse layout reproduces the structure
/// the correction is tried on the mesh itself, which is slower but equal.) Returns the valid
/// ones by ascending W, ties by sheet. Progress from 0 to 1 over the candidates; cancellable.
std::vector<RankedCandidate> rank_misalignment_candidates(const HexMesh& mesh, const Structure& structure,
                                                          const SingularityGraph& reference,
                                                          const std::vector<MisalignmentCandidate>& candidates,
                                                          const RankingOptions& options = {}, const Progress& progress = {});

}  // namespace hxs
