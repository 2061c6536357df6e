// SPDX-License-Identifier: BSD-3-Clause
#include "structure/reextract_structure.hpp"

#include <atomic>
#include <string>

#include "core/error.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {

Structure reextract_structure(const HexMesh& mesh, const HexMesh& previous_mesh, const Structure& previous,
                              const MeshChange& change, const StructureOptions& options, ReextractStats* stats) {
  const int64_t nh = mesh.num_hexes(), nv = mesh.num_vertices();
  if (static_cast<int64_t>(change.old_hex.size()) != nh || static_cast<int64_t>(change.old_vertex.size()) != nv)
    throw Error(ErrorCode::InvalidArgument, "the change lists " + std::to_string(change.old_hex.size()) + " hexes and " +
                                                std::to_string(change.old_vertex.size()) + " vertices; the mesh has " +
                                                std::to_string(nh) + " and " + std::to_string(nv));
  const BaseComplex& old_bc = previous.base_complex;
  if (previous.num_hexes != previous_mesh.num_hexes() || previous.num_vertices != previous_mesh.num_vertices() ||
      static_cast<int64_t>(old_bc.hex_component.size()) != previous_mesh.num_hexes())
    throw Error(ErrorCode::InvalidArgument, "the previous structure was not extracted from the previous mesh");
  // Which new hexes are previous hexes, corner for corner.
  const int64_t old_nh = previous_mesh.num_hexes(), old_nv = previous_mesh.num_vertices();
  std::vector<int64_t> same(static_cast<size_t>(nh), -1);
  std::atomic<int64_t> unchanged{0};
  parallel_ranges(nh, 16384, options.threads, Progress(), "comparing hexes", [&](int64_t begin, int64_t end) {
    int64_t count = 0;
    for (int64_t h = begin; h < end; ++h) {
      const int64_t g = change.old_hex[static_cast<size_t>(h)];
      if (g < 0 || g >= old_nh) continue;
      bool equal = true;
      for (int c = 0; c < 8 && equal; ++c) {
        const int64_t v = change.old_vertex[static_cast<size_t>(mesh.hex_vertex(HexId(h), c).value())];
        equal = v >= 0 && v < old_nv && v == previous_mesh.hex_vertex(HexId(g), c).value();
      }
      if (equal) {
        same[static_cast<size_t>(h)] = g;
        ++count;
      }
    }
    unchanged += count;
  });
  std::atomic<int64_t> reused_components{0}, reused_hexes{0};
  // A new component keeps its block when its hexes, ascending, are one previous
  // non-degenerate component's hexes, ascending: its walk would start at the same hex and see
  // the same faces (the checks that follow confirm the faces), so the positions are the same.
  const KnownBlocks known = [&](ComponentId, IdSpan<HexId> hexes, std::vector<uint64_t>& hex_ijk,
                                std::vector<uint16_t>& hex_frame, std::array<int32_t, 3>& dims) {
    if (hexes.empty()) return false;
    const int64_t g0 = same[static_cast<size_t>(hexes[0].value())];
    if (g0 < 0) return false;
    const ComponentId oc = old_bc.component(HexId(g0));
    if (old_bc.is_degenerate(oc)) return false;
    const auto old_hexes = old_bc.component_hex_list(oc);
    if (old_hexes.size() != hexes.size()) return false;
    for (size_t i = 0; i < hexes.size(); ++i)
      if (same[static_cast<size_t>(hexes[i].value())] != old_hexes[i].value()) return false;
    for (size_t i = 0; i < hexes.size(); ++i) {
      const size_t h = static_cast<size_t>(hexes[i].value()), g = static_cast<size_t>(old_hexes[i].value());
      hex_ijk[h] = old_bc.hex_ijk[g];
      hex_frame[h] = old_bc.hex_frame[g];
    }
    dims = old_bc.component_dims[static_cast<size_t>(oc.value())];
    ++reused_components;
    reused_hexes += static_cast<int64_t>(hexes.size());
    return true;
  };
  Structure out = extract_structure(mesh, options, &known);
  if (stats) {
    stats->unchanged_hexes = unchanged.load();
    stats->reused_components = reused_components.load();
    stats->reused_hexes = reused_hexes.load();
  }
  return out;
}

MeshChange change_after_removal(const HexMesh& previous_mesh, const std::vector<uint8_t>& kept_hex) {
  const int64_t old_nh = previous_mesh.num_hexes(), old_nv = previous_mesh.num_vertices();
  if (static_cast<int64_t>(kept_hex.size()) != old_nh)
    throw Error(ErrorCode::InvalidArgument, "kept_hex has " + std::to_string(kept_hex.size()) + " flags for " +
                                                std::to_string(old_nh) + " hexes");
  MeshChange change;
  std::vector<uint8_t> used(static_cast<size_t>(old_nv), 0);
  for (int64_t h = 0; h < old_nh; ++h) {
    if (!kept_hex[static_cast<size_t>(h)]) continue;
    change.old_hex.push_back(h);
    for (int c = 0; c < 8; ++c) used[static_cast<size_t>(previous_mesh.hex_vertex(HexId(h), c).value())] = 1;
  }
  for (int64_t v = 0; v < old_nv; ++v)
    if (used[static_cast<size_t>(v)]) change.old_vertex.push_back(v);
  return change;
}

}  // namespace hxs
