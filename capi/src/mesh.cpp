// SPDX-License-Identifier: BSD-3-Clause
// hxs_mesh_*: creation, files, counts and copies.
#include <memory>

#include "core/hex_topology.hpp"
#include "core/mesh_limits.hpp"
#include "guard.hpp"
#include "handles.hpp"

using hxs::ErrorCode;
using hxs::capi::fail;
using hxs::capi::require;

static_assert(HXS_DATA_FLOAT64 == static_cast<int>(hxs::DataType::Float64) &&
                  HXS_DATA_INT32 == static_cast<int>(hxs::DataType::Int32) &&
                  HXS_DATA_INT64 == static_cast<int>(hxs::DataType::Int64),
              "data types");

namespace {

hxs::MeshFormat to_format(hxs_format f) {
  if (f < HXS_FORMAT_AUTO || f > HXS_FORMAT_ABAQUS)
    fail(ErrorCode::OutOfRange, "unknown format " + std::to_string(f));
  return static_cast<hxs::MeshFormat>(f);
}

// 0.1 callers' hxs_data_array (api_structs.hpp) has no num_entries and holds doubles: it is
// read as it was then, trusting the count as 0.1 did. Today's array says its entries and type.
hxs_data_array from_0_1(const hxs::capi::hxs_data_array_0_1& a, const hxs::HexMesh& mesh) {
  hxs_data_array out{};
  out.name = a.name;
  out.on_cells = a.on_cells;
  out.components = a.components;
  out.num_entries = a.on_cells ? mesh.num_hexes() : mesh.num_vertices();
  out.values = a.values;
  out.type = HXS_DATA_FLOAT64;
  return out;
}

template <class T>
void assign_integers(const T* values, size_t count, const char* name, std::vector<double>& out) {
  require(values, name);
  constexpr int64_t kExact = int64_t(1) << 53;  // integers beyond lose digits in a double
  out.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const int64_t v = values[i];
    if (v > kExact || v < -kExact)
      fail(ErrorCode::InvalidArgument, std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(v) +
                                           " is beyond 2^53, which arrays keep exactly");
    out[i] = static_cast<double>(v);
  }
}

hxs::DataArray to_array(const hxs_data_array& a, const hxs::HexMesh& mesh) {
  require(a.name, "array name");
  if (a.components < 1 || a.components > 9)
    fail(ErrorCode::InvalidArgument, std::string("array ") + a.name + " has " + std::to_string(a.components) +
                                         " components; 1..9 are allowed");
  const int64_t entries = a.on_cells ? mesh.num_hexes() : mesh.num_vertices();
  if (a.num_entries != entries)
    fail(ErrorCode::InvalidArgument, std::string("array ") + a.name + " has " + std::to_string(a.num_entries) +
                                         " entries; the mesh has " + std::to_string(entries) +
                                         (a.on_cells ? " hexes" : " vertices"));
  hxs::DataArray out;
  out.name = a.name;
  out.on_cells = a.on_cells != 0;
  out.components = a.components;
  const size_t count = static_cast<size_t>(entries) * static_cast<size_t>(a.components);
  if (a.type == HXS_DATA_FLOAT64) {
    require(a.values, "array values");
    out.values.assign(a.values, a.values + count);
  } else if (a.type == HXS_DATA_INT32) {
    out.type = hxs::DataType::Int32;
    assign_integers(a.int32_values, count, "array int32_values", out.values);
  } else if (a.type == HXS_DATA_INT64) {
    out.type = hxs::DataType::Int64;
    assign_integers(a.int64_values, count, "array int64_values", out.values);
  } else {
    fail(ErrorCode::OutOfRange, std::string("array ") + a.name + " has unknown type " + std::to_string(a.type));
  }
  return out;
}

/// caller_version: the release of the caller's hxs_write_options, which fixes the layout of
/// the hxs_data_array elements it points at.
std::vector<hxs::DataArray> to_arrays(const hxs_write_options& o, const char* caller_version,
                                      const hxs::HexMesh& mesh) {
  const size_t n = hxs::capi::checked_count(o.num_arrays, "options.num_arrays");
  if (n > 0) require(o.arrays, "options.arrays");
  const bool layout_0_1 = caller_version && std::string(caller_version) == "0.1";
  std::vector<hxs::DataArray> out;
  for (size_t i = 0; i < n; ++i) {
    const auto* old = reinterpret_cast<const hxs::capi::hxs_data_array_0_1*>(o.arrays);
    out.push_back(to_array(layout_0_1 ? from_0_1(old[i], mesh) : o.arrays[i], mesh));
  }
  return out;
}

}  // namespace

