// SPDX-License-Identifier: BSD-3-Clause
#include "param/fit_boundary_to_surface.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "optimize/surface_coverage.hpp"

namespace hxs {
namespace {

double distance(const std::vector<double>& x, int64_t a, int64_t b) {
  double d = 0;
  for (int k = 0; k < 3; ++k) d += (x[3 * a + k] - x[3 * b + k]) * (x[3 * a + k] - x[3 * b + k]);
  return std::sqrt(d);
}

// The interior displacement that is harmonic (uniform graph Laplacian over the mesh edges) with
// the boundary displacement given: a smooth interior that follows its boundary.
void extend_displacement(const HexMesh& mesh, const std::vector<double>& before, std::vector<double>& x) {
  const HexTopology& t = mesh.topology();
  const int64_t nv = mesh.num_vertices();
  std::vector<int64_t> index(static_cast<size_t>(nv), -1);
  int64_t ni = 0;
  for (int64_t v = 0; v < nv; ++v)
    if (!t.is_boundary_vertex(VertexId(v)) && t.vertex_valence(VertexId(v)) > 0) index[static_cast<size_t>(v)] = ni++;
  if (ni == 0) return;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(7 * ni));
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, 3);
  for (int64_t e = 0; e < t.num_edges(); ++e) {
    const auto ends = t.edge_vertices(EdgeId(e));
    const int64_t a = ends[0].value(), b = ends[1].value();
    for (int side = 0; side < 2; ++side) {
      const int64_t p = side ? b : a, q = side ? a : b;
      const int64_t ip = index[static_cast<size_t>(p)];
      if (ip < 0) continue;
      entries.emplace_back(ip, ip, 1.0);
      const int64_t iq = index[static_cast<size_t>(q)];
      if (iq >= 0) entries.emplace_back(ip, iq, -1.0);
      else
        for (int k = 0; k < 3; ++k) rhs(ip, k) += x[3 * q + k] - before[3 * q + k];
    }
  }
  Eigen::SparseMatrix<double> laplacian(ni, ni);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setMaxIterations(4000);
  cg.setTolerance(1e-8);
  cg.compute(laplacian);
  const Eigen::MatrixXd d = cg.solve(rhs);
  for (int64_t v = 0; v < nv; ++v) {
    const int64_t i = index[static_cast<size_t>(v)];
    if (i >= 0)
      for (int k = 0; k < 3; ++k) x[3 * v + k] = before[3 * v + k] + d(i, k);
  }
}

}  // namespace

std::vector<double> fit_boundary_to_surface(const HexMesh& mesh, const BoundaryConstraints& c, const SurfaceModel& model,
                                            const SurfaceFitOptions& options) {
  const int64_t nv = mesh.num_vertices();
  if (static_cast<int64_t>(c.roles.size()) != nv || c.curves.size() != c.roles.size())
    throw Error(ErrorCode::InvalidArgument, "the constraints need one role and curve per vertex");
  if (options.iterations < 0 || !(options.smoothing >= 0 && options.smoothing <= 1) || !(options.tolerance >= 0))
    throw Error(ErrorCode::InvalidArgument, "surface fit: iterations ≥ 0, smoothing in [0, 1], tolerance ≥ 0");
  const HexTopology& t = mesh.topology();
  const std::vector<double> before = mesh.coordinates();
  std::vector<double> x = before;

  // Boundary neighbours along which each vertex relaxes: any for a surface vertex, those on its
  // own curve (or curve ends) for a curve vertex.
  std::vector<std::vector<int64_t>> neighbours(static_cast<size_t>(nv));
  std::vector<double> size(static_cast<size_t>(nv), 0.0), count(static_cast<size_t>(nv), 0.0);
  for (EdgeId e : t.boundary_edges()) {
    const auto ends = t.edge_vertices(e);
    const int64_t a = ends[0].value(), b = ends[1].value();
    const double l = distance(x, a, b);
    size[a] += l, size[b] += l, count[a] += 1, count[b] += 1;
    auto follows = [&](int64_t v, int64_t u) {
      if (c.roles[v] == SurfaceRole::Surface) return true;
      if (c.roles[v] != SurfaceRole::Curve) return false;
      return c.roles[u] == SurfaceRole::Corner || (c.roles[u] == SurfaceRole::Curve && c.curves[u] == c.curves[v]);
    };
    if (follows(a, b)) neighbours[a].push_back(b);
    if (follows(b, a)) neighbours[b].push_back(a);
  }
  std::vector<double> tolerance(static_cast<size_t>(nv), 0.0), weight(static_cast<size_t>(nv), 1.0);
  std::vector<int64_t> moving;
  for (int64_t v = 0; v < nv; ++v) {
    if (count[v] > 0) tolerance[v] = options.tolerance * size[v] / count[v];
    if ((c.roles[v] == SurfaceRole::Surface || c.roles[v] == SurfaceRole::Curve) && count[v] > 0) moving.push_back(v);
  }
  if (moving.empty()) return x;

  SurfaceCoverage coverage(mesh, model, Point3{0, 0, 0}, 1.0);
  // Projections scan the triangles near a vertex's last position (exact within a quarter of
  // its local size, the fit's steps are shorter).
  std::vector<SurfaceModel::NearbyTriangles> nearby(moving.size());
  const double settled = 1e-5 * model.diagonal();
  std::vector<double> next = x;
  // The largest move rarely settles: a few vertices keep trading places between a gap's pull
  // and their neighbours' mean. Once it has not fallen by 1 % for `plateau_iterations`, the
  // fit has done what it can.
  double best_largest = std::numeric_limits<double>::infinity();
  int since_best = 0;
  for (int it = 0; it < options.iterations; ++it) {
    coverage.update(x, tolerance, weight, options.threads);
    const std::vector<double> pull = coverage.pull(x);
    double largest = 0;
    for (size_t k = 0; k < moving.size(); ++k) {
      const int64_t v = moving[k];
      Point3 p{x[3 * v] + pull[3 * v], x[3 * v + 1] + pull[3 * v + 1], x[3 * v + 2] + pull[3 * v + 2]};
      const auto& nb = neighbours[static_cast<size_t>(v)];
      if (!nb.empty()) {
        Point3 mean{0, 0, 0};
        for (int64_t u : nb)
          for (int a = 0; a < 3; ++a) mean[a] += x[3 * u + a] / static_cast<double>(nb.size());
        for (int a = 0; a < 3; ++a) p[a] = (1 - options.smoothing) * p[a] + options.smoothing * mean[a];
      }
      p = c.roles[v] == SurfaceRole::Curve && c.curves[v] >= 0 ? model.project_to_curve(c.curves[v], p)
                                                             : model.project_to_surface(p, nearby[k], 0.25 * size[v] / count[v]);
      for (int a = 0; a < 3; ++a) {
        largest = std::max(largest, std::abs(p[a] - x[3 * v + a]));
        next[3 * v + a] = p[a];
      }
    }
    x.swap(next);
    next = x;
    if (largest < settled) break;
    if (largest < 0.99 * best_largest) best_largest = largest, since_best = 0;
    else if (options.plateau_iterations > 0 && ++since_best >= options.plateau_iterations) break;
  }
  extend_displacement(mesh, before, x);
  return x;
}

}  // namespace hxs
