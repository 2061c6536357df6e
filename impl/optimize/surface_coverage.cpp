// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/surface_coverage.hpp"

#include <algorithm>
#include <cmath>

#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "core/parallel_chunks.hpp"
#include "optimize/bounding_volume_tree.hpp"

namespace hxs {
namespace {

constexpr double kSnapShare = 0.5;

Point3 vertex(const std::vector<double>& x, int64_t v) { return {x[3 * v], x[3 * v + 1], x[3 * v + 2]}; }

// Barycentric coordinates of p (a point of triangle abc, e.g. its closest point to a query);
// clamped and renormalised so rounding never gives a weight outside [0, 1]; a degenerate
// triangle gives equal weights.
void barycentric(const Point3& p, const Point3& a, const Point3& b, const Point3& c, double out[3]) {
  double e0[3], e1[3], e2[3];
  for (int k = 0; k < 3; ++k) e0[k] = b[k] - a[k], e1[k] = c[k] - a[k], e2[k] = p[k] - a[k];
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  const double d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1), d20 = dot(e2, e0), d21 = dot(e2, e1);
  const double denom = d00 * d11 - d01 * d01;
  if (!(std::abs(denom) > 1e-30 * (d00 * d11 + 1e-300))) {
    out[0] = out[1] = out[2] = 1.0 / 3.0;
    return;
  }
  double v = (d11 * d20 - d01 * d21) / denom, w = (d00 * d21 - d01 * d20) / denom;
  double u = 1.0 - v - w;
  u = std::max(u, 0.0), v = std::max(v, 0.0), w = std::max(w, 0.0);
  const double s = u + v + w;
  out[0] = u / s, out[1] = v / s, out[2] = w / s;
}

}  // namespace

SurfaceCoverage::SurfaceCoverage(const HexMesh& mesh, const SurfaceModel& surface, const Point3& centre, double unit) {
  const auto& xyz = surface.coordinates();
  const auto& tris = surface.triangles();
  auto mapped = [&](const Point3& p) { return Point3{(p[0] - centre[0]) / unit, (p[1] - centre[1]) / unit, (p[2] - centre[2]) / unit}; };
  std::vector<char> taken(xyz.size() / 3, 0);
  for (int64_t v : tris)
    if (!taken[static_cast<size_t>(v)]) {
      taken[static_cast<size_t>(v)] = 1;
      samples_.push_back(mapped(vertex(xyz, v)));
    }
  for (size_t t = 0; t < tris.size(); t += 3) {
    Point3 c{0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) c[a] += xyz[3 * tris[t + k] + a] / 3.0;
    samples_.push_back(mapped(c));
  }
  const HexTopology& topo = mesh.topology();
  boundary_triangles_.reserve(topo.boundary_quads().size() * 6);
  for (QuadId q : topo.boundary_quads()) {
    const auto v = topo.quad_vertices(q);  // a cycle; orientation does not matter for distances
    const int64_t id[4] = {v[0].value(), v[1].value(), v[2].value(), v[3].value()};
    boundary_triangles_.insert(boundary_triangles_.end(), {id[0], id[1], id[2], id[0], id[2], id[3]});
  }
  ties_.resize(samples_.size());
}

