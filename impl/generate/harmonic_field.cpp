// SPDX-License-Identifier: BSD-3-Clause
#include "generate/harmonic_field.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <string>

#include "core/error.hpp"
#include "generate/cholmod_solve_spd.hpp"

namespace hxs {
namespace {

// Gradients of the 4 barycentric basis functions of tet t and its volume.
double basis_gradients(const TetMesh& m, int64_t t, Eigen::Matrix<double, 4, 3>& grads) {
  const int64_t* v = &m.tets[4 * t];
  Eigen::Vector3d p[4];
  for (int k = 0; k < 4; ++k) p[k] = Eigen::Map<const Eigen::Vector3d>(&m.coordinates[3 * v[k]]);
  Eigen::Matrix3d e;
  e.col(0) = p[1] - p[0], e.col(1) = p[2] - p[0], e.col(2) = p[3] - p[0];
  const double det = e.determinant();
  if (det == 0) {
    grads.setZero();
    return 0;
  }
  const Eigen::Matrix3d inv = e.inverse();  // rows: gradients of basis 1..3
  for (int k = 0; k < 3; ++k) grads.row(k + 1) = inv.row(k);
  grads.row(0) = -(inv.row(0) + inv.row(1) + inv.row(2));
  return std::abs(det) / 6.0;
}

}  // namespace

void tet_gradient(const TetMesh& mesh, const std::vector<double>& u, int64_t t, double out_gradient[3]) {
  Eigen::Matrix<double, 4, 3> g;
  basis_gradients(mesh, t, g);
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) r += u[mesh.tets[4 * t + k]] * g.row(k).transpose();
  for (int d = 0; d < 3; ++d) out_gradient[d] = r[d];
}

std::vector<double> harmonic_field(const TetMesh& mesh, const std::vector<int64_t>& zero_set,
                                   const std::vector<int64_t>& one_set) {
  const int64_t n = mesh.num_vertices();
  std::vector<double> u(static_cast<size_t>(n), 0.0);
  std::vector<int8_t> fixed(static_cast<size_t>(n), 0);
  for (int64_t v : zero_set) fixed[v] = 1, u[v] = 0;
  for (int64_t v : one_set) fixed[v] = 1, u[v] = 1;
  std::vector<int64_t> free_index(static_cast<size_t>(n), -1);
  int64_t nf = 0;
  for (int64_t v = 0; v < n; ++v)
    if (!fixed[v]) free_index[v] = nf++;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<size_t>(16 * mesh.num_tets()));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
  Eigen::Matrix<double, 4, 3> g;
  for (int64_t t = 0; t < mesh.num_tets(); ++t) {
    const double vol = basis_gradients(mesh, t, g);
    if (vol == 0) continue;
    const Eigen::Matrix4d k = vol * g * g.transpose();
    for (int a = 0; a < 4; ++a) {
      const int64_t va = mesh.tets[4 * t + a];
      if (fixed[va]) continue;
      for (int b = 0; b < 4; ++b) {
        const int64_t vb = mesh.tets[4 * t + b];
        if (fixed[vb]) rhs[free_index[va]] -= k(a, b) * u[vb];
        else triplets.emplace_back(free_index[va], free_index[vb], k(a, b));
      }
    }
  }
  Eigen::SparseMatrix<double> K(nf, nf);
  K.setFromTriplets(triplets.begin(), triplets.end());
  if (nf == 0) return u;
  const Eigen::VectorXd x = cholmod_solve_spd(K, rhs);
  for (int64_t v = 0; v < n; ++v)
    if (!fixed[v]) u[v] = x[free_index[v]];
  return u;
}

}  // namespace hxs
