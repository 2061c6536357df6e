// SPDX-License-Identifier: BSD-3-Clause
#include "core/validate_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>

#include "core/error.hpp"
#include "core/find_duplicates.hpp"
#include "core/hex_reference.hpp"
#include "core/disjoint_sets.hpp"
#include "core/find_non_manifold_vertices.hpp"
#include "core/hex_topology.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double det3(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

bool has_repeated_vertex(const HexMesh& mesh, int64_t h) {
  const int64_t* c = mesh.hexes().data() + 8 * h;
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (c[i] == c[j]) return true;
  return false;
}

void check_geometry(const HexMesh& mesh, ValidationReport& r) {
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    if (has_repeated_vertex(mesh, h)) {
      r.degenerate_hexes.push_back(HexId(h));
      continue;
    }
    const auto jac = corner_jacobians(mesh, HexId(h));
    // Degenerate: a corner tet whose volume is negligible against its edge lengths (a scale-
    // free test; the threshold is far below any usable element's scaled Jacobian).
    bool degenerate = false, inverted = false;
    for (int c = 0; c < 8; ++c) {
      const Vec3 p = mesh.point(mesh.hex_vertex(HexId(h), c));
      double scale = 1.0;
      for (int n : hex_ref::kCornerNeighbors[c]) scale *= norm(sub(mesh.point(mesh.hex_vertex(HexId(h), n)), p));
      if (!(scale > 0) || std::abs(jac[c]) <= 1e-12 * scale) degenerate = true;
      else if (jac[c] < 0) inverted = true;
    }
    if (degenerate) r.degenerate_hexes.push_back(HexId(h));
    else if (inverted) r.inverted_hexes.push_back(HexId(h));
  }
}

// Hash-based, so linear in the mesh size (expected).
void check_duplicates(const HexMesh& mesh, ValidationReport& r) {
  const int64_t nv = mesh.num_vertices(), nh = mesh.num_hexes();
  const double* x = mesh.coordinates().data();
  auto coordinate_bits = [x](int64_t v, int k) {
    const double c = x[3 * v + k] == 0.0 ? 0.0 : x[3 * v + k];  // -0.0 equals 0.0
    uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    return bits;
  };
  for (int64_t v : find_duplicates(
           nv,
           [&](int64_t v) {
             return mix_hash(coordinate_bits(v, 0) ^ mix_hash(coordinate_bits(v, 1) ^ mix_hash(coordinate_bits(v, 2))));
           },
           [x](int64_t a, int64_t b) {
             return x[3 * a] == x[3 * b] && x[3 * a + 1] == x[3 * b + 1] && x[3 * a + 2] == x[3 * b + 2];
           }))
    r.duplicate_vertices.push_back(VertexId(v));

  // Hexes are equal when they use the same vertex set, in any order.
  const int64_t* ids = mesh.hexes().data();
  auto sorted_corners = [ids](int64_t h) {
    std::array<int64_t, 8> c;
    std::copy_n(ids + 8 * h, 8, c.begin());
    std::sort(c.begin(), c.end());
    return c;
  };
  for (int64_t h : find_duplicates(
           nh,
           [&](int64_t h) {
             uint64_t acc = 0;
             for (int64_t id : sorted_corners(h)) acc = mix_hash(acc ^ static_cast<uint64_t>(id));
             return acc;
           },
           [&](int64_t a, int64_t b) { return sorted_corners(a) == sorted_corners(b); }))
    r.duplicate_hexes.push_back(HexId(h));

  std::vector<uint8_t> used(nv, 0);
  for (int64_t id : mesh.hexes()) used[id] = 1;
  for (int64_t v = 0; v < nv; ++v)
    if (!used[v]) r.unreferenced_vertices.push_back(VertexId(v));
}

