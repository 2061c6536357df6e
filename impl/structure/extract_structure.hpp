// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "core/hex_mesh.hpp"
#include "core/progress.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// Extracts the singularity graph, the base-complex and its sheets and chords of a hex mesh
/// (dissertation ch. 2 and §6.1). The mesh must be valid for structure (the one definition:
/// structure_problem() in core/validate_mesh.hpp — manifold, closed, consistently oriented,
/// no duplicate hexes); otherwise Error(InvalidMesh) names the first offending element.
/// Inverted or badly shaped hexes are fine: only topology is used. Deterministic; linear in the mesh size. Progress
/// stages run from 0 to 1; Error(Cancelled) when the callback cancels.
Structure extract_structure(const HexMesh& mesh, const Progress& progress = {});

}  // namespace hxs
