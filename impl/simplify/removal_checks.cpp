// SPDX-License-Identifier: BSD-3-Clause
#include "simplify/removal_checks.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/validate_mesh.hpp"

namespace hxs {
namespace {

// The first topological defect of a validation, or empty.
std::string topological_defect(const ValidationReport& r) {
  if (!r.topology_checked) return "a hex uses one vertex twice";
  if (!r.duplicate_hexes.empty()) return "hex " + std::to_string(r.duplicate_hexes[0].value()) + " duplicates another";
  if (!r.non_manifold_quads.empty()) return "quad " + std::to_string(r.non_manifold_quads[0].value()) + " is in more than two hexes";
  if (!r.non_manifold_edges.empty()) return "edge " + std::to_string(r.non_manifold_edges[0].value()) + " is not manifold";
  if (!r.non_manifold_vertices.empty()) return "vertex " + std::to_string(r.non_manifold_vertices[0].value()) + " is not manifold";
  if (!r.open_boundary_edges.empty()) return "the boundary is open at edge " + std::to_string(r.open_boundary_edges[0].value());
  if (!r.inconsistent_quads.empty()) return "quad " + std::to_string(r.inconsistent_quads[0].value()) + " is oriented inconsistently";
  return {};
}

std::array<int64_t, 2> max_valences(const HexTopology& t) {
  std::array<int64_t, 2> m{0, 0};
  for (int64_t e = 0; e < t.num_edges(); ++e) {
    int64_t& slot = m[t.is_boundary_edge(EdgeId(e)) ? 1 : 0];
    slot = std::max(slot, t.edge_valence(EdgeId(e)));
  }
  return m;
}

int64_t count_low_valence_interior_edges(const HexTopology& t) {
  int64_t n = 0;
  for (int64_t e = 0; e < t.num_edges(); ++e) n += !t.is_boundary_edge(EdgeId(e)) && t.edge_valence(EdgeId(e)) < 3;
  return n;
}

// Boundary vertices in fewer than 3 boundary quads; the first one in *first.
int64_t count_low_valence_boundary_vertices(const HexMesh& mesh, const HexTopology& t, int64_t* first) {
  std::vector<int32_t> boundary_quads(static_cast<size_t>(mesh.num_vertices()), 0);
  for (QuadId q : t.boundary_quads())
    for (VertexId v : t.quad_vertices(q)) ++boundary_quads[static_cast<size_t>(v.value())];
  int64_t n = 0;
  for (VertexId v : t.boundary_vertices())
    if (boundary_quads[static_cast<size_t>(v.value())] < 3 && n++ == 0 && first) *first = v.value();
  return n;
}

}  // namespace

TopologyInvariants measure_invariants(const HexMesh& mesh, int64_t max_valence) {
  if (mesh.num_hexes() == 0) throw Error(ErrorCode::InvalidMesh, "the mesh has no hexes");
  const ValidationReport r = validate_mesh(mesh);
  const std::string defect = topological_defect(r);
  if (!defect.empty()) throw Error(ErrorCode::InvalidMesh, "the mesh cannot be simplified: " + defect);
  TopologyInvariants inv;
  inv.euler_volume = r.euler_volume;
  inv.euler_boundary = r.euler_boundary;
  inv.boundary_components = r.boundary_components;
  const auto m = max_valences(mesh.topology());
  inv.max_interior_valence = max_valence > 0 ? max_valence : m[0] + 1;
  inv.max_boundary_valence = max_valence > 0 ? max_valence : m[1] + 1;
  inv.low_valence_interior_edges = count_low_valence_interior_edges(mesh.topology());
  inv.low_valence_boundary_vertices = count_low_valence_boundary_vertices(mesh, mesh.topology(), nullptr);
  return inv;
}

std::string check_removal_result(const HexMesh& mesh, const TopologyInvariants& inv) {
  const ValidationReport r = validate_mesh(mesh);
  std::string defect = topological_defect(r);
  if (!defect.empty()) return defect;
  if (r.euler_volume != inv.euler_volume) return "the volume Euler characteristic would change";
  if (r.euler_boundary != inv.euler_boundary) return "the surface Euler characteristic would change";
  if (r.boundary_components != inv.boundary_components) return "the number of boundary surfaces would change";
  const HexTopology& t = mesh.topology();
  int64_t low_interior = 0;
  for (int64_t e = 0; e < t.num_edges(); ++e) {
    const int64_t valence = t.edge_valence(EdgeId(e));
    const bool boundary = t.is_boundary_edge(EdgeId(e));
    if (valence > (boundary ? inv.max_boundary_valence : inv.max_interior_valence))
      return (boundary ? "boundary edge " : "interior edge ") + std::to_string(e) + " would have valence " + std::to_string(valence);
    if (!boundary && valence < 3 && ++low_interior > inv.low_valence_interior_edges)
      return "interior edge " + std::to_string(e) + " would have valence " + std::to_string(valence);
  }
  int64_t first = -1;
  if (count_low_valence_boundary_vertices(mesh, t, &first) > inv.low_valence_boundary_vertices)
    return "boundary vertex " + std::to_string(first) + " would be in fewer than 3 boundary quads";
  return {};
}

}  // namespace hxs
