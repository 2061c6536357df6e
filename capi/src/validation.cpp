// SPDX-License-Identifier: BSD-3-Clause
// hxs_mesh_validate and the problem lists.
#include "guard.hpp"
#include "handles.hpp"

using hxs::capi::fail;

namespace {

template <class Id>
std::vector<hxs_id> values(const std::vector<Id>& ids) {
  std::vector<hxs_id> out;
  out.reserve(ids.size());
  for (Id id : ids) out.push_back(id.value());
  return out;
}

std::vector<hxs_id> problem_ids(const hxs::ValidationReport& r, hxs_problem kind) {
  switch (kind) {
    case HXS_PROBLEM_DEGENERATE_HEX: return values(r.degenerate_hexes);
    case HXS_PROBLEM_INVERTED_HEX: return values(r.inverted_hexes);
    case HXS_PROBLEM_DUPLICATE_HEX: return values(r.duplicate_hexes);
    case HXS_PROBLEM_DUPLICATE_VERTEX: return values(r.duplicate_vertices);
    case HXS_PROBLEM_UNREFERENCED_VERTEX: return values(r.unreferenced_vertices);
    case HXS_PROBLEM_NON_MANIFOLD_QUAD: return values(r.non_manifold_quads);
    case HXS_PROBLEM_NON_MANIFOLD_EDGE: return values(r.non_manifold_edges);
    case HXS_PROBLEM_NON_MANIFOLD_VERTEX: return values(r.non_manifold_vertices);
    case HXS_PROBLEM_OPEN_BOUNDARY_EDGE: return values(r.open_boundary_edges);
    case HXS_PROBLEM_INCONSISTENT_QUAD: return values(r.inconsistent_quads);
    default: fail(hxs::ErrorCode::OutOfRange, "unknown problem kind " + std::to_string(kind));
  }
}

}  // namespace

extern "C" {

hxs_status hxs_mesh_validate(const hxs_mesh_t* mesh, hxs_validation_report* report) {
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    hxs::capi::check_report(report, "report");
    const hxs::ValidationReport& r = m.validation();
    hxs_validation_report out{};
    out.struct_size = sizeof(out);
    out.valid = r.valid() ? 1 : 0;
    out.topology_checked = r.topology_checked ? 1 : 0;
    for (hxs_problem k = 0; k < HXS_PROBLEM_COUNT; ++k) out.num_problems[k] = static_cast<hxs_id>(problem_ids(r, k).size());
    out.num_vertices = r.num_vertices;
    out.num_edges = r.num_edges;
    out.num_quads = r.num_quads;
    out.num_hexes = r.num_hexes;
    out.num_boundary_vertices = r.num_boundary_vertices;
    out.num_boundary_edges = r.num_boundary_edges;
    out.num_boundary_quads = r.num_boundary_quads;
    out.euler_volume = r.euler_volume;
    out.euler_boundary = r.euler_boundary;
    out.boundary_components = r.boundary_components;
    out.genus = r.genus;
    out.valid_for_structure = r.valid_for_structure() ? 1 : 0;
    hxs::capi::write_report(report, out);
  });
}

hxs_status hxs_mesh_copy_problems(const hxs_mesh_t* mesh, hxs_problem kind, hxs_id* out_ids, hxs_id capacity,
                                  hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto ids = problem_ids(hxs::capi::deref(mesh).validation(), kind);
    hxs::capi::copy_out(ids.data(), ids.size(), out_ids, capacity, out_required);
  });
}

const char* hxs_problem_string(hxs_problem kind) {
  switch (kind) {
    case HXS_PROBLEM_DEGENERATE_HEX: return "degenerate hex";
    case HXS_PROBLEM_INVERTED_HEX: return "inverted hex";
    case HXS_PROBLEM_DUPLICATE_HEX: return "duplicate hex";
    case HXS_PROBLEM_DUPLICATE_VERTEX: return "duplicate vertex";
    case HXS_PROBLEM_UNREFERENCED_VERTEX: return "unreferenced vertex";
    case HXS_PROBLEM_NON_MANIFOLD_QUAD: return "non-manifold quad";
    case HXS_PROBLEM_NON_MANIFOLD_EDGE: return "non-manifold edge";
    case HXS_PROBLEM_NON_MANIFOLD_VERTEX: return "non-manifold vertex";
    case HXS_PROBLEM_OPEN_BOUNDARY_EDGE: return "open boundary edge";
    case HXS_PROBLEM_INCONSISTENT_QUAD: return "inconsistently oriented quad";
    default: return nullptr;
  }
}

}  // extern "C"
