// SPDX-License-Identifier: BSD-3-Clause
#include "study/hex_fem_operators.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "study/fem_pattern.hpp"

namespace hxs {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// One Gauss point of one hex: shape values, physical gradients (8 × 3) and weight · det J.
struct GaussPoint {
  std::array<double, 8> n;
  Eigen::Matrix<double, 8, 3> grad;
  double weight;
  std::array<double, 3> x;
};

// Gauss-Legendre abscissae and weights on [-1, 1].
void gauss_rule(int points, std::array<double, 3>& xi, std::array<double, 3>& w) {
  if (points == 2) {
    xi = {-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0), 0.0};
    w = {1.0, 1.0, 0.0};
  } else if (points == 3) {
    xi = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    w = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  } else {
    throw Error(ErrorCode::InvalidArgument, "Gauss rule with " + std::to_string(points) + " points per direction (2 or 3)");
  }
}

// Calls visit(gp) for each of the points³ Gauss points of hex h.
template <class Visit>
void for_each_gauss_point(const HexMesh& mesh, int64_t h, int points, Visit&& visit) {
  std::array<double, 3> xi, w;
  gauss_rule(points, xi, w);
  Eigen::Matrix<double, 8, 3> corner;
  for (int a = 0; a < 8; ++a) {
    const auto p = mesh.point(mesh.hex_vertex(HexId(h), a));
    corner.row(a) << p[0], p[1], p[2];
  }
  GaussPoint gp;
  for (int i = 0; i < points; ++i)
    for (int j = 0; j < points; ++j)
      for (int k = 0; k < points; ++k) {
        const double q[3] = {xi[i], xi[j], xi[k]};
        Eigen::Matrix<double, 8, 3> dref;
        for (int a = 0; a < 8; ++a) {
          double s[3], f[3];
          for (int d = 0; d < 3; ++d) {
            s[d] = 2.0 * hex_ref::kCornerUvw[a][d] - 1.0;
            f[d] = 0.5 * (1.0 + s[d] * q[d]);
          }
          gp.n[a] = f[0] * f[1] * f[2];
          dref(a, 0) = 0.5 * s[0] * f[1] * f[2];
          dref(a, 1) = 0.5 * s[1] * f[0] * f[2];
          dref(a, 2) = 0.5 * s[2] * f[0] * f[1];
        }
        const Eigen::Matrix3d jac = corner.transpose() * dref;  // ∂x_i/∂ξ_j
        const double det = jac.determinant();
        if (!(det > 0.0))
          throw Error(ErrorCode::InvalidMesh, "hex " + std::to_string(h) +
                                                  " has a non-positive Jacobian determinant at a Gauss point (" +
                                                  std::to_string(det) + "): inverted or degenerate");
        gp.grad = dref * jac.inverse();
        gp.weight = det * w[i] * w[j] * w[k];
        const Eigen::RowVector3d x = Eigen::Map<const Eigen::Matrix<double, 1, 8>>(gp.n.data()) * corner;
        gp.x = {x[0], x[1], x[2]};
        visit(gp);
      }
}

FemMatrix from_triplets(int64_t rows, int64_t cols, const Triplets& t) {
  FemMatrix m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

}  // namespace

Eigen::Matrix<double, 8, 8> laplacian_element(const HexMesh& mesh, int64_t h) {
  Eigen::Matrix<double, 8, 8> ke = Eigen::Matrix<double, 8, 8>::Zero();
  for_each_gauss_point(mesh, h, 2, [&](const GaussPoint& gp) { ke.noalias() += gp.weight * gp.grad * gp.grad.transpose(); });
  return ke;
}

Eigen::Matrix<double, 8, 8> mass_element(const HexMesh& mesh, int64_t h) {
  Eigen::Matrix<double, 8, 8> me = Eigen::Matrix<double, 8, 8>::Zero();
  for_each_gauss_point(mesh, h, 2, [&](const GaussPoint& gp) {
    const Eigen::Map<const Eigen::Matrix<double, 8, 1>> n(gp.n.data());
    me.noalias() += gp.weight * n * n.transpose();
  });
  return me;
}

void check_lame(const LameParameters& lame) {
  if (!(lame.mu > 0.0) || !(lame.lambda >= 0.0) || !std::isfinite(lame.mu) || !std::isfinite(lame.lambda))
    throw Error(ErrorCode::InvalidArgument, "Lamé parameters need mu > 0 and lambda >= 0 (finite), got lambda " +
                                                std::to_string(lame.lambda) + ", mu " + std::to_string(lame.mu));
}

Eigen::Matrix<double, 24, 24> elasticity_element(const HexMesh& mesh, int64_t h, const LameParameters& lame) {
  Eigen::Matrix<double, 24, 24> ke = Eigen::Matrix<double, 24, 24>::Zero();
  for_each_gauss_point(mesh, h, 2, [&](const GaussPoint& gp) {
    const Eigen::Matrix<double, 8, 8> dot = gp.grad * gp.grad.transpose();
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            ke(3 * a + i, 3 * b + j) += gp.weight * (lame.mu * ((i == j ? dot(a, b) : 0.0) + gp.grad(a, j) * gp.grad(b, i)) +
                                                     lame.lambda * gp.grad(a, i) * gp.grad(b, j));
  });
  return ke;
}

