// SPDX-License-Identifier: BSD-3-Clause
// Solver integration: boundary faces, node/side sets and element blocks, meshes from solver
// arrays.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/io/mesh_sets.hpp"
#include "core/mesh_limits.hpp"
#include "guard.hpp"
#include "handles.hpp"

using hxs::ErrorCode;
using hxs::capi::fail;
using hxs::capi::require;

namespace {

void check_kind(hxs_set_kind kind) {
  if (kind != HXS_SET_NODE && kind != HXS_SET_SIDE && kind != HXS_SET_ELEMENT_BLOCK)
    fail(ErrorCode::OutOfRange, "unknown set kind " + std::to_string(kind));
}

size_t num_sets(const hxs::MeshSets& s, hxs_set_kind kind) {
  return kind == HXS_SET_NODE ? s.node_sets.size() : kind == HXS_SET_SIDE ? s.side_sets.size() : s.element_blocks.size();
}

size_t checked_index(const hxs::MeshSets& s, hxs_set_kind kind, hxs_id index) {
  check_kind(kind);
  if (index < 0 || static_cast<size_t>(index) >= num_sets(s, kind))
    fail(ErrorCode::OutOfRange, "set " + std::to_string(index) + " of " + std::to_string(num_sets(s, kind)));
  return static_cast<size_t>(index);
}

std::unique_ptr<hxs_mesh_s> copy_of(const hxs_mesh_s& m) {
  auto out = std::make_unique<hxs_mesh_s>(m.mesh);
  out->arrays = m.arrays;
  out->sets = m.sets;
  out->read_notes = m.read_notes;
  return out;
}

template <class Set>
void put(std::vector<Set>& sets, Set s) {
  for (Set& old : sets)
    if (old.id == s.id) {
      old = std::move(s);
      return;
    }
  sets.push_back(std::move(s));
}

}  // namespace

extern "C" {

hxs_status hxs_mesh_copy_boundary_faces(const hxs_mesh_t* mesh, hxs_id* out_faces, hxs_id capacity,
                                        hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    if (!out_faces) require(out_required, "out_required");
    const std::vector<hxs::HexFace> faces = hxs::boundary_faces(m.mesh);
    std::vector<hxs_id> flat;
    flat.reserve(2 * faces.size());
    for (const hxs::HexFace& f : faces) {
      flat.push_back(f.hex);
      flat.push_back(f.face);
    }
    hxs::capi::copy_out(flat.data(), flat.size(), out_faces, capacity, out_required);
  });
}

hxs_status hxs_mesh_num_sets(const hxs_mesh_t* mesh, hxs_set_kind kind, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    check_kind(kind);
    *out_count = static_cast<hxs_id>(num_sets(m.sets, kind));
  });
}

hxs_status hxs_mesh_get_set_info(const hxs_mesh_t* mesh, hxs_set_kind kind, hxs_id index, hxs_id* out_id,
                                 const char** out_name, hxs_id* out_size) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_id, "out_id");
    require(out_name, "out_name");
    require(out_size, "out_size");
    const size_t i = checked_index(m.sets, kind, index);
    if (kind == HXS_SET_NODE) {
      *out_id = m.sets.node_sets[i].id, *out_name = m.sets.node_sets[i].name.c_str();
      *out_size = static_cast<hxs_id>(m.sets.node_sets[i].vertices.size());
    } else if (kind == HXS_SET_SIDE) {
      *out_id = m.sets.side_sets[i].id, *out_name = m.sets.side_sets[i].name.c_str();
      *out_size = static_cast<hxs_id>(m.sets.side_sets[i].sides.size());
    } else {
      *out_id = m.sets.element_blocks[i].id, *out_name = m.sets.element_blocks[i].name.c_str();
      *out_size = static_cast<hxs_id>(m.sets.element_blocks[i].hexes.size());
    }
  });
}

hxs_status hxs_mesh_copy_node_set(const hxs_mesh_t* mesh, hxs_id index, hxs_id* out_vertices, hxs_id capacity,
                                  hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    if (!out_vertices) require(out_required, "out_required");
    const auto& v = m.sets.node_sets[checked_index(m.sets, HXS_SET_NODE, index)].vertices;
    hxs::capi::copy_out(v.data(), v.size(), out_vertices, capacity, out_required);
  });
}

hxs_status hxs_mesh_copy_side_set(const hxs_mesh_t* mesh, hxs_id index, hxs_id* out_sides, hxs_id capacity,
                                  hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    if (!out_sides) require(out_required, "out_required");
    std::vector<hxs_id> flat;
    for (const hxs::HexFace& f : m.sets.side_sets[checked_index(m.sets, HXS_SET_SIDE, index)].sides) {
      flat.push_back(f.hex);
      flat.push_back(f.face);
    }
    hxs::capi::copy_out(flat.data(), flat.size(), out_sides, capacity, out_required);
  });
}

hxs_status hxs_mesh_copy_element_block(const hxs_mesh_t* mesh, hxs_id index, hxs_id* out_hexes, hxs_id capacity,
                                       hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    if (!out_hexes) require(out_required, "out_required");
    const auto& v = m.sets.element_blocks[checked_index(m.sets, HXS_SET_ELEMENT_BLOCK, index)].hexes;
    hxs::capi::copy_out(v.data(), v.size(), out_hexes, capacity, out_required);
  });
}

