// SPDX-License-Identifier: BSD-3-Clause
// hxs_structure_*: extraction, counts, copies, viewing files.
#include <algorithm>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "structure/extract_structure.hpp"
#include "structure/write_structure_polylines.hpp"

using hxs::ErrorCode;
using hxs::capi::fail;
using hxs::capi::require;

namespace {

const hxs::Structure& get(const hxs_structure_t* structure) { return hxs::capi::deref(structure).structure; }

void count_out(hxs_id* out_count, int64_t value) {
  require(out_count, "out_count");
  *out_count = value;
}

// Copies int32 values (or -1 style sentinels) into hxs_id by the size-query protocol.
template <class T>
void copy_ids(const std::vector<T>& values, hxs_id* out, hxs_id capacity, hxs_id* out_required) {
  hxs::capi::copy_out(values.data(), values.size(), out, capacity, out_required);
}

const hxs::BaseComplexSubset& subset(const std::vector<hxs::BaseComplexSubset>& all, hxs_id id, const char* what) {
  if (id < 0 || id >= static_cast<hxs_id>(all.size()))
    fail(ErrorCode::OutOfRange, std::string(what) + " " + std::to_string(id) + " out of range [0, " +
                                    std::to_string(all.size()) + ")");
  return all[static_cast<size_t>(id)];
}

std::vector<int32_t> member_list(const hxs::BaseComplex& bc, const hxs::BaseComplexSubset& s, hxs_member kind) {
  using hxs::SubsetPart;
  switch (kind) {
    case HXS_MEMBER_COMPONENTS: return hxs::subset_part(bc, s, SubsetPart::Components);
    case HXS_MEMBER_MIDDLE_EDGES: return hxs::subset_part(bc, s, SubsetPart::MiddleEdges);
    case HXS_MEMBER_SIDE_EDGES: return hxs::subset_part(bc, s, SubsetPart::SideEdges);
    case HXS_MEMBER_MIDDLE_PATCHES: return hxs::subset_part(bc, s, SubsetPart::MiddlePatches);
    case HXS_MEMBER_SIDE_PATCHES: return hxs::subset_part(bc, s, SubsetPart::SidePatches);
    case HXS_MEMBER_NODES: return hxs::subset_part(bc, s, SubsetPart::Nodes);
    case HXS_MEMBER_TANGLED_COMPONENTS: return s.tangled_components;
    case HXS_MEMBER_TANGENT_NODES: return s.tangent_nodes;
    case HXS_MEMBER_TANGENT_EDGES: return s.tangent_edges;
    case HXS_MEMBER_TANGENT_PATCHES: return s.tangent_patches;
    default: fail(ErrorCode::OutOfRange, "unknown member kind " + std::to_string(kind));
  }
}

hxs_id configuration(const hxs::BaseComplexSubset& s) {
  hxs_id bits = HXS_CONFIGURATION_REGULAR;
  if (!s.tangent_nodes.empty()) bits |= HXS_CONFIGURATION_TANGENT_NODE;
  if (!s.tangent_edges.empty()) bits |= HXS_CONFIGURATION_TANGENT_EDGE;
  if (!s.tangent_patches.empty()) bits |= HXS_CONFIGURATION_TANGENT_PATCH;
  if (!s.tangled_components.empty()) bits |= HXS_CONFIGURATION_TANGLED;
  if (s.touches_degenerate) bits |= HXS_CONFIGURATION_DEGENERATE;
  return bits;
}

std::vector<hxs_id> kinds(const std::vector<hxs::BaseComplexSubset>& all) {
  std::vector<hxs_id> out;
  out.reserve(2 * all.size());
  for (const auto& s : all) {
    out.push_back(s.closed ? 1 : 0);
    out.push_back(configuration(s));
  }
  return out;
}

// Ragged offsets (#chains + 1) into a chain vertex array, as hxs_id.
std::vector<hxs_id> offsets(const std::vector<int64_t>& offsets) { return std::vector<hxs_id>(offsets.begin(), offsets.end()); }

}  // namespace

