// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "align/zigzag_configuration.hpp"
#include "core/hex_mesh.hpp"
#include "structure/structure.hpp"

namespace hxs {

struct CollapsedMesh {
  HexMesh mesh;
  /// Per new vertex: the old vertex it stands for; for merged ones the member of the merged
  /// column ends nearest to the new position (the survivor, for nodes).
  std::vector<int64_t> source_vertex;
  /// Per old vertex: the new vertex it became, -1 for those removed with the sheet.
  std::vector<int64_t> new_vertex;
};

/// Removes a misalignment candidate from `mesh` by its zig-zag face sheet (dissertation
/// §5.2.3.2), at the mesh's own resolution. The candidate's hexes go; each lattice column of
/// each of its components across the sheet (from Fl to Fr) shrinks to one vertex, placed on
/// the column where the component's patch of F'm crosses it: at the fraction T of the column's
/// length, T bilinear over the component's side from its 4 corners (0 where the middle edge
/// shrinks onto its Fl end, 1 onto its Fr end). So original configurations keep Fl or Fr as
/// they were, and diagonal and trigonal ones run through the component's own block
/// parameterisation, always inside the input's volume; neighbouring components evaluate shared
/// columns identically. The components beside the sheet grow into the space it left, staying
/// cuboids: the move of their sides is spread over them by transfinite interpolation of the
/// displacement (edges linearly from their nodes, patches from their edges, blocks from their
/// faces), so their own interior lattice keeps its shape. Hexes keep their orientation and
/// order. Because positions are evaluated in the continuous block parameterisation rather than
/// cut from the hexes, thin components need no refinement first. Throws Error(InvalidMesh)
/// when a remaining hex would repeat a vertex. Linear in the size of the affected components.
CollapsedMesh collapse_sheet(const HexMesh& mesh, const Structure& structure, const ZigzagConfiguration& configuration);

}  // namespace hxs