hxs_status hxs_mesh_with_node_set(const hxs_mesh_t* mesh, hxs_id id, const char* name, const hxs_id* vertices,
                                  hxs_id count, hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_mesh, "out_mesh");
    require(name, "name");
    const size_t n = hxs::capi::checked_count(count, "count");
    if (n > 0) require(vertices, "vertices");
    auto out = copy_of(m);
    put(out->sets.node_sets, hxs::NodeSet{id, name, std::vector<int64_t>(vertices, vertices + n)});
    hxs::validate_mesh_sets(out->mesh, out->sets);
    *out_mesh = out.release();
  });
}

hxs_status hxs_mesh_with_side_set(const hxs_mesh_t* mesh, hxs_id id, const char* name, const hxs_id* hexes,
                                  const hxs_id* faces, hxs_id count, hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_mesh, "out_mesh");
    require(name, "name");
    const size_t n = hxs::capi::checked_count(count, "count");
    if (n > 0) {
      require(hexes, "hexes");
      require(faces, "faces");
    }
    auto out = copy_of(m);
    hxs::SideSet s{id, name, {}};
    for (size_t k = 0; k < n; ++k) {
      if (faces[k] < 0 || faces[k] > 5) fail(ErrorCode::InvalidArgument, "side " + std::to_string(k) + " has face " + std::to_string(faces[k]));
      s.sides.push_back({hexes[k], static_cast<int>(faces[k])});
    }
    put(out->sets.side_sets, std::move(s));
    hxs::validate_mesh_sets(out->mesh, out->sets);
    *out_mesh = out.release();
  });
}

hxs_status hxs_mesh_with_element_block(const hxs_mesh_t* mesh, hxs_id id, const char* name, const hxs_id* hexes,
                                       hxs_id count, hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_mesh, "out_mesh");
    require(name, "name");
    const size_t n = hxs::capi::checked_count(count, "count");
    if (n > 0) require(hexes, "hexes");
    auto out = copy_of(m);
    std::vector<int64_t> sorted(hexes, hexes + n);
    std::sort(sorted.begin(), sorted.end());
    put(out->sets.element_blocks, hxs::ElementBlock{id, name, std::move(sorted)});
    hxs::validate_mesh_sets(out->mesh, out->sets);
    *out_mesh = out.release();
  });
}

hxs_status hxs_mesh_with_blocks_from_labels(const hxs_mesh_t* mesh, const hxs_id* labels, hxs_id count,
                                            hxs_id id_offset, const char* name_prefix, hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_mesh, "out_mesh");
    require(name_prefix, "name_prefix");
    const size_t n = hxs::capi::checked_count(count, "count");
    if (n > 0) require(labels, "labels");
    auto out = copy_of(m);
    out->sets.element_blocks =
        hxs::blocks_from_labels(m.mesh, std::vector<int64_t>(labels, labels + n), id_offset, name_prefix);
    *out_mesh = out.release();
  });
}

hxs_status hxs_mesh_create_from(const hxs_mesh_arrays* arrays, hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    require(out_mesh, "out_mesh");
    const hxs_mesh_arrays a = hxs::capi::read_options(arrays, hxs_mesh_arrays_init, "arrays");
    const size_t nv = hxs::capi::checked_count(a.num_vertices, "num_vertices");
    const size_t nh = hxs::capi::checked_count(a.num_hexes, "num_hexes");
    hxs::require_mesh_limit(a.num_vertices, "vertices");  // before copying anything
    hxs::require_mesh_limit(a.num_hexes, "hexes");
    if (nv > std::numeric_limits<size_t>::max() / 24 || nh > std::numeric_limits<size_t>::max() / 64)
      fail(ErrorCode::InvalidArgument, "absurd mesh size");
    if (a.id_base != 0 && a.id_base != 1) fail(ErrorCode::InvalidArgument, "id_base must be 0 or 1");
    const bool interleaved = a.xyz != nullptr;
    const bool separate = a.x || a.y || a.z;
    if (interleaved == separate && nv > 0) fail(ErrorCode::InvalidArgument, "give either xyz or all of x, y, z");
    if (separate && (!a.x || !a.y || !a.z)) fail(ErrorCode::InvalidArgument, "x, y and z must all be given");
    if ((a.hexes32 != nullptr) == (a.hexes64 != nullptr) && nh > 0)
      fail(ErrorCode::InvalidArgument, "give exactly one of hexes32 and hexes64");
    std::vector<double> xyz(3 * nv);
    for (size_t v = 0; v < nv; ++v) {
      xyz[3 * v] = interleaved ? a.xyz[3 * v] : a.x[v];
      xyz[3 * v + 1] = interleaved ? a.xyz[3 * v + 1] : a.y[v];
      xyz[3 * v + 2] = interleaved ? a.xyz[3 * v + 2] : a.z[v];
    }
    std::vector<int64_t> ids(8 * nh);
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = (a.hexes32 ? a.hexes32[i] : a.hexes64[i]) - a.id_base;
    *out_mesh = new hxs_mesh_s(hxs::HexMesh(std::move(xyz), std::move(ids)));
  });
}

}  // extern "C"