extern "C" {

hxs_status hxs_structure_extract(const hxs_mesh_t* mesh, const hxs_structure_options* options,
                                 hxs_structure_t** out_structure) {
  if (out_structure) *out_structure = nullptr;
  return hxs::capi::guarded([&] {
    const auto& m = hxs::capi::deref(mesh);
    require(out_structure, "out_structure");
    const hxs_structure_options o = hxs::capi::read_options(options, hxs_structure_options_init, "options");
    hxs::MemoryBudget(o.memory_limit_bytes)
        .require(hxs::MemoryEstimate::structure(m.mesh.num_vertices(), m.mesh.num_hexes()), "structure extraction");
    auto handle = std::make_unique<hxs_structure_s>(
        hxs::extract_structure(m.mesh, hxs::capi::to_progress(o.progress, o.user_data)));
    *out_structure = handle.release();
  });
}

void hxs_structure_destroy(hxs_structure_t* structure) {
  if (!structure || structure->magic != hxs_structure_s::kMagic) return;
  structure->magic = 0;
  delete structure;
}

hxs_status hxs_structure_num_singular_edges(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, get(structure).singularity.num_edges()); });
}
hxs_status hxs_structure_num_singular_nodes(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, get(structure).singularity.num_nodes()); });
}
hxs_status hxs_structure_num_nodes(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, get(structure).base_complex.num_nodes()); });
}
hxs_status hxs_structure_num_edges(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, get(structure).base_complex.num_edges()); });
}
hxs_status hxs_structure_num_patches(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, get(structure).base_complex.num_patches()); });
}
hxs_status hxs_structure_num_components(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, get(structure).base_complex.num_components()); });
}
hxs_status hxs_structure_num_sheets(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, static_cast<int64_t>(get(structure).sheets.sheets.size())); });
}
hxs_status hxs_structure_num_chords(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] { count_out(out_count, static_cast<int64_t>(get(structure).chords.chords.size())); });
}
hxs_status hxs_structure_num_degenerate_components(const hxs_structure_t* structure, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    int64_t n = 0;
    for (uint8_t d : get(structure).base_complex.component_degenerate) n += d;
    count_out(out_count, n);
  });
}

hxs_status hxs_structure_get_summary(const hxs_structure_t* structure, hxs_structure_summary* out_summary) {
  return hxs::capi::guarded([&] {
    const hxs::Structure& st = get(structure);
    hxs::capi::check_report(out_summary, "out_summary");
    hxs_structure_summary o{};
    o.num_hexes = st.num_hexes;
    o.num_singular_edges = st.singularity.num_edges();
    o.num_singular_nodes = st.singularity.num_nodes();
    for (const auto& e : st.singularity.edges) {
      o.num_closed_singular_edges += e.closed ? 1 : 0;
      o.max_singular_valence = std::max<int32_t>(o.max_singular_valence, e.valence);
    }
    const auto& bc = st.base_complex;
    o.num_nodes = bc.num_nodes(), o.num_edges = bc.num_edges(), o.num_patches = bc.num_patches();
    o.num_components = bc.num_components();
    for (uint8_t d : bc.component_degenerate) o.num_degenerate_components += d;
    hxs_id* sheet_counts[] = {&o.num_sheets, &o.num_closed_sheets, &o.num_regular_sheets, &o.num_tangled_sheets};
    hxs_id* chord_counts[] = {&o.num_chords, &o.num_closed_chords, &o.num_regular_chords, &o.num_tangled_chords};
    for (auto [all, counts] : {std::pair(&st.sheets.sheets, sheet_counts), std::pair(&st.chords.chords, chord_counts)})
      for (const hxs::BaseComplexSubset& x : *all) {
        const hxs_id bits = configuration(x);
        ++*counts[0];
        *counts[1] += x.closed ? 1 : 0;
        *counts[2] += bits == HXS_CONFIGURATION_REGULAR ? 1 : 0;
        *counts[3] += (bits & HXS_CONFIGURATION_TANGLED) ? 1 : 0;
      }
    hxs::capi::write_report(out_summary, o);
  });
}

hxs_status hxs_structure_num_singular_edges_of_valence(const hxs_structure_t* structure, int32_t valence,
                                                       hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const auto& g = get(structure).singularity;
    if (valence < 1) fail(ErrorCode::InvalidArgument, "valence must be >= 1, got " + std::to_string(valence));
    count_out(out_count, g.count(valence, false) + g.count(valence, true));
  });
}

