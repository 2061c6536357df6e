// SPDX-License-Identifier: BSD-3-Clause
// hxs_structure_*: block lattices, their interfaces, and the multi-block files.
#include "core/io/block_lattice_io.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "structure/block_interfaces.hpp"

using hxs::ErrorCode;
using hxs::capi::fail;
using hxs::capi::require;

namespace {

const hxs::HexMesh& matching_mesh(const hxs::Structure& s, const hxs_mesh_t* mesh) {
  const hxs::HexMesh& m = hxs::capi::deref(mesh).mesh;
  if (m.num_vertices() != s.num_vertices || m.num_hexes() != s.num_hexes)
    fail(ErrorCode::InvalidArgument, "the mesh (" + std::to_string(m.num_vertices()) + " vertices, " +
                                         std::to_string(m.num_hexes()) + " hexes) is not the one the structure was "
                                         "extracted from (" + std::to_string(s.num_vertices) + ", " +
                                         std::to_string(s.num_hexes) + ")");
  return m;
}

hxs::ComponentId checked_component(const hxs::Structure& s, hxs_id component) {
  if (component < 0 || component >= s.base_complex.num_components())
    fail(ErrorCode::OutOfRange, "component " + std::to_string(component) + " of " +
                                    std::to_string(s.base_complex.num_components()));
  if (s.base_complex.is_degenerate(hxs::ComponentId(component)))
    fail(ErrorCode::InvalidArgument, "component " + std::to_string(component) + " is degenerate (not a block)");
  return hxs::ComponentId(component);
}

std::vector<hxs::BlockInterface> interfaces(const hxs::Structure& s, const hxs::HexMesh& m) {
  return hxs::block_interfaces(s.base_complex, hxs::component_lattices(m, s.base_complex));
}

}  // namespace

extern "C" {

hxs_status hxs_structure_copy_lattice_hexes(const hxs_structure_t* structure, hxs_id component, hxs_id* out_hexes,
                                            hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs::Structure& s = hxs::capi::deref(structure).structure;
    if (!out_hexes) require(out_required, "out_required");
    const hxs::ComponentId c = checked_component(s, component);
    const hxs::BaseComplex& bc = s.base_complex;
    const auto d = bc.component_dims[static_cast<size_t>(c.value())];
    std::vector<hxs_id> hexes(static_cast<size_t>(int64_t(d[0]) * d[1] * d[2]), -1);
    for (const hxs::HexId h : bc.component_hex_list(c)) {
      const auto p = bc.ijk(h);
      hexes[static_cast<size_t>(p[0] + int64_t(d[0]) * (p[1] + int64_t(d[1]) * p[2]))] = h.value();
    }
    hxs::capi::copy_out(hexes.data(), hexes.size(), out_hexes, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_lattice_vertices(const hxs_structure_t* structure, const hxs_mesh_t* mesh,
                                               hxs_id component, hxs_id* out_vertices, hxs_id capacity,
                                               hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs::Structure& s = hxs::capi::deref(structure).structure;
    const hxs::HexMesh& m = matching_mesh(s, mesh);
    if (!out_vertices) require(out_required, "out_required");
    const hxs::ComponentLattice l = hxs::component_lattice(m, s.base_complex, checked_component(s, component));
    hxs::capi::copy_out(l.vertices.data(), l.vertices.size(), out_vertices, capacity, out_required);
  });
}

hxs_status hxs_structure_num_block_interfaces(const hxs_structure_t* structure, const hxs_mesh_t* mesh,
                                              hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const hxs::Structure& s = hxs::capi::deref(structure).structure;
    const hxs::HexMesh& m = matching_mesh(s, mesh);
    require(out_count, "out_count");
    *out_count = static_cast<hxs_id>(interfaces(s, m).size());
  });
}

hxs_status hxs_structure_copy_block_interfaces(const hxs_structure_t* structure, const hxs_mesh_t* mesh,
                                               hxs_id* out_values, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs::Structure& s = hxs::capi::deref(structure).structure;
    const hxs::HexMesh& m = matching_mesh(s, mesh);
    if (!out_values) require(out_required, "out_required");
    std::vector<hxs_id> flat;
    for (const hxs::BlockInterface& f : interfaces(s, m)) {
      flat.insert(flat.end(), {f.patch, f.component[0], f.component[1], f.side[0], f.side[1]});
      for (int k = 0; k < 2; ++k) {
        flat.insert(flat.end(), f.begin[static_cast<size_t>(k)].begin(), f.begin[static_cast<size_t>(k)].end());
        flat.insert(flat.end(), f.end[static_cast<size_t>(k)].begin(), f.end[static_cast<size_t>(k)].end());
      }
      flat.insert(flat.end(), f.transform.begin(), f.transform.end());
    }
    hxs::capi::copy_out(flat.data(), flat.size(), out_values, capacity, out_required);
  });
}

hxs_status hxs_structure_write_blocks(const hxs_structure_t* structure, const hxs_mesh_t* mesh, const char* path) {
  return hxs::capi::guarded([&] {
    const hxs::Structure& s = hxs::capi::deref(structure).structure;
    const hxs::HexMesh& m = matching_mesh(s, mesh);
    require(path, "path");
    const std::vector<hxs::ComponentLattice> lattices = hxs::component_lattices(m, s.base_complex);
    std::vector<hxs::BlockLatticeData> blocks;
    std::vector<int64_t> block_of(lattices.size(), -1);
    for (size_t c = 0; c < lattices.size(); ++c) {
      if (lattices[c].vertices.empty()) continue;
      block_of[c] = static_cast<int64_t>(blocks.size());
      hxs::BlockLatticeData b;
      b.name = "component_" + std::to_string(c);
      b.dims = {lattices[c].dims[0], lattices[c].dims[1], lattices[c].dims[2]};
      b.vertices = lattices[c].vertices;
      b.hexes = lattices[c].hexes;
      blocks.push_back(std::move(b));
    }
    std::vector<hxs::BlockConnectionData> connections;
    for (const hxs::BlockInterface& f : hxs::block_interfaces(s.base_complex, lattices)) {
      hxs::BlockConnectionData c;
      c.block = {block_of[static_cast<size_t>(f.component[0])], block_of[static_cast<size_t>(f.component[1])]};
      c.begin = f.begin;
      c.end = f.end;
      c.transform = f.transform;
      connections.push_back(c);
    }
    hxs::write_block_lattices(path, m, blocks, connections);
  });
}

}  // extern "C"
