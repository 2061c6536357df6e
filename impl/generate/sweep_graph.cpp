// SPDX-License-Identifier: BSD-3-Clause
#include "generate/sweep_graph.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

std::string where(const Slice& s) {
  double c[3] = {0, 0, 0};
  for (int64_t v = 0; v < s.num_vertices(); ++v)
    for (int d = 0; d < 3; ++d) c[d] += s.coordinates[3 * v + d] / static_cast<double>(s.num_vertices());
  char buf[128];
  std::snprintf(buf, sizeof buf, "near (%.4g, %.4g, %.4g)", c[0], c[1], c[2]);
  return buf;
}

std::string value_text(double u) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", u);
  return buf;
}

// For every tet and face, the tet across it (or -1).
std::vector<int64_t> face_neighbours(const TetMesh& mesh) {
  const int64_t nt = mesh.num_tets();
  struct Face {
    std::array<int64_t, 3> key;
    int64_t slot;  // 4 * tet + face
  };
  std::vector<Face> faces;
  faces.reserve(static_cast<size_t>(4 * nt));
  for (int64_t t = 0; t < nt; ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int64_t, 3> key;
      int k = 0;
      for (int c = 0; c < 4; ++c)
        if (c != f) key[k++] = mesh.tets[4 * t + c];
      std::sort(key.begin(), key.end());
      faces.push_back({key, 4 * t + f});
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.key < b.key || (a.key == b.key && a.slot < b.slot); });
  std::vector<int64_t> across(static_cast<size_t>(4 * nt), -1);
  for (size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].key == faces[i + 1].key) {
      across[faces[i].slot] = faces[i + 1].slot / 4;
      across[faces[i + 1].slot] = faces[i].slot / 4;
      ++i;
    }
  return across;
}

int64_t find_root(std::vector<int64_t>& parent, int64_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

SweepGraph build_sweep_graph(const TetMesh& mesh, const std::vector<double>& u,
                             const std::vector<std::vector<Slice>>& levels, const std::vector<double>& values) {
  const int64_t nt = mesh.num_tets();
  const int64_t nl = static_cast<int64_t>(levels.size());
  std::vector<double> lo(static_cast<size_t>(nt)), hi(static_cast<size_t>(nt));
  for (int64_t t = 0; t < nt; ++t) {
    lo[t] = hi[t] = u[mesh.tets[4 * t]];
    for (int k = 1; k < 4; ++k) lo[t] = std::min(lo[t], u[mesh.tets[4 * t + k]]), hi[t] = std::max(hi[t], u[mesh.tets[4 * t + k]]);
  }
  const std::vector<int64_t> across = face_neighbours(mesh);
  for (const auto& level : levels)
    for (const Slice& s : level)
      if (s.tet < 0 || s.tet >= nt) throw Error(ErrorCode::Internal, "sweep graph: a slice without its tet");

  SweepGraph graph;
  std::vector<std::vector<int64_t>> tube_of(static_cast<size_t>(nl));
  tube_of[0].assign(levels[0].size(), -1);
  for (size_t c = 0; c < levels[0].size(); ++c) {
    tube_of[0][c] = static_cast<int64_t>(graph.tubes.size());
    graph.tubes.push_back({{{0, static_cast<int64_t>(c)}}, -1, -1});
  }
  std::vector<int64_t> parent(static_cast<size_t>(nt));
  for (int64_t i = 0; i + 1 < nl; ++i) {
    const double v0 = values[i], v1 = values[i + 1];
    auto in_slab = [&](int64_t t) { return lo[t] <= v1 && hi[t] >= v0; };
    std::iota(parent.begin(), parent.end(), 0);
    for (int64_t t = 0; t < nt; ++t) {
      if (!in_slab(t)) continue;
      for (int f = 0; f < 4; ++f) {
        const int64_t w = across[4 * t + f];
        if (w < 0 || !in_slab(w)) continue;
        const int64_t a = find_root(parent, t), b = find_root(parent, w);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    // Groups of linked components, keyed by their slab component, in order of first appearance.
    std::map<int64_t, std::array<std::vector<int64_t>, 2>> groups;
    std::vector<int64_t> order;
    for (int side = 0; side < 2; ++side)
      for (size_t c = 0; c < levels[i + side].size(); ++c) {
        const int64_t r = find_root(parent, levels[i + side][c].tet);
        if (!groups.count(r)) order.push_back(r);
        groups[r][side].push_back(static_cast<int64_t>(c));
      }
    tube_of[i + 1].assign(levels[i + 1].size(), -1);
    for (int64_t r : order) {
      const auto& below = groups[r][0];
      const auto& above = groups[r][1];
      const std::string slab = "between u=" + value_text(v0) + " and u=" + value_text(v1);
      if (below.empty() && above.size() == 1) {  // born at a local minimum of u on the surface
        tube_of[i + 1][above[0]] = static_cast<int64_t>(graph.tubes.size());
        graph.tubes.push_back({{{i + 1, above[0]}}, -1, -1});
      } else if (below.size() == 1 && above.empty()) {  // vanishes at a local maximum: the tube ends
      } else if (below.size() == 1 && above.size() == 1) {
        const int64_t t = tube_of[i][below[0]];
        graph.tubes[t].slices.push_back({i + 1, above[0]});
        tube_of[i + 1][above[0]] = t;
      } else if (below.size() == 1 && above.size() == 2) {
        SweepJunction j;
        j.split = true, j.whole = tube_of[i][below[0]], j.level = i;
        const int64_t id = static_cast<int64_t>(graph.junctions.size());
        graph.tubes[j.whole].end_junction = id;
        for (int k = 0; k < 2; ++k) {
          j.parts[k] = static_cast<int64_t>(graph.tubes.size());
          tube_of[i + 1][above[k]] = j.parts[k];
          graph.tubes.push_back({{{i + 1, above[k]}}, id, -1});
        }
        graph.junctions.push_back(j);
      } else if (below.size() == 2 && above.size() == 1) {
        SweepJunction j;
        j.split = false, j.level = i;
        const int64_t id = static_cast<int64_t>(graph.junctions.size());
        for (int k = 0; k < 2; ++k) j.parts[k] = tube_of[i][below[k]], graph.tubes[j.parts[k]].end_junction = id;
        j.whole = static_cast<int64_t>(graph.tubes.size());
        tube_of[i + 1][above[0]] = j.whole;
        graph.tubes.push_back({{{i + 1, above[0]}}, id, -1});
        graph.junctions.push_back(j);
      } else {
        throw Error(ErrorCode::Unsupported,
                    std::to_string(below.size()) + " level set components meet " + std::to_string(above.size()) + " " +
                        slab + " " + where(levels[i][below[0]]) +
                        ": only 2-way splits and merges are meshed; more slices may separate the saddles");
      }
    }
  }
  return graph;
}

}  // namespace hxs
