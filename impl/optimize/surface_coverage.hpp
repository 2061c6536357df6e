// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "optimize/surface_model.hpp"

namespace hxs {

/// The other half of the boundary distance. Holding boundary vertices on the input surface
/// bounds how far the mesh is from the surface, not how far the surface is from the mesh: after
/// a sheet collapse the projected vertices can leave a whole end of a shape uncovered (bone:
/// 2.9 % of the diagonal with every vertex exactly on the surface). Each sample of the input
/// surface (its vertices and triangle centres) is tied to its closest point on the mesh
/// boundary, and pulls that point towards itself once farther than a tolerance:
///   E = Σ_s w_s · (max(0, |c_s(x) − s| − τ_s))²,  c_s = Σ_k b_sk x_k on the closest boundary
/// triangle (b fixed between updates, so E is smooth in x within a round).
class SurfaceCoverage {
 public:
  /// Samples of `surface` mapped into the caller's coordinates (x' = (x − centre) / unit).
  SurfaceCoverage(const HexMesh& mesh, const SurfaceModel& surface, const Point3& centre, double unit);

  /// Re-ties every sample to its closest point on the boundary of the mesh at coordinates x
  /// (the caller's coordinates, 3 per vertex); `tolerance` and `weight` per mesh vertex (a
  /// sample takes its closest triangle's mean). O(#samples · log #boundary faces).
  void update(const std::vector<double>& x, const std::vector<double>& vertex_tolerance,
              const std::vector<double>& vertex_weight, int threads);

  /// E at x; adds its gradient to g. Ordered sums: independent of the thread count.
  double evaluate(const std::vector<double>& x, std::vector<double>& g) const;

  /// Per mesh vertex (3 per vertex, zero for most), a step towards covering the surface: the
  /// mean, over the ties it takes part in, of the move that brings each tied point to within the
  /// tolerance of its sample (weighted by the vertex's barycentric weight); and for the vertex
  /// nearest a sample left uncovered by more than twice the tolerance, half the way to the
  /// farthest such sample instead, so the largest gaps close first.
  std::vector<double> pull(const std::vector<double>& x) const;

 private:
  struct Tie {
    int64_t triangle = -1;  // in boundary_triangles_; the next update's search hint
    int64_t v[3];
    double b[3];
    double tolerance, weight;
  };
  std::vector<Point3> samples_;
  std::vector<int64_t> boundary_triangles_;  // 3 mesh vertex ids each, two per boundary quad
  std::vector<Tie> ties_;                    // one per sample
  // out = sample s − its tied point at x; returns |out|.
  double gap(size_t s, const std::vector<double>& x, double out[3]) const;
};

}  // namespace hxs
