// SPDX-License-Identifier: BSD-3-Clause
// The C boundary of libhexstruct_generate: options and reports converted, the input read and
// the output built through hexstruct.h only (no libhexstruct internals cross); failures are
// recorded with hxs_set_error(), so hxs_last_error() explains them as any other call's.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "api_structs_generate.hpp"
#include "core/error.hpp"
#include "core/memory_budget.hpp"
#include "generate/generate_sweep.hpp"
#include "hexstruct/generate.h"
#include "hexstruct/hexstruct.h"

namespace {

[[noreturn]] void fail(hxs::ErrorCode code, const std::string& message) { throw hxs::Error(code, message); }

// A libhexstruct call that failed: its status and message become ours.
void check(hxs_status status, const char* what) {
  if (status != HXS_OK) fail(static_cast<hxs::ErrorCode>(status), std::string(what) + ": " + hxs_last_error());
}

template <class F>
hxs_status guarded(F&& f) noexcept {
  try {
    f();
    return HXS_OK;
  } catch (const hxs::Error& e) {
    return hxs_set_error(static_cast<hxs_status>(e.code()), e.what());
  } catch (const std::bad_alloc&) {
    return hxs_set_error(HXS_ERROR_OUT_OF_MEMORY, "out of memory");
  } catch (const std::exception& e) {
    return hxs_set_error(HXS_ERROR_INTERNAL, (std::string("internal error: ") + e.what()).c_str());
  } catch (...) {
    return hxs_set_error(HXS_ERROR_INTERNAL, "internal error: unknown exception");
  }
}

// struct_size must be one a release shipped (capi/api: api_structs_generate.hpp).
template <class T>
void check_struct_size(const T* given, const char* name) {
  size_t count = 0;
  const hxs::capi::ShippedSize* sizes = hxs::capi::shipped_sizes(given, &count);
  for (size_t i = 0; i < count; ++i)
    if (given->struct_size == sizes[i].size) return;
  fail(hxs::ErrorCode::VersionMismatch, std::string(name) + ".struct_size " + std::to_string(given->struct_size) +
                                            " is not a size any release shipped (call its _init function first)");
}

// Reads the caller's options: only the bytes inside struct_size, the rest defaults.
hxs_generate_options read_options(const hxs_generate_options* in) {
  hxs_generate_options o;
  hxs_generate_options_init(&o);
  if (!in) return o;
  check_struct_size(in, "options");
  std::memcpy(static_cast<void*>(&o), in, in->struct_size);
  o.struct_size = sizeof o;
  return o;
}

// The memory budget against the tet mesh and the hex mesh asked for. The tets are graded: a
// shell of about 7.5 tets per boundary triangle of the surface edge (edge_fraction × the
// bounding-box diagonal; 0.433 edge² per triangle), and inside at most the box filled at the
// interior edge (about 8.5 tets per edge³); the shared sphere's 0.70M tets are estimated as
// 0.93M. Out-of-range options and ids are left to generate_sweep(), which names them.
void check_budget(const hxs_generate_options& o, const double* xyz, hxs_id num_vertices, const hxs_id* triangles,
                  hxs_id num_triangles) {
  if (o.memory_limit_bytes == 0 || num_vertices <= 0 || !(o.edge_fraction >= 1e-4 && o.edge_fraction <= 0.2)) return;
  double lo[3] = {xyz[0], xyz[1], xyz[2]}, hi[3] = {xyz[0], xyz[1], xyz[2]};
  for (hxs_id i = 1; i < num_vertices; ++i)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], xyz[3 * i + k]), hi[k] = std::max(hi[k], xyz[3 * i + k]);
  double area = 0;
  for (hxs_id t = 0; t < num_triangles; ++t) {
    const hxs_id* v = triangles + 3 * t;
    if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] >= num_vertices || v[1] >= num_vertices || v[2] >= num_vertices) continue;
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k) e1[k] = xyz[3 * v[1] + k] - xyz[3 * v[0] + k], e2[k] = xyz[3 * v[2] + k] - xyz[3 * v[0] + k];
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  const double a = hi[0] - lo[0], b = hi[1] - lo[1], c = hi[2] - lo[2];
  const double diagonal = std::sqrt(a * a + b * b + c * c);
  const double edge = o.edge_fraction * diagonal;
  const double inner = std::max(edge, o.interior_edge_fraction * diagonal);
  const double tets = edge > 0 && std::isfinite(area) ? 7.5 * area / (0.433 * edge * edge) + 8.5 * a * b * c / (inner * inner * inner) : 0;
  const double hexes = o.resolution[0] > 0 ? double(o.resolution[0]) * double(o.resolution[1]) * double(o.resolution[2])
                                           : double(o.target_hexes);
  hxs::MemoryBudget(o.memory_limit_bytes).require(hxs::MemoryEstimate::generate(tets, hexes), "sweep generation");
}

