// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "structure/component_grid.hpp"
#include "structure/structure.hpp"

namespace hxs {

struct StructureOptions {
  int threads = 0;    ///< worker threads, 0 = all hardware threads; results do not depend on it
  Progress progress;  ///< stages from 0 to 1; may cancel
};

/// Extracts the singularity graph, the base-complex and its sheets and chords of a hex mesh
/// (dissertation ch. 2 and §6.1). The mesh must be valid for structure (the one definition:
/// structure_problem() in core/validate_mesh.hpp — manifold, closed, consistently oriented,
/// no duplicate hexes); otherwise Error(InvalidMesh) names the first offending element.
/// Inverted or badly shaped hexes are fine: only topology is used. Deterministic; linear in the mesh size. Progress
/// stages run from 0 to 1; Error(Cancelled) when the callback cancels.
Structure extract_structure(const HexMesh& mesh, const StructureOptions& options);
/// extract_structure() with block parameterisations known from an earlier extraction (for
/// reextract_structure(); `known` may be null): the same result, less work.
Structure extract_structure(const HexMesh& mesh, const StructureOptions& options, const KnownBlocks* known);
/// The same with all threads.
Structure extract_structure(const HexMesh& mesh, const Progress& progress = {});

}  // namespace hxs