hxs_status hxs_structure_copy_singular_edge_values(const hxs_structure_t* structure, hxs_id* out_values,
                                                  hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    std::vector<hxs_id> v;
    for (const auto& e : get(structure).singularity.edges) v.insert(v.end(), {e.valence, e.boundary ? 1 : 0, e.closed ? 1 : 0});
    copy_ids(v, out_values, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_singular_edge_nodes(const hxs_structure_t* structure, hxs_id* out_nodes, hxs_id capacity,
                                                 hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    std::vector<hxs_id> v;
    for (const auto& e : get(structure).singularity.edges) v.insert(v.end(), {e.start_node, e.end_node});
    copy_ids(v, out_nodes, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_singular_edge_offsets(const hxs_structure_t* structure, hxs_id* out_offsets,
                                                    hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(offsets(get(structure).singularity.chain_offsets), out_offsets, capacity, out_required); });
}
hxs_status hxs_structure_copy_singular_edge_vertices(const hxs_structure_t* structure, hxs_id* out_vertices,
                                                     hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).singularity.chain_vertices, out_vertices, capacity, out_required); });
}
hxs_status hxs_structure_copy_singular_nodes(const hxs_structure_t* structure, hxs_id* out_vertices, hxs_id capacity,
                                             hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).singularity.node_vertices, out_vertices, capacity, out_required); });
}
hxs_status hxs_structure_copy_nodes(const hxs_structure_t* structure, hxs_id* out_vertices, hxs_id capacity,
                                    hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).base_complex.node_vertex, out_vertices, capacity, out_required); });
}

hxs_status hxs_structure_copy_edge_nodes(const hxs_structure_t* structure, hxs_id* out_nodes, hxs_id capacity,
                                        hxs_id* out_required) {
  return hxs::capi::guarded([&] { copy_ids(get(structure).base_complex.edge_nodes, out_nodes, capacity, out_required); });
}
hxs_status hxs_structure_copy_edge_singular_edges(const hxs_structure_t* structure, hxs_id* out_singular_edges,
                                                  hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).base_complex.edge_singular, out_singular_edges, capacity, out_required); });
}
hxs_status hxs_structure_copy_edge_boundary(const hxs_structure_t* structure, hxs_id* out_flags, hxs_id capacity,
                                           hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).base_complex.edge_boundary, out_flags, capacity, out_required); });
}
hxs_status hxs_structure_copy_edge_offsets(const hxs_structure_t* structure, hxs_id* out_offsets, hxs_id capacity,
                                           hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(offsets(get(structure).base_complex.edge_chain_offsets), out_offsets, capacity, out_required); });
}
hxs_status hxs_structure_copy_edge_vertices(const hxs_structure_t* structure, hxs_id* out_vertices, hxs_id capacity,
                                            hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).base_complex.edge_chain_vertices, out_vertices, capacity, out_required); });
}

hxs_status hxs_structure_copy_patch_nodes(const hxs_structure_t* structure, hxs_id* out_nodes, hxs_id capacity,
                                         hxs_id* out_required) {
  return hxs::capi::guarded([&] { copy_ids(get(structure).base_complex.patch_nodes, out_nodes, capacity, out_required); });
}
hxs_status hxs_structure_copy_patch_components(const hxs_structure_t* structure, hxs_id* out_components,
                                              hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).base_complex.patch_components, out_components, capacity, out_required); });
}

hxs_status hxs_structure_copy_hex_components(const hxs_structure_t* structure, hxs_id* out_components,
                                             hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded(
      [&] { copy_ids(get(structure).base_complex.hex_component, out_components, capacity, out_required); });
}

