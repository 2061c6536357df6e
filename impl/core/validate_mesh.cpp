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

// The power of two 2^-e (exact) that brings hex h's largest coordinate difference into
// [0.5, 1): the shape tests below then neither overflow (a mesh at 1e300) nor underflow (at
// 1e-160), and their verdicts do not depend on the mesh's scale. False if all corners
// coincide. Differences are taken of halved coordinates, so that coordinates near +-DBL_MAX
// stay finite; halving and power-of-two scaling are exact, so the vectors are exactly the
// corner differences scaled.
bool hex_scale(const HexMesh& mesh, int64_t h, int& exponent) {
  const Vec3 p0 = mesh.point(mesh.hex_vertex(HexId(h), 0));
  double extent = 0;
  for (int c = 1; c < 8; ++c) {
    const Vec3 p = mesh.point(mesh.hex_vertex(HexId(h), c));
    for (int k = 0; k < 3; ++k) extent = std::max(extent, std::abs(0.5 * p[k] - 0.5 * p0[k]));
  }
  if (!(extent > 0)) return false;
  std::frexp(extent, &exponent);
  return true;
}

Vec3 scaled_difference(const Vec3& a, const Vec3& b, int exponent) {
  return {std::ldexp(0.5 * a[0] - 0.5 * b[0], -exponent), std::ldexp(0.5 * a[1] - 0.5 * b[1], -exponent),
          std::ldexp(0.5 * a[2] - 0.5 * b[2], -exponent)};
}

void check_geometry(const HexMesh& mesh, ValidationReport& r) {
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    int exponent = 0;
    if (has_repeated_vertex(mesh, h) || !hex_scale(mesh, h, exponent)) {
      r.degenerate_hexes.push_back(HexId(h));
      continue;
    }
    // Degenerate: a corner tet whose volume is negligible against its edge lengths (a scale-
    // free test; the threshold is far below any usable element's scaled Jacobian).
    bool degenerate = false, inverted = false;
    for (int c = 0; c < 8; ++c) {
      const auto& t = hex_ref::kCornerTripod[c];
      const Vec3 p = mesh.point(mesh.hex_vertex(HexId(h), c));
      const Vec3 a = scaled_difference(mesh.point(mesh.hex_vertex(HexId(h), t[0])), p, exponent);
      const Vec3 b = scaled_difference(mesh.point(mesh.hex_vertex(HexId(h), t[1])), p, exponent);
      const Vec3 d = scaled_difference(mesh.point(mesh.hex_vertex(HexId(h), t[2])), p, exponent);
      const double jac = det3(a, b, d);
      const double scale = norm(a) * norm(b) * norm(d);
      if (!(scale > 0) || std::abs(jac) <= 1e-12 * scale) degenerate = true;
      else if (jac < 0) inverted = true;
    }
    if (degenerate) r.degenerate_hexes.push_back(HexId(h));
    else if (inverted) r.inverted_hexes.push_back(HexId(h));
  }
}

// Hash-based, so linear in the mesh size (expected).
void check_duplicate_vertices(const HexMesh& mesh, ValidationReport& r) {
  const int64_t nv = mesh.num_vertices();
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

  std::vector<uint8_t> used(nv, 0);
  for (int64_t id : mesh.hexes()) used[id] = 1;
  for (int64_t v = 0; v < nv; ++v)
    if (!used[v]) r.unreferenced_vertices.push_back(VertexId(v));
}

