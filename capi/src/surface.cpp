// SPDX-License-Identifier: BSD-3-Clause
// hxs_surface_*: triangle surfaces.
#include <memory>

#include "guard.hpp"
#include "handles.hpp"

using hxs::capi::require;

extern "C" {

hxs_status hxs_surface_read(const char* path, hxs_surface_t** out_surface) {
  if (out_surface) *out_surface = nullptr;
  return hxs::capi::guarded([&] {
    require(out_surface, "out_surface");
    require(path, "path");
    auto handle = std::make_unique<hxs_surface_s>();
    handle->surface = hxs::read_triangle_surface(path);
    *out_surface = handle.release();
  });
}

hxs_status hxs_surface_num_vertices(const hxs_surface_t* surface, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& s = hxs::capi::deref(surface);
    require(out_count, "out_count");
    *out_count = s.surface.num_vertices();
  });
}

hxs_status hxs_surface_num_triangles(const hxs_surface_t* surface, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& s = hxs::capi::deref(surface);
    require(out_count, "out_count");
    *out_count = s.surface.num_triangles();
  });
}

hxs_status hxs_surface_copy_vertices(const hxs_surface_t* surface, double* out_coordinates, hxs_id capacity,
                                     hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& xyz = hxs::capi::deref(surface).surface.coordinates;
    hxs::capi::copy_out(xyz.data(), xyz.size(), out_coordinates, capacity, out_required);
  });
}

hxs_status hxs_surface_copy_triangles(const hxs_surface_t* surface, hxs_id* out_ids, hxs_id capacity,
                                      hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& ids = hxs::capi::deref(surface).surface.triangles;
    hxs::capi::copy_out(ids.data(), ids.size(), out_ids, capacity, out_required);
  });
}

void hxs_surface_destroy(hxs_surface_t* surface) {
  if (!surface || surface->magic != hxs_surface_s::kMagic) return;
  surface->magic = 0;
  delete surface;
}

}  // extern "C"