hxs::SweepExtremum extremum(const double* points, hxs_id num_points, double radius, const hxs_id* ids, hxs_id num_ids,
                            int32_t use_plane, const double* plane_point, const double* plane_normal, const char* which) {
  if (num_points < 0 || num_ids < 0 || (num_points > 0 && !points) || (num_ids > 0 && !ids))
    fail(hxs::ErrorCode::InvalidArgument, std::string(which) + " points/ids: NULL array or negative count");
  hxs::SweepExtremum e;
  for (hxs_id i = 0; i < num_points; ++i) e.points.push_back({{points[3 * i], points[3 * i + 1], points[3 * i + 2]}});
  e.radius = radius;
  e.vertex_ids.assign(ids, ids + num_ids);
  e.use_plane = use_plane != 0;
  for (int d = 0; d < 3; ++d) e.plane_point[d] = plane_point[d], e.plane_normal[d] = plane_normal[d];
  return e;
}

void sweep(const double* coordinates, hxs_id num_vertices, const hxs_id* triangles, hxs_id num_triangles,
           const hxs_generate_options* options, hxs_mesh_t** out_mesh, hxs_generate_report* report) {
  if (!out_mesh) fail(hxs::ErrorCode::InvalidArgument, "out_mesh is NULL");
  *out_mesh = nullptr;
  if (!report) fail(hxs::ErrorCode::InvalidArgument, "report is NULL");
  check_struct_size(report, "report");
  if (num_vertices < 0 || num_triangles < 0 || (num_vertices > 0 && !coordinates) || (num_triangles > 0 && !triangles))
    fail(hxs::ErrorCode::InvalidArgument, "surface arrays: NULL pointer with a non-zero count, or a negative count");
  const hxs_generate_options o = read_options(options);
  check_budget(o, coordinates, num_vertices, triangles, num_triangles);
  hxs::TriangleSurface surface;
  surface.coordinates.assign(coordinates, coordinates + 3 * num_vertices);
  surface.triangles.assign(triangles, triangles + 3 * num_triangles);
  hxs::SweepOptions so;
  so.minimum = extremum(o.min_points, o.num_min_points, o.min_radius, o.min_vertex_ids, o.num_min_vertex_ids,
                        o.min_use_plane, o.min_plane_point, o.min_plane_normal, "minimum");
  so.maximum = extremum(o.max_points, o.num_max_points, o.max_radius, o.max_vertex_ids, o.num_max_vertex_ids,
                        o.max_use_plane, o.max_plane_point, o.max_plane_normal, "maximum");
  so.edge_fraction = o.edge_fraction;
  so.slices = o.slices;
  for (int d = 0; d < 3; ++d) so.resolution[d] = o.resolution[d];
  so.target_hexes = o.target_hexes;
  so.corner_ratio_epsilon = o.corner_ratio_epsilon;
  so.svdsa_iterations = o.svdsa_iterations;
  so.smoothing_iterations = o.smoothing_iterations;
  if (o.threads < 0) fail(hxs::ErrorCode::InvalidArgument, "threads must be >= 0");
  so.threads = o.threads;
  so.max_hausdorff_relative = o.max_hausdorff_relative;
  so.optimize_seconds = o.optimize_seconds;
  so.interior_edge_fraction = o.interior_edge_fraction;
  so.padding = o.padding;
  so.optimize_iterations = o.optimize_iterations;
  hxs::Progress progress;
  if (o.progress)
    progress = hxs::Progress([fn = o.progress, data = o.user_data](double f, const char* stage) { return fn(f, stage, data) != 0; });
  const hxs::SweepResult result = hxs::generate_sweep(surface, so, progress);
  const auto& r = result.report;
  hxs_mesh_t* mesh = nullptr;
  check(hxs_mesh_create(result.mesh.coordinates().data(), result.mesh.num_vertices(), result.mesh.hexes().data(),
                        result.mesh.num_hexes(), &mesh),
        "building the output mesh");
  *out_mesh = mesh;
  {
    hxs_generate_report full;
    hxs_generate_report_init(&full);
    full.hexes = r.hexes, full.components = r.components;
    full.min_scaled_jacobian = r.min_scaled_jacobian, full.avg_scaled_jacobian = r.avg_scaled_jacobian;
    full.hausdorff_relative = r.hausdorff_relative, full.seconds = r.seconds_total;
    full.seconds_tetrahedralize = r.seconds_tetrahedralize, full.seconds_harmonic = r.seconds_harmonic;
    full.seconds_slicing = r.seconds_slicing, full.seconds_corners = r.seconds_corners;
    full.seconds_parameterize = r.seconds_parameterize, full.seconds_smoothing = r.seconds_smoothing;
    full.seconds_checks = r.seconds_checks;
    full.num_tets = r.num_tets, full.num_slices = r.num_slices;
    full.num_saddles = static_cast<hxs_id>(r.saddles.size()), full.max_slice_components = r.max_slice_components;
    for (int d = 0; d < 3; ++d) full.resolution[d] = r.resolution[d];
    full.padded = r.padded ? 1 : 0;
    full.medial_axis_slices = r.medial_axis_slices, full.distance_field_layers = r.distance_field_layers;
    full.junctions = r.junctions, full.tubes = r.tubes;
    const size_t size = report->struct_size;
    std::memcpy(static_cast<void*>(report), &full, size);
    report->struct_size = size;
  }
}

}  // namespace