// Interior quads must be wound oppositely by their two hexes (each lists it outward).
void check_orientation(const HexMesh& mesh, const HexTopology& t, ValidationReport& r) {
  for (int64_t q = 0; q < t.num_quads(); ++q) {
    const QuadId quad(q);
    if (t.is_boundary_quad(quad)) continue;
    const auto a = t.quad_vertices(quad);
    const HexId hb = t.quad_hex(quad, 1);
    const auto& fc = hex_ref::kFaceCorners[t.quad_local_face(quad, 1)];
    std::array<VertexId, 4> b;
    for (int i = 0; i < 4; ++i) b[i] = mesh.hex_vertex(hb, fc[i]);
    const int k = static_cast<int>(std::find(b.begin(), b.end(), a[0]) - b.begin());
    // Opposite winding: the corner after a[0] in b is a[3].
    if (k == 4 || b[(k + 1) % 4] != a[3]) r.inconsistent_quads.push_back(quad);
  }
}

void check_boundary(const HexTopology& t, ValidationReport& r) {
  std::vector<int64_t> count(t.num_edges(), 0);
  for (QuadId q : t.boundary_quads())
    for (int k = 0; k < 4; ++k) ++count[t.quad_edge(q, k).value()];
  for (EdgeId e : t.boundary_edges())
    if (count[e.value()] != 2) r.open_boundary_edges.push_back(e);

  DisjointSets64 uf(static_cast<size_t>(t.num_vertices()));
  for (EdgeId e : t.boundary_edges()) {
    const auto ends = t.edge_vertices(e);
    uf.unite(ends[0].value(), ends[1].value());
  }
  for (VertexId v : t.boundary_vertices())
    if (uf.find(v.value()) == v.value()) ++r.boundary_components;
  r.num_boundary_vertices = static_cast<int64_t>(t.boundary_vertices().size());
  r.num_boundary_edges = static_cast<int64_t>(t.boundary_edges().size());
  r.num_boundary_quads = static_cast<int64_t>(t.boundary_quads().size());
  r.euler_boundary = r.num_boundary_vertices - r.num_boundary_edges + r.num_boundary_quads;
  r.genus = (2 * r.boundary_components - r.euler_boundary) / 2;
}

}  // namespace

std::array<double, 8> corner_jacobians(const HexMesh& mesh, HexId h) {
  std::array<double, 8> out;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p = mesh.point(mesh.hex_vertex(h, c));
    const auto& n = hex_ref::kCornerTripod[c];
    out[c] = det3(sub(mesh.point(mesh.hex_vertex(h, n[0])), p), sub(mesh.point(mesh.hex_vertex(h, n[1])), p),
                  sub(mesh.point(mesh.hex_vertex(h, n[2])), p));
  }
  return out;
}

bool ValidationReport::valid() const {
  return topology_checked && degenerate_hexes.empty() && inverted_hexes.empty() && duplicate_hexes.empty() &&
         non_manifold_quads.empty() && non_manifold_edges.empty() && non_manifold_vertices.empty() &&
         open_boundary_edges.empty() && inconsistent_quads.empty();
}

ValidationReport validate_mesh(const HexMesh& mesh) {
  ValidationReport r;
  r.num_vertices = mesh.num_vertices();
  r.num_hexes = mesh.num_hexes();
  check_geometry(mesh, r);
  check_duplicates(mesh, r);
  for (HexId h : r.degenerate_hexes)
    if (has_repeated_vertex(mesh, h.value())) return r;  // topology undefined: stop here
  const HexTopology& t = mesh.topology();
  r.topology_checked = true;
  r.num_edges = t.num_edges();
  r.num_quads = t.num_quads();
  r.non_manifold_quads = t.non_manifold_quads();
  r.non_manifold_edges = t.non_manifold_edges();
  check_orientation(mesh, t, r);
  r.non_manifold_vertices = find_non_manifold_vertices(mesh, VertexEdges(t));
  check_boundary(t, r);
  const int64_t referenced = r.num_vertices - static_cast<int64_t>(r.unreferenced_vertices.size());
  r.euler_volume = referenced - r.num_edges + r.num_quads - r.num_hexes;
  return r;
}

}  // namespace hxs
