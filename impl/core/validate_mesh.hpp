// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hxs {

/// What validate_mesh() finds. Every list is ascending and holds the offending ids.
struct ValidationReport {
  std::vector<HexId> degenerate_hexes;          ///< a repeated vertex, or a corner Jacobian ≈ 0
  std::vector<HexId> inverted_hexes;            ///< some corner Jacobian < 0 (and not degenerate)
  std::vector<HexId> duplicate_hexes;           ///< same vertex set as an earlier hex
  std::vector<VertexId> duplicate_vertices;     ///< same coordinates as an earlier vertex
  std::vector<VertexId> unreferenced_vertices;  ///< used by no hex
  std::vector<QuadId> non_manifold_quads;       ///< in more than two hexes
  std::vector<EdgeId> non_manifold_edges;       ///< fan not a disc or half-disc
  std::vector<VertexId> non_manifold_vertices;  ///< hexes around it not face-connected, or boundary not one fan
  std::vector<EdgeId> open_boundary_edges;      ///< boundary edges with other than 2 boundary quads
  std::vector<QuadId> inconsistent_quads;       ///< interior quad seen with the same winding from both hexes
  /// False when a repeated vertex made topology undefined: the topological checks and the
  /// Euler characteristics below were skipped.
  bool topology_checked = false;
  int64_t num_vertices = 0, num_edges = 0, num_quads = 0, num_hexes = 0;
  int64_t num_boundary_vertices = 0, num_boundary_edges = 0, num_boundary_quads = 0;
  int64_t euler_volume = 0;    ///< V - E + F - H over referenced vertices
  int64_t euler_boundary = 0;  ///< Vb - Eb + Fb
  int64_t boundary_components = 0;
  int64_t genus = 0;  ///< total genus of the boundary surfaces: (2·components − χ_b) / 2

  /// A valid hex mesh for the algorithms: manifold, consistently oriented, no inverted,
  /// degenerate or duplicate hexes. Duplicate and unreferenced vertices are reported only.
  bool valid() const;
};

/// Validates a mesh. Linear time (plus a sort for duplicates).
ValidationReport validate_mesh(const HexMesh& mesh);

/// Corner Jacobian determinants (the 8 tets at the corners, in corner order), used for
/// inversion checks: det[(p_a - p_c), (p_b - p_c), (p_d - p_c)] over the corner's
/// right-handed neighbours hex_ref::kCornerTripod; positive for a well-shaped hex.
std::array<double, 8> corner_jacobians(const HexMesh& mesh, HexId h);

}  // namespace hxs
