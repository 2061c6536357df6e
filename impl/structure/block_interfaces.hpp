// SPDX-License-Identifier: BSD-3-Clause
// Face-to-face connectivity between the block lattices of base-complex components (what a
// multi-block solver or a spline fitter glues blocks with). Every patch between two
// non-degenerate components (or between two sides of one component) is one interface: the
// side of each block it covers, the vertex index range on each, and the index transform in
// the CGNS 1-to-1 convention. Built on component_lattice().
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "structure/base_complex.hpp"
#include "structure/component_lattice.hpp"

namespace hxs {

struct BlockInterface {
  int64_t patch = -1;
  std::array<int64_t, 2> component{};  ///< block a, block b
  /// Side of each block (0..5 = -i, +i, -j, +j, -k, +k).
  std::array<int32_t, 2> side{};
  /// Vertex index (i, j, k) ranges, inclusive, 0-based, of the shared face in each block;
  /// begin[0] corresponds to begin[1], end[0] to end[1].
  std::array<std::array<int64_t, 3>, 2> begin{};
  std::array<std::array<int64_t, 3>, 2> end{};
  /// CGNS "Transform": index axis d of block a runs along axis |transform[d]| - 1 of block b,
  /// in the direction of the sign. For a vertex at index x of a on the face,
  /// b's index = begin[1] + T (x - begin[0]) with T the signed permutation matrix.
  std::array<int32_t, 3> transform{};
};

/// Lattices of every component, in component order; degenerate components get an empty
/// lattice (dims 0). Linear in the mesh.
std::vector<ComponentLattice> component_lattices(const HexMesh& mesh, const BaseComplex& bc);

/// The interfaces, in patch order. `lattices` as component_lattices() returns. Patches whose
/// lattices do not match vertex by vertex (which a valid base-complex never has) are left
/// out. Linear in the total patch size.
std::vector<BlockInterface> block_interfaces(const BaseComplex& bc, const std::vector<ComponentLattice>& lattices);

/// b's vertex index of a's index x under an interface (x on a's face).
std::array<int64_t, 3> map_to_b(const BlockInterface& f, const std::array<int64_t, 3>& x);

}  // namespace hxs
