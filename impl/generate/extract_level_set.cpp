// SPDX-License-Identifier: BSD-3-Clause
#include "generate/extract_level_set.hpp"

#include <algorithm>
#include <unordered_map>

#include "generate/harmonic_field.hpp"

namespace hxs {

std::vector<Slice> extract_level_set(const TetMesh& mesh, const std::vector<double>& u, double value) {
  std::unordered_map<uint64_t, int64_t> edge_vertex;
  std::vector<double> coords, exact;  // kept crossings, and the exact ones for orientation
  std::vector<int64_t> tris, tri_tets;
  const uint64_t n = static_cast<uint64_t>(mesh.num_vertices());
  auto crossing = [&](int64_t lo, int64_t hi) {  // lo below, hi above
    const uint64_t key = static_cast<uint64_t>(std::min(lo, hi)) * n + static_cast<uint64_t>(std::max(lo, hi));
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    const double t = (value - u[lo]) / (u[hi] - u[lo]), kept = std::clamp(t, 0.01, 0.99);
    const int64_t id = static_cast<int64_t>(coords.size() / 3);
    for (int d = 0; d < 3; ++d) {
      coords.push_back((1 - kept) * mesh.coordinates[3 * lo + d] + kept * mesh.coordinates[3 * hi + d]);
      exact.push_back((1 - t) * mesh.coordinates[3 * lo + d] + t * mesh.coordinates[3 * hi + d]);
    }
    edge_vertex.emplace(key, id);
    return id;
  };
  int64_t current_tet = -1;
  auto emit = [&](int64_t a, int64_t b, int64_t c, const double g[3]) {
    // The exact cut of a tet by a level of a linear field is planar and convex, so its
    // orientation against the gradient is well defined.
    const double* p = &exact[3 * a];
    const double* q = &exact[3 * b];
    const double* r = &exact[3 * c];
    const double e1[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, e2[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const double nx = e1[1] * e2[2] - e1[2] * e2[1], ny = e1[2] * e2[0] - e1[0] * e2[2], nz = e1[0] * e2[1] - e1[1] * e2[0];
    if (nx * g[0] + ny * g[1] + nz * g[2] < 0) std::swap(b, c);
    tris.insert(tris.end(), {a, b, c});
    tri_tets.push_back(current_tet);
  };
  for (int64_t t = 0; t < mesh.num_tets(); ++t) {
    const int64_t* v = &mesh.tets[4 * t];
    int64_t lo[4], hi[4];
    int nl = 0, nh = 0;
    for (int k = 0; k < 4; ++k) (u[v[k]] >= value ? hi[nh++] : lo[nl++]) = v[k];
    if (nl == 0 || nh == 0) continue;
    current_tet = t;
    double g[3];
    tet_gradient(mesh, u, t, g);
    if (nl == 1) {
      emit(crossing(lo[0], hi[0]), crossing(lo[0], hi[1]), crossing(lo[0], hi[2]), g);
    } else if (nh == 1) {
      emit(crossing(lo[0], hi[0]), crossing(lo[1], hi[0]), crossing(lo[2], hi[0]), g);
    } else {
      const int64_t a = crossing(lo[0], hi[0]), b = crossing(lo[0], hi[1]), c = crossing(lo[1], hi[1]),
                    d = crossing(lo[1], hi[0]);
      emit(a, b, c, g);
      emit(a, c, d, g);
    }
  }
  return split_slices(value, coords, tris, tri_tets);
}

std::vector<Slice> extract_end_cap(const TriangleSurface& boundary, const std::vector<uint8_t>& in_set, bool is_minimum,
                                   double value, const std::vector<int64_t>& vertex_tet) {
  std::vector<int64_t> tris, tri_tets;
  for (int64_t t = 0; t < boundary.num_triangles(); ++t) {
    const int64_t* f = &boundary.triangles[3 * t];
    if (in_set[f[0]] && in_set[f[1]] && in_set[f[2]]) {
      if (is_minimum) tris.insert(tris.end(), {f[0], f[2], f[1]});
      else tris.insert(tris.end(), {f[0], f[1], f[2]});
      tri_tets.push_back(static_cast<size_t>(f[0]) < vertex_tet.size() ? vertex_tet[f[0]] : -1);
    }
  }
  return split_slices(value, boundary.coordinates, tris, tri_tets);
}

}  // namespace hxs
