// SPDX-License-Identifier: BSD-3-Clause
#include "generate/pad_boundary.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/hex_topology.hpp"

namespace hxs {

PaddedMesh pad_boundary(const HexMesh& mesh, double depth) {
  if (!(depth > 0 && depth < 1)) throw Error(ErrorCode::InvalidArgument, "padding depth must be in (0, 1)");
  const HexTopology& topo = mesh.topology();
  const int64_t nv = mesh.num_vertices();
  PaddedMesh out;
  out.coordinates = mesh.coordinates();
  out.copy_of.assign(static_cast<size_t>(nv), -1);
  std::vector<int64_t> copy(static_cast<size_t>(nv), -1);
  for (VertexId v : topo.boundary_vertices()) {
    copy[v.value()] = static_cast<int64_t>(out.copy_of.size());
    out.copy_of.push_back(v.value());
    for (int d = 0; d < 3; ++d) out.coordinates.push_back(mesh.coordinates()[3 * v.value() + d]);
  }
  auto at = [&](int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&mesh.coordinates()[3 * v]); };
  // Each copy moves inwards along the vertex normal by `depth` of the smallest depth the hexes
  // at the vertex reach along it: a thin hex at a boundary vertex (a cap rim, a pole) then
  // keeps its orientation, where a move towards the far ends of the interior edges may flip it.
  std::vector<Eigen::Vector3d> normal(static_cast<size_t>(nv), Eigen::Vector3d::Zero());
  for (QuadId q : topo.boundary_quads()) {
    const auto c = topo.quad_vertices(q);
    const Eigen::Vector3d n = (at(c[2].value()) - at(c[0].value())).cross(at(c[3].value()) - at(c[1].value()));
    for (int k = 0; k < 4; ++k) normal[c[k].value()] += n;
  }
  for (VertexId vid : topo.boundary_vertices()) {
    const int64_t v = vid.value();
    const double length = normal[v].norm();
    const Eigen::Vector3d n = length > 0 ? Eigen::Vector3d(normal[v] / length) : Eigen::Vector3d::Zero();
    double reach = std::numeric_limits<double>::infinity();
    for (HexId h : topo.vertex_hexes(vid)) {
      double deepest = 0;
      for (int c = 0; c < 8; ++c) deepest = std::max(deepest, (at(v) - at(mesh.hexes()[8 * h.value() + c])).dot(n));
      reach = std::min(reach, deepest);
    }
    if (!std::isfinite(reach)) reach = 0;
    Eigen::Map<Eigen::Vector3d>(&out.coordinates[3 * copy[v]]) = at(v) - depth * reach * n;
  }
  out.hexes = mesh.hexes();
  for (int64_t& id : out.hexes)
    if (copy[id] >= 0) id = copy[id];
  out.hexes.reserve(out.hexes.size() + 8 * topo.boundary_quads().size());
  // quad_vertices of a boundary quad turn counter-clockwise seen from outside: as a hex's top
  // face (corners 4-7) over its copies (corners 0-3) the new hex is positively oriented.
  for (QuadId q : topo.boundary_quads()) {
    const auto c = topo.quad_vertices(q);
    for (int k = 0; k < 4; ++k) out.hexes.push_back(copy[c[k].value()]);
    for (int k = 0; k < 4; ++k) out.hexes.push_back(c[k].value());
  }
  return out;
}

}  // namespace hxs
