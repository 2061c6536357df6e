// SPDX-License-Identifier: BSD-3-Clause
#include "structure/extract_patches.hpp"

#include <algorithm>
#include <string>

#include "core/hex_reference.hpp"

namespace hxs {
namespace {

// Orders a patch's 4 edges into a cycle starting with its first (seeding) edge and fills its
// 4 corners; false if they do not form a cycle of 4 distinct edges through 4 distinct nodes.
bool order_cycle(const BaseComplex& bc, int32_t* edges, int32_t* nodes) {
  auto ends = [&](int32_t b) { return std::array<int32_t, 2>{bc.edge_nodes[2 * b], bc.edge_nodes[2 * b + 1]}; };
  auto a = ends(edges[0]);
  nodes[0] = a[0];
  nodes[1] = a[1];
  for (int k = 1; k < 4; ++k) {
    int found = -1;
    for (int m = k; m < 4 && found < 0; ++m) {
      const auto e = ends(edges[m]);
      if (e[0] == nodes[k] || e[1] == nodes[k]) found = m;
    }
    if (found < 0) return false;
    std::swap(edges[k], edges[found]);
    const auto e = ends(edges[k]);
    const int32_t far = e[0] == nodes[k] ? e[1] : e[0];
    if (k < 3) nodes[k + 1] = far;
    else if (far != nodes[0]) return false;
  }
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (nodes[i] == nodes[j] || edges[i] == edges[j]) return false;
  return true;
}

}  // namespace

std::vector<int32_t> extract_patches(const HexTopology& t, const std::vector<int32_t>& edge_of_mesh_edge,
                                     BaseComplex& bc, const Progress& progress) {
  std::vector<int32_t> quad_patch(static_cast<size_t>(t.num_quads()), -1);
  std::vector<int32_t> edge_stamp(static_cast<size_t>(bc.num_edges()), -1);
  bc.patch_quad_offsets.assign(1, 0);
  bc.patch_edge_offsets.assign(1, 0);
  std::vector<int32_t> queue;

  // No face of the hexes beside q is in patch p yet. Checked when a quad is taken (a quad that
  // fails it when queued fails it then too, as the patch only grows).
  auto admits = [&](QuadId q, int32_t p) {
    for (int side = 0; side < 2; ++side) {
      const HexId h = t.quad_hex(q, side);
      if (!h.valid()) continue;
      for (int f = 0; f < 6; ++f)
        if (quad_patch[t.hex_quad(h, f).value()] == p) return false;
    }
    return true;
  };

  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    if ((b & 255) == 255) progress.report(static_cast<double>(b) / static_cast<double>(bc.num_edges()), "extracting patches");
    const EdgeId seed_edge = bc.edge_mesh_edges(BaseEdgeId(b))[0];
    for (QuadId seed : t.edge_quads(seed_edge)) {
      if (quad_patch[seed.value()] >= 0) continue;
      const int32_t p = static_cast<int32_t>(bc.patch_quad_offsets.size() - 1);
      const size_t first_edge = bc.patch_edges.size();
      bc.patch_edges.push_back(static_cast<int32_t>(b));
      edge_stamp[b] = p;
      queue.assign(1, static_cast<int32_t>(seed.value()));
      for (size_t qi = 0; qi < queue.size(); ++qi) {
        const QuadId q(queue[qi]);
        if (quad_patch[q.value()] >= 0 || !admits(q, p)) continue;
        quad_patch[q.value()] = p;
        bc.patch_quads.push_back(static_cast<int32_t>(q.value()));
        const HexId qh = t.quad_hex(q, 0);
        const int qf = t.quad_local_face(q, 0);
        for (int k = 0; k < 4; ++k) {
          const EdgeId e = t.hex_edge(qh, hex_ref::kFaceEdges[qf][k]);  // = quad_edge(q, k)
          const int32_t on = edge_of_mesh_edge[e.value()];
          if (on >= 0) {
            if (edge_stamp[on] != p) {
              edge_stamp[on] = p;
              bc.patch_edges.push_back(on);
            }
            continue;
          }
          const auto fan = t.edge_quads(e);
          const int64_t valence = t.edge_valence(e);
          const bool boundary = t.is_boundary_edge(e);
          if (t.is_manifold_edge(e) && ((!boundary && valence == 4) || (boundary && valence == 2))) {
            // A regular edge: the only candidate is the quad straight ahead in the fan (the
            // others share a hex with q).
            size_t i = 0;
            while (i < fan.size() && fan[i] != q) ++i;
            QuadId ahead = QuadId::invalid();
            if (!boundary) ahead = fan[(i + 2) % 4];
            else if (i == 0) ahead = fan[2];
            else if (i == 2) ahead = fan[0];
            if (ahead.valid() && quad_patch[ahead.value()] < 0) queue.push_back(static_cast<int32_t>(ahead.value()));
            continue;
          }
          for (QuadId q2 : fan)
            if (q2 != q && quad_patch[q2.value()] < 0) queue.push_back(static_cast<int32_t>(q2.value()));
        }
      }
      bc.patch_quad_offsets.push_back(static_cast<int64_t>(bc.patch_quads.size()));
      bc.patch_edge_offsets.push_back(static_cast<int64_t>(bc.patch_edges.size()));
      std::array<int32_t, 4> nodes = {-1, -1, -1, -1};
      const bool four = bc.patch_edges.size() - first_edge == 4;
      const bool proper = four && order_cycle(bc, bc.patch_edges.data() + first_edge, nodes.data());
      if (!proper) nodes = {-1, -1, -1, -1};
      bc.patch_nodes.insert(bc.patch_nodes.end(), nodes.begin(), nodes.end());
      bc.patch_degenerate.push_back(proper ? 0 : 1);
      if (!proper)
        bc.problems.push_back("patch " + std::to_string(p) + ": bounded by " +
                              std::to_string(bc.patch_edges.size() - first_edge) +
                              " base-complex edges, not a cycle of 4");
    }
  }
  return quad_patch;
}

}  // namespace hxs