// Hexes are equal when they use the same vertex set, in any order.
void check_duplicate_hexes(const HexMesh& mesh, ValidationReport& r) {
  const int64_t* ids = mesh.hexes().data();
  auto sorted_corners = [ids](int64_t h) {
    std::array<int64_t, 8> c;
    std::copy_n(ids + 8 * h, 8, c.begin());
    std::sort(c.begin(), c.end());
    return c;
  };
  for (int64_t h : find_duplicates(
           mesh.num_hexes(),
           [&](int64_t h) {
             uint64_t acc = 0;
             for (int64_t id : sorted_corners(h)) acc = mix_hash(acc ^ static_cast<uint64_t>(id));
             return acc;
           },
           [&](int64_t a, int64_t b) { return sorted_corners(a) == sorted_corners(b); }))
    r.duplicate_hexes.push_back(HexId(h));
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

// The checks that decide "valid for structure", in the order their problems are reported.
// False when a hex repeats a vertex (r.repeated_vertex_hex): nothing topological is defined.
bool check_structure(const HexMesh& mesh, const VertexEdges* vertex_edges, int threads, ValidationReport& r) {
  for (int64_t h = 0; h < mesh.num_hexes(); ++h)
    if (has_repeated_vertex(mesh, h)) {
      r.repeated_vertex_hex = HexId(h);
      return false;
    }
  check_duplicate_hexes(mesh, r);
  const HexTopology& t = mesh.topology(threads);
  r.topology_checked = true;
  r.num_edges = t.num_edges();
  r.num_quads = t.num_quads();
  r.non_manifold_quads = t.non_manifold_quads();
  r.non_manifold_edges = t.non_manifold_edges();
  r.non_manifold_vertices =
      vertex_edges ? find_non_manifold_vertices(mesh, *vertex_edges, threads)
                   : find_non_manifold_vertices(mesh, VertexEdges(t, threads), threads);
  check_orientation(mesh, t, r);
  check_boundary(t, r);
  return true;
}

// The kinds structure_problem() reports, first failing first; kNone if the mesh is fit.
enum class StructureProblem { kNone, kRepeatedVertex, kDuplicateHex, kQuad, kEdge, kVertex, kOpenBoundary, kOrientation };

StructureProblem first_structure_problem(const ValidationReport& r) {
  if (!r.topology_checked) return StructureProblem::kRepeatedVertex;
  if (!r.duplicate_hexes.empty()) return StructureProblem::kDuplicateHex;
  if (!r.non_manifold_quads.empty()) return StructureProblem::kQuad;
  if (!r.non_manifold_edges.empty()) return StructureProblem::kEdge;
  if (!r.non_manifold_vertices.empty()) return StructureProblem::kVertex;
  if (!r.open_boundary_edges.empty()) return StructureProblem::kOpenBoundary;
  if (!r.inconsistent_quads.empty()) return StructureProblem::kOrientation;
  return StructureProblem::kNone;
}

std::string count_of(size_t n, const char* what) { return " (" + std::to_string(n) + " " + what + ")"; }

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

bool ValidationReport::valid_for_structure() const { return first_structure_problem(*this) == StructureProblem::kNone; }

bool ValidationReport::valid() const {
  return valid_for_structure() && degenerate_hexes.empty() && inverted_hexes.empty();
}

std::string structure_problem(const HexMesh& mesh, const ValidationReport& r) {
  switch (first_structure_problem(r)) {
    case StructureProblem::kNone:
      return "";
    case StructureProblem::kRepeatedVertex: {
      const HexId h = r.repeated_vertex_hex.valid() ? r.repeated_vertex_hex : HexId(0);
      return "hex " + std::to_string(h.value()) + " uses one vertex twice: topology is undefined for it";
    }
    case StructureProblem::kDuplicateHex:
      return "hex " + std::to_string(r.duplicate_hexes.front().value()) +
             " has the same vertices as an earlier hex: the volume is covered twice" +
             count_of(r.duplicate_hexes.size(), "duplicate hexes");
    case StructureProblem::kQuad:
      return "the mesh is not manifold: quad " + std::to_string(r.non_manifold_quads.front().value()) +
             " is shared by more than two hexes" + count_of(r.non_manifold_quads.size(), "such quads");
    case StructureProblem::kEdge: {
      const EdgeId e = r.non_manifold_edges.front();
      const auto v = mesh.topology().edge_vertices(e);
      return "the mesh is not manifold: the hexes around edge " + std::to_string(e.value()) + " (vertices " +
             std::to_string(v[0].value()) + "-" + std::to_string(v[1].value()) + ") do not form a disc or half-disc" +
             count_of(r.non_manifold_edges.size(), "such edges");
    }
    case StructureProblem::kVertex: {
      const VertexId v = r.non_manifold_vertices.front();
      return "the mesh is not manifold at vertex " + std::to_string(v.value()) + ": its hexes do not form a " +
             (mesh.topology().is_boundary_vertex(v) ? "half-ball" : "ball") +
             count_of(r.non_manifold_vertices.size(), "such vertices");
    }
    case StructureProblem::kOpenBoundary:
      return "the boundary is not closed at edge " + std::to_string(r.open_boundary_edges.front().value()) +
             count_of(r.open_boundary_edges.size(), "such edges");
    case StructureProblem::kOrientation:
      return "the hexes are not consistently oriented at quad " + std::to_string(r.inconsistent_quads.front().value()) +
             ": both of its hexes wind it the same way" + count_of(r.inconsistent_quads.size(), "such quads");
  }
  return "";
}

ValidationReport validate_for_structure(const HexMesh& mesh, const VertexEdges& vertex_edges, int threads) {
  ValidationReport r;
  r.num_vertices = mesh.num_vertices();
  r.num_hexes = mesh.num_hexes();
  check_structure(mesh, &vertex_edges, threads, r);
  return r;
}

void require_valid_for_structure(const HexMesh& mesh, const VertexEdges& vertex_edges, int threads) {
  const std::string problem = structure_problem(mesh, validate_for_structure(mesh, vertex_edges, threads));
  if (!problem.empty()) throw Error(ErrorCode::InvalidMesh, problem);
}

ValidationReport validate_mesh(const HexMesh& mesh) {
  ValidationReport r;
  r.num_vertices = mesh.num_vertices();
  r.num_hexes = mesh.num_hexes();
  check_geometry(mesh, r);
  check_duplicate_vertices(mesh, r);
  if (!check_structure(mesh, nullptr, 0, r)) {  // topology undefined: stop here
    check_duplicate_hexes(mesh, r);
    return r;
  }
  const int64_t referenced = r.num_vertices - static_cast<int64_t>(r.unreferenced_vertices.size());
  r.euler_volume = referenced - r.num_edges + r.num_quads - r.num_hexes;
  return r;
}

}  // namespace hxs