FemMatrix assemble_laplacian(const HexMesh& mesh) {
  return FemPattern(mesh.hexes(), mesh.num_vertices(), 1).assemble([&](int64_t h) { return laplacian_element(mesh, h); });
}

FemMatrix assemble_mass(const HexMesh& mesh) {
  return FemPattern(mesh.hexes(), mesh.num_vertices(), 1).assemble([&](int64_t h) { return mass_element(mesh, h); });
}

FemMatrix assemble_elasticity(const HexMesh& mesh, const LameParameters& lame) {
  check_lame(lame);
  return FemPattern(mesh.hexes(), mesh.num_vertices(), 3).assemble([&](int64_t h) { return elasticity_element(mesh, h, lame); });
}

FemMatrix assemble_divergence(const HexMesh& mesh) {
  Triplets t;
  t.reserve(static_cast<size_t>(mesh.num_hexes()) * 24);
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    Eigen::Matrix<double, 8, 3> be = Eigen::Matrix<double, 8, 3>::Zero();
    for_each_gauss_point(mesh, h, 2, [&](const GaussPoint& gp) { be += gp.weight * gp.grad; });
    for (int a = 0; a < 8; ++a)
      for (int c = 0; c < 3; ++c) t.emplace_back(h, 3 * mesh.hex_vertex(HexId(h), a).value() + c, be(a, c));
  }
  return from_triplets(mesh.num_hexes(), 3 * mesh.num_vertices(), t);
}

FemMatrix expand_components(const FemMatrix& scalar) {
  Triplets t;
  t.reserve(static_cast<size_t>(scalar.nonZeros()) * 3);
  for (int k = 0; k < scalar.outerSize(); ++k)
    for (FemMatrix::InnerIterator it(scalar, k); it; ++it)
      for (int c = 0; c < 3; ++c) t.emplace_back(3 * it.row() + c, 3 * it.col() + c, it.value());
  return from_triplets(3 * scalar.rows(), 3 * scalar.cols(), t);
}

Eigen::MatrixXd rigid_body_modes(const HexMesh& mesh) {
  const int64_t n = mesh.num_vertices();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int64_t v = 0; v < n; ++v) {
    const auto p = mesh.point(VertexId(v));
    centroid += Eigen::Vector3d(p[0], p[1], p[2]);
  }
  if (n > 0) centroid /= static_cast<double>(n);
  Eigen::MatrixXd modes = Eigen::MatrixXd::Zero(3 * n, 6);
  for (int64_t v = 0; v < n; ++v) {
    const auto p = mesh.point(VertexId(v));
    const Eigen::Vector3d r = Eigen::Vector3d(p[0], p[1], p[2]) - centroid;
    for (int c = 0; c < 3; ++c) modes(3 * v + c, c) = 1.0;
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(axis).cross(r);
      for (int c = 0; c < 3; ++c) modes(3 * v + c, 3 + axis) = u[c];
    }
  }
  return modes;
}

Eigen::MatrixXd constant_modes(int64_t num_vertices, int components) {
  Eigen::MatrixXd modes = Eigen::MatrixXd::Zero(components * num_vertices, components);
  for (int64_t v = 0; v < num_vertices; ++v)
    for (int c = 0; c < components; ++c) modes(components * v + c, c) = 1.0;
  return modes;
}

Eigen::VectorXd assemble_load(const HexMesh& mesh, const std::function<double(double, double, double)>& f,
                              int quadrature_points) {
  Eigen::VectorXd load = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int64_t h = 0; h < mesh.num_hexes(); ++h)
    for_each_gauss_point(mesh, h, quadrature_points, [&](const GaussPoint& gp) {
      const double fx = f(gp.x[0], gp.x[1], gp.x[2]);
      for (int a = 0; a < 8; ++a) load[mesh.hex_vertex(HexId(h), a).value()] += gp.weight * fx * gp.n[a];
    });
  return load;
}

double l2_error(const HexMesh& mesh, const Eigen::VectorXd& values, int components,
                const std::function<void(double, double, double, double*)>& exact) {
  if (components < 1 || components > 3 || values.size() != components * mesh.num_vertices())
    throw Error(ErrorCode::InvalidArgument, "l2_error: " + std::to_string(values.size()) + " values for " +
                                                std::to_string(mesh.num_vertices()) + " vertices of " +
                                                std::to_string(components) + " components");
  double sum = 0;
  for (int64_t h = 0; h < mesh.num_hexes(); ++h)
    for_each_gauss_point(mesh, h, 3, [&](const GaussPoint& gp) {
      double want[3] = {0, 0, 0};
      exact(gp.x[0], gp.x[1], gp.x[2], want);
      for (int c = 0; c < components; ++c) {
        double got = 0;
        for (int a = 0; a < 8; ++a) got += gp.n[a] * values[components * mesh.hex_vertex(HexId(h), a).value() + c];
        sum += gp.weight * (got - want[c]) * (got - want[c]);
      }
    });
  return std::sqrt(sum);
}

}  // namespace hxs
