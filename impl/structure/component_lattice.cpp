// SPDX-License-Identifier: BSD-3-Clause
#include "structure/component_lattice.hpp"

#include <string>

#include "core/error.hpp"

namespace hxs {

ComponentLattice component_lattice(const HexMesh& mesh, const BaseComplex& bc, ComponentId component) {
  const int64_t c = component.value();
  if (c < 0 || c >= bc.num_components())
    throw Error(ErrorCode::OutOfRange, "component " + std::to_string(c) + " of " + std::to_string(bc.num_components()));
  if (bc.is_degenerate(component))
    throw Error(ErrorCode::InvalidArgument, "component " + std::to_string(c) + " is not a topological cube");
  ComponentLattice lattice;
  lattice.dims = bc.component_dims[static_cast<size_t>(c)];
  const int64_t ni = lattice.dims[0], nj = lattice.dims[1], nk = lattice.dims[2];
  lattice.hexes.assign(static_cast<size_t>(ni * nj * nk), -1);
  lattice.vertices.assign(static_cast<size_t>((ni + 1) * (nj + 1) * (nk + 1)), -1);
  for (HexId h : bc.component_hex_list(component)) {
    const auto p = bc.ijk(h);
    lattice.hexes[static_cast<size_t>(p[0] + ni * (p[1] + nj * p[2]))] = h.value();
    const uint16_t frame = bc.hex_frame[static_cast<size_t>(h.value())];
    for (int corner = 0; corner < 8; ++corner) {
      const int d = hex_block_corner_offset(frame, corner);
      int64_t& slot = lattice.vertices[static_cast<size_t>(
          lattice.vertex_index(p[0] + (d & 1), p[1] + ((d >> 1) & 1), p[2] + ((d >> 2) & 1)))];
      const int64_t v = mesh.hex_vertex(h, corner).value();
      if (slot >= 0 && slot != v)
        throw Error(ErrorCode::Internal, "component " + std::to_string(c) + ": hexes disagree about a lattice vertex");
      slot = v;
    }
  }
  return lattice;
}

}  // namespace hxs
