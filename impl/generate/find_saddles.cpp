// SPDX-License-Identifier: BSD-3-Clause
#include "generate/find_saddles.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace hxs {
namespace {

bool above(const std::vector<double>& u, int64_t a, int64_t v) { return u[a] > u[v] || (u[a] == u[v] && a > v); }

int64_t find_root(std::vector<int64_t>& parent, int64_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::vector<SweepSaddle> find_saddles(const TetMesh& mesh, const TriangleSurface& boundary, const std::vector<double>& u,
                                      const std::vector<uint8_t>& fixed) {
  const int64_t nv = mesh.num_vertices(), ns = boundary.num_vertices();
  std::vector<SweepSaddle> saddles;
  auto add = [&](int64_t v, bool on_boundary) {
    saddles.push_back({{mesh.coordinates[3 * v], mesh.coordinates[3 * v + 1], mesh.coordinates[3 * v + 2]}, u[v], on_boundary});
  };
  // Surface vertices: sign changes along the link cycle = link edges whose ends differ.
  std::vector<int64_t> changes(static_cast<size_t>(ns), 0);
  for (int64_t t = 0; t < boundary.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int64_t v = boundary.triangles[3 * t + k], a = boundary.triangles[3 * t + (k + 1) % 3],
                    b = boundary.triangles[3 * t + (k + 2) % 3];
      if (above(u, a, v) != above(u, b, v)) ++changes[v];
    }
  std::vector<uint8_t> on_surface(static_cast<size_t>(nv), 0);
  for (int64_t v = 0; v < ns; ++v) on_surface[v] = 1;
  for (int64_t v = 0; v < ns; ++v)
    if (!fixed[v] && changes[v] > 2) add(v, true);
  // Interior vertices: components of the lower and of the upper link.
  std::vector<int64_t> offsets(static_cast<size_t>(nv + 1), 0);
  for (int64_t id : mesh.tets) ++offsets[id + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<int64_t> incident(static_cast<size_t>(offsets.back()));
  std::vector<int64_t> cursor(offsets.begin(), offsets.end() - 1);
  for (int64_t t = 0; t < mesh.num_tets(); ++t)
    for (int k = 0; k < 4; ++k) incident[cursor[mesh.tets[4 * t + k]]++] = t;
  std::vector<int64_t> link, parent;
  for (int64_t v = 0; v < nv; ++v) {
    if (on_surface[v] || fixed[v]) continue;
    link.clear();
    for (int64_t i = offsets[v]; i < offsets[v + 1]; ++i)
      for (int k = 0; k < 4; ++k)
        if (mesh.tets[4 * incident[i] + k] != v) link.push_back(mesh.tets[4 * incident[i] + k]);
    std::vector<int64_t> verts(link);
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    auto local = [&](int64_t x) { return std::lower_bound(verts.begin(), verts.end(), x) - verts.begin(); };
    parent.resize(verts.size());
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t i = 0; i + 2 < link.size(); i += 3) {
      const std::array<int64_t, 3> tri{{link[i], link[i + 1], link[i + 2]}};
      for (int a = 0; a < 3; ++a) {
        const int64_t x = tri[a], y = tri[(a + 1) % 3];
        if (above(u, x, v) != above(u, y, v)) continue;
        const int64_t rx = find_root(parent, local(x)), ry = find_root(parent, local(y));
        if (rx != ry) parent[rx] = ry;
      }
    }
    int lower = 0, upper = 0;
    for (size_t i = 0; i < verts.size(); ++i)
      if (find_root(parent, static_cast<int64_t>(i)) == static_cast<int64_t>(i)) (above(u, verts[i], v) ? upper : lower)++;
    if (lower > 1 || upper > 1) add(v, false);
  }
  std::stable_sort(saddles.begin(), saddles.end(), [](const SweepSaddle& a, const SweepSaddle& b) { return a.value < b.value; });
  return saddles;
}

}  // namespace hxs