hxs_status hxs_structure_copy_hex_ijk(const hxs_structure_t* structure, hxs_id* out_ijk, hxs_id capacity,
                                      hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& bc = get(structure).base_complex;
    std::vector<hxs_id> v;
    v.reserve(3 * bc.hex_ijk.size());
    for (size_t h = 0; h < bc.hex_ijk.size(); ++h) {
      if (bc.component_degenerate[bc.hex_component[h]]) {
        v.insert(v.end(), {-1, -1, -1});
        continue;
      }
      const auto ijk = hxs::unpack_ijk(bc.hex_ijk[h]);
      v.insert(v.end(), {ijk[0], ijk[1], ijk[2]});
    }
    copy_ids(v, out_ijk, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_component_dims(const hxs_structure_t* structure, hxs_id* out_dims, hxs_id capacity,
                                             hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    std::vector<hxs_id> v;
    for (const auto& d : get(structure).base_complex.component_dims) v.insert(v.end(), d.begin(), d.end());
    copy_ids(v, out_dims, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_component_corners(const hxs_structure_t* structure, hxs_id* out_vertices,
                                                hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& bc = get(structure).base_complex;
    std::vector<hxs_id> v;
    for (const auto& corners : bc.component_corners)
      for (int32_t n : corners) v.push_back(n >= 0 ? bc.node_vertex[n] : HXS_ID_INVALID);
    copy_ids(v, out_vertices, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_degenerate_components(const hxs_structure_t* structure, hxs_id* out_ids,
                                                    hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& bc = get(structure).base_complex;
    std::vector<hxs_id> v;
    for (int64_t c = 0; c < bc.num_components(); ++c)
      if (bc.component_degenerate[c]) v.push_back(c);
    copy_ids(v, out_ids, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_problems(const hxs_structure_t* structure, char* out_text, size_t capacity,
                                      size_t* out_required) {
  return hxs::capi::guarded([&] {
    std::string text;
    for (const std::string& p : get(structure).base_complex.problems) text += p + "\n";
    hxs::capi::copy_string(text, out_text, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_sheets(const hxs_structure_t* structure, hxs_id* out_values, hxs_id capacity,
                                     hxs_id* out_required) {
  return hxs::capi::guarded([&] { copy_ids(kinds(get(structure).sheets.sheets), out_values, capacity, out_required); });
}
hxs_status hxs_structure_copy_chords(const hxs_structure_t* structure, hxs_id* out_values, hxs_id capacity,
                                     hxs_id* out_required) {
  return hxs::capi::guarded([&] { copy_ids(kinds(get(structure).chords.chords), out_values, capacity, out_required); });
}

hxs_status hxs_structure_copy_sheet_members(const hxs_structure_t* structure, hxs_id sheet, hxs_member kind,
                                            hxs_id* out_ids, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& st = get(structure);
    copy_ids(member_list(st.base_complex, subset(st.sheets.sheets, sheet, "sheet"), kind), out_ids, capacity, out_required);
  });
}
hxs_status hxs_structure_copy_chord_members(const hxs_structure_t* structure, hxs_id chord, hxs_member kind,
                                            hxs_id* out_ids, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const auto& st = get(structure);
    copy_ids(member_list(st.base_complex, subset(st.chords.chords, chord, "chord"), kind), out_ids, capacity, out_required);
  });
}

hxs_status hxs_structure_copy_edge_sheets(const hxs_structure_t* structure, hxs_id* out_sheets, hxs_id capacity,
                                          hxs_id* out_required) {
  return hxs::capi::guarded([&] { copy_ids(get(structure).sheets.edge_sheet, out_sheets, capacity, out_required); });
}
hxs_status hxs_structure_copy_patch_chords(const hxs_structure_t* structure, hxs_id* out_chords, hxs_id capacity,
                                           hxs_id* out_required) {
  return hxs::capi::guarded([&] { copy_ids(get(structure).chords.patch_chord, out_chords, capacity, out_required); });
}

hxs_status hxs_structure_write_singular_edges(const hxs_structure_t* structure, const hxs_mesh_t* mesh,
                                              const char* path) {
  return hxs::capi::guarded([&] {
    const auto& s = get(structure);
    const auto& m = hxs::capi::deref(mesh);
    require(path, "path");
    hxs::write_singular_edges_vtk(path, m.mesh, s);
  });
}

hxs_status hxs_structure_write_wireframe(const hxs_structure_t* structure, const hxs_mesh_t* mesh, const char* path) {
  return hxs::capi::guarded([&] {
    const auto& s = get(structure);
    const auto& m = hxs::capi::deref(mesh);
    require(path, "path");
    hxs::write_base_complex_wireframe_vtk(path, m.mesh, s);
  });
}

}  // extern "C"