extern "C" {

hxs_status hxs_generate_sweep(const hxs_surface_t* surface, const hxs_generate_options* options, hxs_mesh_t** out_mesh,
                              hxs_generate_report* report) {
  return guarded([&] {
    if (out_mesh) *out_mesh = nullptr;
    if (!surface) fail(hxs::ErrorCode::InvalidHandle, "surface handle is NULL");
    hxs_id nv = 0, nt = 0;
    check(hxs_surface_num_vertices(surface, &nv), "reading the surface");
    check(hxs_surface_num_triangles(surface, &nt), "reading the surface");
    std::vector<double> coordinates(static_cast<size_t>(3 * nv));
    std::vector<hxs_id> triangles(static_cast<size_t>(3 * nt));
    hxs_id required = 0;
    if (nv > 0) check(hxs_surface_copy_vertices(surface, coordinates.data(), 3 * nv, &required), "reading the surface");
    if (nt > 0) check(hxs_surface_copy_triangles(surface, triangles.data(), 3 * nt, &required), "reading the surface");
    sweep(coordinates.data(), nv, triangles.data(), nt, options, out_mesh, report);
  });
}

hxs_status hxs_generate_sweep_arrays(const double* coordinates, hxs_id num_vertices, const hxs_id* triangles,
                                     hxs_id num_triangles, const hxs_generate_options* options, hxs_mesh_t** out_mesh,
                                     hxs_generate_report* report) {
  return guarded([&] {
    if (out_mesh) *out_mesh = nullptr;
    sweep(coordinates, num_vertices, triangles, num_triangles, options, out_mesh, report);
  });
}

}  // extern "C"
