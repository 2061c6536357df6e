// SPDX-License-Identifier: BSD-3-Clause
#include "generate/slice.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

namespace hxs {

std::vector<Slice> split_slices(double value, const std::vector<double>& coordinates,
                                const std::vector<int64_t>& triangles, const std::vector<int64_t>& triangle_tets) {
  const int64_t nv = static_cast<int64_t>(coordinates.size() / 3), nt = static_cast<int64_t>(triangles.size() / 3);
  std::vector<int64_t> parent(static_cast<size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int64_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int64_t t = 0; t < nt; ++t)
    for (int k = 0; k < 2; ++k) {
      const int64_t a = find(triangles[3 * t + k]), b = find(triangles[3 * t + k + 1]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  // Components in order of their smallest vertex, vertices renumbered in order.
  std::vector<int64_t> comp_of_root(static_cast<size_t>(nv), -1), local(static_cast<size_t>(nv), -1);
  std::vector<Slice> slices;
  std::vector<uint8_t> used(static_cast<size_t>(nv), 0);
  for (int64_t id : triangles) used[id] = 1;
  for (int64_t v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    const int64_t r = find(v);
    if (comp_of_root[r] < 0) {
      comp_of_root[r] = static_cast<int64_t>(slices.size());
      slices.emplace_back();
      slices.back().value = value;
    }
    Slice& s = slices[comp_of_root[r]];
    local[v] = s.num_vertices();
    for (int d = 0; d < 3; ++d) s.coordinates.push_back(coordinates[3 * v + d]);
  }
  for (int64_t t = 0; t < nt; ++t) {
    Slice& s = slices[comp_of_root[find(triangles[3 * t])]];
    for (int k = 0; k < 3; ++k) s.triangles.push_back(local[triangles[3 * t + k]]);
    if (s.tet < 0 && static_cast<size_t>(t) < triangle_tets.size()) s.tet = triangle_tets[t];
  }
  for (Slice& s : slices) {
    std::map<std::pair<int64_t, int64_t>, int> directed;
    for (int64_t t = 0; t < s.num_triangles(); ++t)
      for (int k = 0; k < 3; ++k) ++directed[{s.triangles[3 * t + k], s.triangles[3 * t + (k + 1) % 3]}];
    int64_t edges = 0;
    std::vector<int64_t> next(static_cast<size_t>(s.num_vertices()), -1);
    bool pinched = false;
    for (const auto& [e, n] : directed) {
      const bool twin = directed.count({e.second, e.first}) != 0;
      if (!twin || e.first < e.second) ++edges;
      if (!twin) {
        if (next[e.first] >= 0) pinched = true;
        next[e.first] = e.second;
      }
      if (n > 1) pinched = true;
    }
    s.euler = s.num_vertices() - edges + s.num_triangles();
    if (pinched) continue;
    std::vector<uint8_t> seen(next.size(), 0);
    for (int64_t v = 0; v < s.num_vertices(); ++v) {
      if (next[v] < 0 || seen[v]) continue;
      std::vector<int64_t> loop;
      int64_t w = v;
      for (int64_t guard = 0; guard <= s.num_vertices() && w >= 0 && !seen[w]; ++guard) {
        seen[w] = 1;
        loop.push_back(w);
        w = next[w];
      }
      if (w != v) {  // not closed: inconsistent boundary
        s.boundary_loops.clear();
        break;
      }
      s.boundary_loops.push_back(std::move(loop));
    }
  }
  return slices;
}

}  // namespace hxs