void SurfaceCoverage::update(const std::vector<double>& x, const std::vector<double>& vertex_tolerance,
                             const std::vector<double>& vertex_weight, int threads) {
  const BoundingVolumeTree tree(triangle_boxes(x, boundary_triangles_));
  auto closest = [&](int64_t t, const Point3& q, Point3& c) {
    const int64_t* v = &boundary_triangles_[static_cast<size_t>(3 * t)];
    c = closest_point_on_triangle(q, vertex(x, v[0]), vertex(x, v[1]), vertex(x, v[2]));
    double d = 0;
    for (int a = 0; a < 3; ++a) d += (c[a] - q[a]) * (c[a] - q[a]);
    return d;
  };
  constexpr int64_t kChunk = 512;
  const int64_t n = static_cast<int64_t>(samples_.size());
  const int64_t chunks = (n + kChunk - 1) / kChunk;
  parallel_chunks(chunks, threads, Progress(), "surface coverage", [&](int64_t chunk) {
    for (int64_t s = chunk * kChunk; s < std::min(n, (chunk + 1) * kChunk); ++s) {
      Tie& tie = ties_[static_cast<size_t>(s)];
      // The last tie's triangle bounds the search (the boundary moved a little since): the
      // answer is the same, ties included (the smaller id wins either way).
      const auto hit = tree.closest(samples_[static_cast<size_t>(s)], closest, tie.triangle);
      if (hit.primitive < 0) {  // no boundary, or coordinates no box contains (NaN): no pull
        tie = Tie{};
        continue;
      }
      const int64_t* v = &boundary_triangles_[static_cast<size_t>(3 * hit.primitive)];
      tie.triangle = hit.primitive;
      tie.tolerance = tie.weight = 0;
      for (int k = 0; k < 3; ++k) {
        tie.v[k] = v[k];
        tie.tolerance += vertex_tolerance[static_cast<size_t>(v[k])] / 3.0;
        tie.weight += vertex_weight[static_cast<size_t>(v[k])] / 3.0;
      }
      barycentric(hit.point, vertex(x, v[0]), vertex(x, v[1]), vertex(x, v[2]), tie.b);
    }
  });
}

double SurfaceCoverage::gap(size_t s, const std::vector<double>& x, double out[3]) const {
  const Tie& tie = ties_[s];
  for (int a = 0; a < 3; ++a)
    out[a] = samples_[s][a] - (tie.b[0] * x[3 * tie.v[0] + a] + tie.b[1] * x[3 * tie.v[1] + a] + tie.b[2] * x[3 * tie.v[2] + a]);
  return std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
}

double SurfaceCoverage::evaluate(const std::vector<double>& x, std::vector<double>& g) const {
  double e = 0;
  for (size_t s = 0; s < ties_.size(); ++s) {
    const Tie& tie = ties_[s];
    if (!(tie.weight > 0)) continue;  // an untied sample
    double r[3];  // sample − tied point
    const double d = gap(s, x, r);
    if (!(d > tie.tolerance)) continue;
    const double excess = d - tie.tolerance;
    e += tie.weight * excess * excess;
    const double f = 2.0 * tie.weight * excess / d;
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) g[3 * tie.v[k] + a] -= f * tie.b[k] * r[a];
  }
  return e;
}

std::vector<double> SurfaceCoverage::pull(const std::vector<double>& x) const {
  std::vector<double> move(x.size(), 0.0), weight(x.size() / 3, 0.0);
  for (size_t s = 0; s < ties_.size(); ++s) {
    const Tie& tie = ties_[s];
    if (!(tie.weight > 0)) continue;  // an untied sample
    double r[3];
    const double d = gap(s, x, r);
    if (!(d > tie.tolerance)) continue;
    const double f = (d - tie.tolerance) / d;
    for (int k = 0; k < 3; ++k) {
      weight[static_cast<size_t>(tie.v[k])] += tie.b[k];
      for (int a = 0; a < 3; ++a) move[3 * tie.v[k] + a] += tie.b[k] * f * r[a];
    }
  }
  for (size_t v = 0; v < weight.size(); ++v)
    if (weight[v] > 0)
      for (int a = 0; a < 3; ++a) move[3 * v + a] /= weight[v];
  // The vertex nearest a sample left uncovered by more than twice the tolerance goes half way
  // to the farthest such sample: the largest gaps close first.
  std::vector<double> worst(weight.size(), 0.0);
  for (size_t s = 0; s < ties_.size(); ++s) {
    const Tie& tie = ties_[s];
    if (!(tie.weight > 0)) continue;  // an untied sample
    double r[3];
    const double d = gap(s, x, r);
    const int k = tie.b[0] >= tie.b[1] && tie.b[0] >= tie.b[2] ? 0 : (tie.b[1] >= tie.b[2] ? 1 : 2);
    const size_t v = static_cast<size_t>(tie.v[k]);
    if (!(d > 2 * tie.tolerance) || d <= worst[v]) continue;
    worst[v] = d;
    for (int a = 0; a < 3; ++a) move[3 * v + a] = kSnapShare * (samples_[s][a] - x[3 * v + a]);
  }
  return move;
}

}  // namespace hxs
