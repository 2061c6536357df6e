// SPDX-License-Identifier: BSD-3-Clause
#include "structure/extract_components.hpp"

#include <algorithm>
#include <string>

namespace hxs {
namespace {

void flood(const HexTopology& t, const std::vector<int32_t>& quad_patch, BaseComplex& bc, const Progress& progress) {
  const int64_t nh = t.num_hexes();
  bc.hex_component.assign(static_cast<size_t>(nh), -1);
  std::vector<int32_t> patch_stamp(static_cast<size_t>(bc.num_patches()), -1);
  std::vector<int32_t> queue;
  std::vector<int32_t> patches;  // per component, concatenated
  std::vector<int64_t> patch_offsets(1, 0);
  int32_t c = 0;
  for (int64_t h0 = 0; h0 < nh; ++h0) {
    if (bc.hex_component[h0] >= 0) continue;
    bc.hex_component[h0] = c;
    queue.assign(1, static_cast<int32_t>(h0));
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      if ((qi & 65535) == 65535) progress.report(static_cast<double>(h0) / static_cast<double>(nh), "flood-filling components");
      const HexId h(queue[qi]);
      for (int f = 0; f < 6; ++f) {
        const QuadId q = t.hex_quad(h, f);
        const int32_t p = quad_patch[q.value()];
        if (p >= 0) {
          if (patch_stamp[p] != c) {
            patch_stamp[p] = c;
            patches.push_back(p);
          }
          continue;
        }
        const HexId g = t.quad_other_hex(q, h);
        if (g.valid() && bc.hex_component[g.value()] < 0) {
          bc.hex_component[g.value()] = c;
          queue.push_back(static_cast<int32_t>(g.value()));
        }
      }
    }
    std::sort(patches.begin() + patch_offsets.back(), patches.end());
    patch_offsets.push_back(static_cast<int64_t>(patches.size()));
    ++c;
  }
  bc.component_patches = std::move(patches);
  bc.component_patch_offsets = std::move(patch_offsets);
  // Hexes by component, ascending: a counting sort over the hex ids.
  bc.component_hex_offsets.assign(static_cast<size_t>(c) + 1, 0);
  for (int32_t comp : bc.hex_component) ++bc.component_hex_offsets[comp + 1];
  for (int32_t i = 0; i < c; ++i) bc.component_hex_offsets[i + 1] += bc.component_hex_offsets[i];
  bc.component_hexes.resize(static_cast<size_t>(nh));
  std::vector<int64_t> fill(bc.component_hex_offsets.begin(), bc.component_hex_offsets.end() - 1);
  for (int64_t h = 0; h < nh; ++h) bc.component_hexes[fill[bc.hex_component[h]]++] = static_cast<int32_t>(h);
  bc.component_degenerate.assign(static_cast<size_t>(c), 0);
}

// The components beside each patch: the distinct components of the hexes at its quads (a
// proper patch has one or two); more than two makes it degenerate.
void patch_components(const HexTopology& t, BaseComplex& bc) {
  const int64_t np = bc.num_patches();
  bc.patch_components.assign(static_cast<size_t>(2 * np), -1);
  for (int64_t p = 0; p < np; ++p) {
    int32_t found[2] = {-1, -1};
    bool more = false;
    for (QuadId q : bc.patch_quad_list(PatchId(p)))
      for (int side = 0; side < 2; ++side) {
        const HexId h = t.quad_hex(q, side);
        if (!h.valid()) continue;
        const int32_t c = bc.hex_component[h.value()];
        if (c == found[0] || c == found[1]) continue;
        if (found[0] < 0) found[0] = c;
        else if (found[1] < 0) found[1] = c;
        else more = true;
      }
    // A two-sided patch lists its component twice (a patch inside one component).
    const QuadId q0 = bc.patch_quad_list(PatchId(p))[0];
    if (found[1] < 0 && !t.is_boundary_quad(q0)) found[1] = found[0];
    if (found[1] >= 0 && found[1] < found[0]) std::swap(found[0], found[1]);
    bc.patch_components[2 * p] = found[0];
    bc.patch_components[2 * p + 1] = found[1];
    if (more && !bc.patch_degenerate[p]) {
      bc.patch_degenerate[p] = 1;
      bc.problems.push_back("patch " + std::to_string(p) + ": touches more than two components");
    }
  }
}

// Patches and components around each base-complex edge, from the fan of its first mesh edge.
void edge_fans(const HexTopology& t, const std::vector<int32_t>& quad_patch, BaseComplex& bc) {
  const int64_t nb = bc.num_edges();
  bc.edge_patch_offsets.assign(1, 0);
  bc.edge_component_offsets.assign(1, 0);
  bc.edge_patches.clear();
  bc.edge_components.clear();
  for (int64_t b = 0; b < nb; ++b) {
    const EdgeId e = bc.edge_mesh_edges(BaseEdgeId(b))[0];
    const auto fan = t.edge_quads(e);
    const bool boundary = t.is_boundary_edge(e);
    const size_t m = fan.size();
    const size_t hexes = boundary ? (m > 0 ? m - 1 : 0) : m;
    size_t start = 0;
    if (!boundary)
      while (start < m && quad_patch[fan[start].value()] < 0) ++start;
    if (start == m) start = 0;
    bool open = false;
    for (size_t j = 0; j < m; ++j) {
      const size_t i = boundary ? j : (start + j) % m;
      const int32_t p = quad_patch[fan[i].value()];
      if (p >= 0) {
        bc.edge_patches.push_back(p);
        open = false;
      }
      if (i < hexes && !open) {
        const HexId h = t.edge_fan_hex(e, static_cast<int64_t>(i));
        bc.edge_components.push_back(h.valid() ? bc.hex_component[h.value()] : -1);
        open = true;
      }
    }
    bc.edge_patch_offsets.push_back(static_cast<int64_t>(bc.edge_patches.size()));
    bc.edge_component_offsets.push_back(static_cast<int64_t>(bc.edge_components.size()));
  }
}

}  // namespace

void extract_components(const HexTopology& topology, const std::vector<int32_t>& quad_patch, BaseComplex& bc,
                        const Progress& progress) {
  flood(topology, quad_patch, bc, progress);
  patch_components(topology, bc);
  edge_fans(topology, quad_patch, bc);
}

}  // namespace hxs
