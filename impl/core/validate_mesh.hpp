// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/vertex_edges.hpp"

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
  HexId repeated_vertex_hex;  ///< the first hex that repeats a vertex; invalid if none
  int64_t num_vertices = 0, num_edges = 0, num_quads = 0, num_hexes = 0;
  int64_t num_boundary_vertices = 0, num_boundary_edges = 0, num_boundary_quads = 0;
  int64_t euler_volume = 0;    ///< V - E + F - H over referenced vertices
  int64_t euler_boundary = 0;  ///< Vb - Eb + Fb
  int64_t boundary_components = 0;
  int64_t genus = 0;  ///< total genus of the boundary surfaces: (2·components − χ_b) / 2

  /// Valid for every algorithm: valid_for_structure() and no inverted or degenerate hexes.
  /// Duplicate and unreferenced vertices are reported only.
  bool valid() const;
  /// Valid for structure: structure_problem() finds nothing.
  bool valid_for_structure() const;
};

/// Validates a mesh. Linear time (plus a sort for duplicates).
ValidationReport validate_mesh(const HexMesh& mesh);

/// The one definition of "valid for structure", used by validation (valid_for_structure()),
/// `hexstruct info`, structure extraction and every operation built on it (remesh, optimise,
/// simplify, align): topology is defined (no hex repeats a vertex), no two hexes have the same
/// vertices, every quad is in at most two hexes, the hexes around every edge form a disc or
/// half-disc and around every vertex a ball or half-ball, the boundary is closed, and the
/// hexes are consistently oriented (each interior quad wound oppositely by its two hexes).
/// Inverted, degenerate or badly shaped hexes and duplicate or unreferenced vertices are fine.
/// Returns "" when `r` (from validate_mesh() or validate_for_structure() on `mesh`) shows
/// none of these problems, else a message naming the first one and how many there are.
std::string structure_problem(const HexMesh& mesh, const ValidationReport& r);

/// Only the checks structure_problem() reads (no geometry, no duplicate vertices, no Euler
/// characteristics): linear time, for operations that need a mesh valid for structure; on
/// `threads` threads (0 = all), the same result for any number.
ValidationReport validate_for_structure(const HexMesh& mesh, const VertexEdges& vertex_edges, int threads = 0);

/// Throws Error(InvalidMesh) with structure_problem()'s message unless the mesh is valid for
/// structure.
void require_valid_for_structure(const HexMesh& mesh, const VertexEdges& vertex_edges, int threads = 0);

/// Corner Jacobian determinants (the 8 tets at the corners, in corner order), used for
/// inversion checks: det[(p_a - p_c), (p_b - p_c), (p_d - p_c)] over the corner's
/// right-handed neighbours hex_ref::kCornerTripod; positive for a well-shaped hex.
std::array<double, 8> corner_jacobians(const HexMesh& mesh, HexId h);

}  // namespace hxs
