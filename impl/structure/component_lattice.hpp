// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "structure/base_complex.hpp"

namespace hxs {

/// A base-complex component as a structured block: what re-parameterisation, spline fitting and
/// multi-block solvers consume. Lattice index (i, j, k) with i fastest.
struct ComponentLattice {
  std::array<int32_t, 3> dims{};  ///< hexes along i, j, k
  std::vector<int64_t> hexes;     ///< dims[0]·dims[1]·dims[2] hex ids in lattice order
  /// (dims[0]+1)(dims[1]+1)(dims[2]+1) mesh vertex ids in lattice order; vertex (i,j,k) is at
  /// index i + (dims[0]+1)·(j + (dims[1]+1)·k).
  std::vector<int64_t> vertices;

  int64_t vertex_index(int64_t i, int64_t j, int64_t k) const {
    return i + (dims[0] + 1) * (j + (dims[1] + 1) * k);
  }
};

/// The lattice of component `component` of `bc` (extracted from `mesh`): every hex at its block
/// position and every vertex at its lattice node, each hex's orientation in the block resolved
/// from the block walk's frames (BaseComplex::hex_frame). Throws Error(InvalidArgument) for a
/// degenerate component or an id out of range, Error(Internal) if two hexes disagree about a
/// lattice vertex (cannot happen for a component the walk accepted). Linear in the component.
ComponentLattice component_lattice(const HexMesh& mesh, const BaseComplex& bc, ComponentId component);

}  // namespace hxs