extern "C" {

hxs_status hxs_mesh_read(const char* path, const hxs_read_options* options, hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    require(out_mesh, "out_mesh");
    require(path, "path");
    const hxs_read_options o = hxs::capi::read_options(options, hxs_read_options_init, "options");
    hxs::ReadOptions ro;
    ro.format = to_format(o.format);
    ro.accept_hex_as_cell_type_10 = o.accept_hex_as_cell_type_10 != 0;
    hxs::ReadResult result = hxs::read_hex_mesh(path, ro);
    auto handle = std::make_unique<hxs_mesh_s>(std::move(result.mesh));
    if (o.keep_arrays) handle->arrays = std::move(result.arrays);
    handle->sets = std::move(result.sets);
    for (const std::string& note : result.notes) handle->read_notes += note + "\n";
    *out_mesh = handle.release();
  });
}

hxs_status hxs_mesh_create(const double* coordinates, hxs_id num_vertices, const hxs_id* hexes, hxs_id num_hexes,
                           hxs_mesh_t** out_mesh) {
  if (out_mesh) *out_mesh = nullptr;
  return hxs::capi::guarded([&] {
    require(out_mesh, "out_mesh");
    const size_t nv = hxs::capi::checked_count(num_vertices, "num_vertices");
    const size_t nh = hxs::capi::checked_count(num_hexes, "num_hexes");
    hxs::require_mesh_limit(num_vertices, "vertices");  // before copying anything
    hxs::require_mesh_limit(num_hexes, "hexes");
    if (nv > 0) require(coordinates, "coordinates");
    if (nh > 0) require(hexes, "hexes");
    std::vector<double> xyz(coordinates, coordinates + 3 * nv);
    std::vector<int64_t> ids(hexes, hexes + 8 * nh);
    *out_mesh = new hxs_mesh_s(hxs::HexMesh(std::move(xyz), std::move(ids)));
  });
}

hxs_status hxs_mesh_write(const hxs_mesh_t* mesh, const char* path, const hxs_write_options* options) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(path, "path");
    const hxs_write_options o = hxs::capi::read_options(options, hxs_write_options_init, "options");
    hxs::WriteOptions wo;
    wo.format = to_format(o.format);
    wo.binary = o.binary != 0;
    wo.arrays = to_arrays(o, hxs::capi::shipped_version(options), m.mesh);
    if (o.keep_read_arrays) wo.arrays.insert(wo.arrays.end(), m.arrays.begin(), m.arrays.end());
    wo.sets = m.sets;
    wo.gmsh_version = o.gmsh_version;
    hxs::write_hex_mesh(path, m.mesh, wo);
  });
}

void hxs_mesh_destroy(hxs_mesh_t* mesh) {
  if (!mesh || mesh->magic != hxs_mesh_s::kMagic) return;
  mesh->magic = 0;
  delete mesh;
}

hxs_status hxs_mesh_num_vertices(const hxs_mesh_t* mesh, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    *out_count = m.mesh.num_vertices();
  });
}

hxs_status hxs_mesh_num_hexes(const hxs_mesh_t* mesh, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    *out_count = m.mesh.num_hexes();
  });
}

hxs_status hxs_mesh_num_edges(const hxs_mesh_t* mesh, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    *out_count = m.mesh.topology().num_edges();
  });
}

hxs_status hxs_mesh_num_quads(const hxs_mesh_t* mesh, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    *out_count = m.mesh.topology().num_quads();
  });
}

hxs_status hxs_mesh_num_boundary_quads(const hxs_mesh_t* mesh, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    *out_count = static_cast<hxs_id>(m.mesh.topology().boundary_quads().size());
  });
}

hxs_status hxs_mesh_copy_vertices(const hxs_mesh_t* mesh, double* out_coordinates, hxs_id capacity,
                                  hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& xyz = hxs::capi::deref(mesh).mesh.coordinates();
    hxs::capi::copy_out(xyz.data(), xyz.size(), out_coordinates, capacity, out_required);
  });
}

