// SPDX-License-Identifier: BSD-3-Clause
// Structure after a local change of the mesh (simplify's removals, align's corrections): the
// caller says which hexes of the new mesh are hexes of the previous one; components made only
// of such hexes, exactly as before, keep their block parameterisation (only checked and read
// off again); everything else is extracted as usual. The result equals extract_structure() of
// the new mesh in every array.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "structure/extract_structure.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// How a new mesh relates to the previous one. A hex of the new mesh counts as unchanged when
/// old_hex gives a previous hex and old_vertex maps its 8 corners, in order, onto that hex's
/// corners; this is checked, so a wrong or partial map costs time, never correctness.
struct MeshChange {
  std::vector<int64_t> old_hex;     ///< per new hex: the previous hex it is, or -1 (new or changed)
  std::vector<int64_t> old_vertex;  ///< per new vertex: the previous vertex it is, or -1
};

struct ReextractStats {
  int64_t unchanged_hexes = 0;     ///< new hexes found equal to a previous one
  int64_t reused_components = 0;   ///< components whose block parameterisation was kept
  int64_t reused_hexes = 0;        ///< hexes in them
};

/// The structure of `mesh`, which is `previous_mesh` after a change described by `change`;
/// `previous` is previous_mesh's structure. Error(InvalidArgument) if the arrays' sizes do not
/// match the meshes or `previous` was not extracted from `previous_mesh` (its counts differ);
/// otherwise the errors of extract_structure(). `stats` may be null.
Structure reextract_structure(const HexMesh& mesh, const HexMesh& previous_mesh, const Structure& previous,
                              const MeshChange& change, const StructureOptions& options = {},
                              ReextractStats* stats = nullptr);

/// The change that removing some hexes makes once the survivors and their vertices are
/// renumbered compactly in order (what a removal followed by compaction does): `kept_hex`
/// flags the surviving hexes of the previous mesh. For tests and callers that compact.
MeshChange change_after_removal(const HexMesh& previous_mesh, const std::vector<uint8_t>& kept_hex);

}  // namespace hxs
