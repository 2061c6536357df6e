// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <string>

#include "core/hex_mesh.hpp"

namespace hxs {

/// What a removal must keep (dissertation §6.2.3), measured on the input once.
struct TopologyInvariants {
  int64_t euler_volume = 0;    ///< V − E + F − H
  int64_t euler_boundary = 0;  ///< Vb − Eb + Fb
  int64_t boundary_components = 0;
  int64_t max_interior_valence = 0;  ///< allowed maximum (input maximum + 1, or relaxed)
  int64_t max_boundary_valence = 0;
  /// Defects the input already has are tolerated, but not more of them: interior edges of
  /// valence < 3, boundary vertices in fewer than 3 boundary quads.
  int64_t low_valence_interior_edges = 0;
  int64_t low_valence_boundary_vertices = 0;
};

/// The input's invariants. `max_valence` > 0 replaces the default bound (1 + the input's
/// largest interior edge valence; boundary edges: 1 + the input's largest boundary valence)
/// for both kinds of edge — the relaxation of Fig. 6.17. Throws Error(InvalidMesh) for a mesh
/// that is not a valid manifold to begin with, naming the problem.
TopologyInvariants measure_invariants(const HexMesh& mesh, int64_t max_valence = 0);

/// Empty when `mesh` may follow from a removal: manifold (every quad in at most two hexes, edge
/// and vertex neighbourhoods discs or half-discs, closed boundary, consistent orientation), no
/// duplicate hexes, both Euler characteristics and the number of boundary surfaces unchanged,
/// interior edge valence in [3, max], boundary edge valence ≤ max, every boundary vertex in at
/// least 3 boundary quads (no more exceptions to the two lower bounds than the input had). Otherwise the first violation, in words. Linear (plus a sort).
std::string check_removal_result(const HexMesh& mesh, const TopologyInvariants& invariants);

}  // namespace hxs
