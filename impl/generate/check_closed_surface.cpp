// SPDX-License-Identifier: BSD-3-Clause
#include "generate/check_closed_surface.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

[[noreturn]] void refuse(const std::string& what) { throw Error(ErrorCode::InvalidMesh, what); }

std::string edge_name(int64_t a, int64_t b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

}  // namespace

void check_closed_surface(const TriangleSurface& s) {
  const int64_t nv = s.num_vertices(), nt = s.num_triangles();
  if (s.coordinates.size() % 3 != 0 || s.triangles.size() % 3 != 0)
    refuse("surface arrays are not multiples of 3");
  if (nt < 4) refuse("surface has " + std::to_string(nt) + " triangles; a closed surface needs at least 4");
  for (int64_t i = 0; i < 3 * nv; ++i)
    if (!std::isfinite(s.coordinates[i])) refuse("vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
  for (int64_t t = 0; t < nt; ++t) {
    const int64_t* f = &s.triangles[3 * t];
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || f[k] >= nv)
        // Out of range, as hxs_mesh_create says of a hex's vertex id.
        throw Error(ErrorCode::OutOfRange,
                    "triangle " + std::to_string(t) + " uses vertex " + std::to_string(f[k]) + " of " + std::to_string(nv));
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) refuse("triangle " + std::to_string(t) + " repeats a vertex");
  }
  // Directed edges (from, to, triangle), sorted by undirected key.
  struct Half { int64_t lo, hi; int64_t from; int64_t tri; };
  std::vector<Half> halves;
  halves.reserve(static_cast<size_t>(3 * nt));
  for (int64_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      int64_t a = s.triangles[3 * t + k], b = s.triangles[3 * t + (k + 1) % 3];
      halves.push_back({std::min(a, b), std::max(a, b), a, t});
    }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri);
  });
  for (size_t i = 0; i < halves.size();) {
    size_t j = i;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    const size_t n = j - i;
    if (n == 1)
      refuse("open surface: edge " + edge_name(halves[i].lo, halves[i].hi) + " belongs to triangle " +
             std::to_string(halves[i].tri) + " only");
    if (n > 2)
      refuse("non-manifold surface: edge " + edge_name(halves[i].lo, halves[i].hi) + " belongs to " +
             std::to_string(n) + " triangles");
    if (halves[i].tri == halves[i + 1].tri) refuse("triangle " + std::to_string(halves[i].tri) + " is repeated");
    if (halves[i].from == halves[i + 1].from)
      refuse("inconsistently oriented surface: triangles " + std::to_string(halves[i].tri) + " and " +
             std::to_string(halves[i + 1].tri) + " traverse edge " + edge_name(halves[i].lo, halves[i].hi) +
             " in the same direction");
    i = j;
  }
  // Vertex fans: the triangles around each vertex must form one cycle (one connected fan).
  std::vector<int64_t> count(static_cast<size_t>(nv), 0);
  for (int64_t id : s.triangles) ++count[static_cast<size_t>(id)];
  // union-find over corners around each vertex, joined through shared edges
  std::vector<int64_t> parent(static_cast<size_t>(3 * nt));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int64_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto corner_of = [&](int64_t tri, int64_t v) {
    for (int k = 0; k < 3; ++k)
      if (s.triangles[3 * tri + k] == v) return 3 * tri + k;
    return int64_t(-1);
  };
  for (size_t i = 0; i + 1 < halves.size(); i += 2) {
    const Half& x = halves[i];
    const Half& y = halves[i + 1];
    for (int64_t v : {x.lo, x.hi}) {
      int64_t a = find(corner_of(x.tri, v)), b = find(corner_of(y.tri, v));
      if (a != b) parent[a] = b;
    }
  }
  std::vector<int64_t> fans(static_cast<size_t>(nv), 0);
  for (int64_t c = 0; c < 3 * nt; ++c)
    if (find(c) == c) ++fans[static_cast<size_t>(s.triangles[c])];
  for (int64_t v = 0; v < nv; ++v)
    if (fans[v] > 1)
      refuse("non-manifold surface: the triangles at vertex " + std::to_string(v) + " form " +
             std::to_string(fans[v]) + " separate fans");
  // One connected surface: a sweep fills one volume.
  std::vector<int64_t> part(static_cast<size_t>(nv));
  std::iota(part.begin(), part.end(), 0);
  auto root = [&](int64_t x) {
    while (part[x] != x) x = part[x] = part[part[x]];
    return x;
  };
  for (int64_t t = 0; t < nt; ++t)
    for (int k = 0; k < 2; ++k) {
      const int64_t a = root(s.triangles[3 * t + k]), b = root(s.triangles[3 * t + k + 1]);
      if (a != b) part[a] = b;
    }
  int64_t parts = 0;
  for (int64_t v = 0; v < nv; ++v)
    if (count[v] > 0 && root(v) == v) ++parts;
  if (parts > 1)
    refuse("surface has " + std::to_string(parts) + " separate parts; the sweep meshes one connected volume");
}

}  // namespace hxs