hxs_status hxs_mesh_copy_hexes(const hxs_mesh_t* mesh, hxs_id* out_ids, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& ids = hxs::capi::deref(mesh).mesh.hexes();
    hxs::capi::copy_out(ids.data(), ids.size(), out_ids, capacity, out_required);
  });
}

hxs_status hxs_mesh_copy_boundary_quads(const hxs_mesh_t* mesh, hxs_id* out_ids, hxs_id capacity,
                                        hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& t = hxs::capi::deref(mesh).mesh.topology();
    std::vector<hxs_id> ids;
    ids.reserve(4 * t.boundary_quads().size());
    for (hxs::QuadId q : t.boundary_quads())
      for (hxs::VertexId v : t.quad_vertices(q)) ids.push_back(v.value());
    hxs::capi::copy_out(ids.data(), ids.size(), out_ids, capacity, out_required);
  });
}

hxs_status hxs_mesh_get_bounding_box(const hxs_mesh_t* mesh, double out_box[6]) {
  return hxs::capi::guarded([&] {
    const auto& xyz = hxs::capi::deref(mesh).mesh.coordinates();
    require(out_box, "out_box");
    double box[6] = {0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < xyz.size(); ++i) {
      const int k = static_cast<int>(i % 3);
      if (i < 3 || xyz[i] < box[k]) box[k] = xyz[i];
      if (i < 3 || xyz[i] > box[k + 3]) box[k + 3] = xyz[i];
    }
    std::copy(box, box + 6, out_box);
  });
}

hxs_status hxs_mesh_copy_read_notes(const hxs_mesh_t* mesh, char* out_text, size_t capacity, size_t* out_required) {
  return hxs::capi::guarded([&] {
    hxs::capi::copy_string(hxs::capi::deref(mesh).read_notes, out_text, capacity, out_required);
  });
}

hxs_status hxs_mesh_num_arrays(const hxs_mesh_t* mesh, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_count, "out_count");
    *out_count = static_cast<hxs_id>(m.arrays.size());
  });
}

namespace {
const hxs::DataArray& array_at(const hxs_mesh_s& m, hxs_id index) {
  if (index < 0 || static_cast<size_t>(index) >= m.arrays.size())
    fail(ErrorCode::OutOfRange, "array " + std::to_string(index) + " of " + std::to_string(m.arrays.size()));
  return m.arrays[static_cast<size_t>(index)];
}
}  // namespace

hxs_status hxs_mesh_get_array_info(const hxs_mesh_t* mesh, hxs_id index, const char** out_name, int32_t* out_on_cells,
                                   int32_t* out_components) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_name, "out_name");
    require(out_on_cells, "out_on_cells");
    require(out_components, "out_components");
    const hxs::DataArray& a = array_at(m, index);
    *out_name = a.name.c_str();
    *out_on_cells = a.on_cells ? 1 : 0;
    *out_components = a.components;
  });
}

hxs_status hxs_mesh_copy_array(const hxs_mesh_t* mesh, hxs_id index, double* out_values, hxs_id capacity,
                               hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs::DataArray& a = array_at(hxs::capi::deref(mesh), index);
    hxs::capi::copy_out(a.values.data(), a.values.size(), out_values, capacity, out_required);
  });
}

hxs_status hxs_mesh_get_array_type(const hxs_mesh_t* mesh, hxs_id index, hxs_data_type* out_type) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_type, "out_type");
    *out_type = static_cast<hxs_data_type>(array_at(m, index).type);  // same values (hxs::DataType)
  });
}

hxs_status hxs_mesh_copy_array_int64(const hxs_mesh_t* mesh, hxs_id index, int64_t* out_values, hxs_id capacity,
                                     hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs::DataArray& a = array_at(hxs::capi::deref(mesh), index);
    if (a.type == hxs::DataType::Float64)
      fail(ErrorCode::InvalidArgument, "array " + a.name + " holds doubles; hxs_mesh_copy_array copies them");
    hxs::capi::copy_out(a.values.data(), a.values.size(), out_values, capacity, out_required);
  });
}

}  // extern "C"
