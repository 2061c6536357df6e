// SPDX-License-Identifier: BSD-3-Clause
#include "generate/cover_surface.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"

namespace hxs {
namespace {

Eigen::Vector3d at(const std::vector<double>& c, int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&c[3 * v]); }

}  // namespace

CoverResult cover_surface(std::vector<double>& coordinates, const std::vector<int64_t>& hexes,
                          const std::vector<SmoothKind>& kinds, const TriangleSurface& surface, const SurfaceTree& tree,
                          double tolerance, double quality_floor, int rounds) {
  CoverResult result;
  const HexMesh mesh(coordinates, hexes);
  const HexTopology& topo = mesh.topology();
  const int64_t nv = static_cast<int64_t>(coordinates.size() / 3);
  std::vector<std::vector<int64_t>> vertex_hexes(static_cast<size_t>(nv));
  for (int64_t h = 0; h < static_cast<int64_t>(hexes.size() / 8); ++h)
    for (int k = 0; k < 8; ++k) vertex_hexes[hexes[8 * h + k]].push_back(h);
  auto local_quality = [&](int64_t v) {
    double q = 1.0;
    for (int64_t h : vertex_hexes[v]) q = std::min(q, min_corner_scaled_jacobian(coordinates, &hexes[8 * h]));
    return q;
  };
  // Outward vertex normals of the input: a boundary vertex pulls only input points on its own
  // side of a thin part (both sides of an ear lie close together).
  std::vector<Eigen::Vector3d> input_normal(static_cast<size_t>(surface.num_vertices()), Eigen::Vector3d::Zero());
  double signed_volume = 0;
  for (int64_t t = 0; t < surface.num_triangles(); ++t) {
    const int64_t* f = &surface.triangles[3 * t];
    const Eigen::Vector3d a = at(surface.coordinates, f[0]), b = at(surface.coordinates, f[1]), c = at(surface.coordinates, f[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    signed_volume += a.dot(b.cross(c));
    for (int k = 0; k < 3; ++k) input_normal[f[k]] += n;
  }
  if (signed_volume < 0)
    for (auto& n : input_normal) n = -n;
  std::vector<int64_t> boundary;
  for (VertexId v : topo.boundary_vertices()) boundary.push_back(v.value());
  // Interior relaxation: the boundary held, the interior smoothed under the quality guard.
  std::vector<SmoothKind> held(kinds.size(), SmoothKind::Interior);
  for (int64_t v : boundary) held[v] = SmoothKind::Fixed;
  std::vector<double> best = coordinates;
  for (int round = 0; round <= rounds; ++round) {
    std::vector<int64_t> triangles;
    std::vector<Eigen::Vector3d> normal(static_cast<size_t>(nv), Eigen::Vector3d::Zero());
    for (QuadId q : topo.boundary_quads()) {
      const auto c = topo.quad_vertices(q);
      triangles.insert(triangles.end(), {c[0].value(), c[1].value(), c[2].value(), c[0].value(), c[2].value(), c[3].value()});
      // quad_vertices turn counter-clockwise seen from outside: the normal points out.
      const Eigen::Vector3d n = (at(coordinates, c[2].value()) - at(coordinates, c[0].value()))
                                    .cross(at(coordinates, c[3].value()) - at(coordinates, c[1].value()));
      for (int k = 0; k < 4; ++k) normal[c[k].value()] += n;
    }
    const SurfaceTree hex_boundary(coordinates, triangles);
    // Per boundary vertex the farthest missed input vertex it is the nearest boundary vertex of
    // (outside the hexes or inside, a bump or a crease), when their normals agree.
    std::vector<std::pair<double, int64_t>> pull(static_cast<size_t>(nv), {0.0, -1});
    double farthest = 0;
    for (int64_t i = 0; i < surface.num_vertices(); ++i) {
      const Eigen::Vector3d p = at(surface.coordinates, i);
      const double d = hex_boundary.distance(p);
      farthest = std::max(farthest, d);
      if (d <= tolerance) continue;
      int64_t best = -1;
      double best_d = 1e300;
      for (int64_t b : boundary) {
        const double e = (at(coordinates, b) - p).squaredNorm();
        if (e < best_d) best_d = e, best = b;
      }
      if (best < 0 || kinds[best] == SmoothKind::Fixed || input_normal[i].dot(normal[best]) <= 0) continue;
      if (d > pull[best].first) pull[best] = {d, i};
    }
    if (round == 0) result.before = farthest;
    // A pulled vertex leaves a gap where it was, so the farthest miss can rise again between
    // rounds: the best state measured is the result.
    if (round == 0 || farthest < result.after) result.after = farthest, best = coordinates;
    if (round == rounds) break;
    int64_t moved = 0;
    for (int64_t b : boundary) {
      if (pull[b].second < 0) continue;
      const Eigen::Vector3d old = at(coordinates, b), p = at(surface.coordinates, pull[b].second);
      const double before = local_quality(b);
      for (double t = 1.0; t >= 0.125; t *= 0.5) {
        const Eigen::Vector3d x = t == 1.0 ? p : tree.closest_point(old + t * (p - old));
        Eigen::Map<Eigen::Vector3d> position(&coordinates[3 * b]);
        position = x;
        if (local_quality(b) >= std::min(before, quality_floor)) {
          ++moved;
          break;
        }
        position = old;
      }
    }
    result.moved += moved;
    if (moved == 0) break;
    smooth_swept_mesh(coordinates, hexes, held, tree, 10);
  }
  coordinates = std::move(best);
  return result;
}

}  // namespace hxs
