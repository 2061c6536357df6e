// SPDX-License-Identifier: BSD-3-Clause
#include "generate/boundary_distance_relative.hpp"

#include <algorithm>

#include "core/hex_topology.hpp"

namespace hxs {

double boundary_distance_relative(const HexMesh& mesh, const TriangleSurface& surface, const SurfaceTree& tree,
                                  double diagonal) {
  const HexTopology& topo = mesh.topology();
  std::vector<int64_t> triangles;
  for (QuadId q : topo.boundary_quads()) {
    const auto c = topo.quad_vertices(q);
    triangles.insert(triangles.end(), {c[0].value(), c[1].value(), c[2].value(), c[0].value(), c[2].value(), c[3].value()});
  }
  double farthest = 0;
  for (VertexId v : topo.boundary_vertices())
    farthest = std::max(farthest, tree.distance(Eigen::Map<const Eigen::Vector3d>(&mesh.coordinates()[3 * v.value()])));
  if (!triangles.empty()) {
    const SurfaceTree hex_boundary(mesh.coordinates(), triangles);
    for (int64_t v = 0; v < surface.num_vertices(); ++v)
      farthest = std::max(farthest, hex_boundary.distance(Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * v])));
  }
  return farthest / diagonal;
}

}  // namespace hxs
