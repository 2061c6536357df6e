// SPDX-License-Identifier: BSD-3-Clause
#include "study/lobpcg_smallest_eigenvalue.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

class Solver {
 public:
  explicit Solver(const SymmetricEigenproblem& p) : p_(p) {
    // M-orthonormal null-space basis (modified Gram-Schmidt; dependent columns dropped).
    const Eigen::MatrixXd& n = p.null_space;
    for (Eigen::Index k = 0; k < n.cols(); ++k) {
      Eigen::VectorXd v = n.col(k);
      for (int pass = 0; pass < 2; ++pass)
        for (Eigen::Index j = 0; j < basis_.cols(); ++j) v -= basis_.col(j) * m_basis_.col(j).dot(v);
      Eigen::VectorXd mv = apply_m(v);
      const double norm = std::sqrt(std::max(0.0, v.dot(mv)));
      if (!(norm > 1e-12 * std::sqrt(std::max(1e-300, n.col(k).dot(apply_m(n.col(k))))))) continue;
      basis_.conservativeResize(n.rows(), basis_.cols() + 1);
      m_basis_.conservativeResize(n.rows(), m_basis_.cols() + 1);
      basis_.col(basis_.cols() - 1) = v / norm;
      m_basis_.col(m_basis_.cols() - 1) = mv / norm;
    }
  }

  Eigen::VectorXd apply_m(const Eigen::VectorXd& x) const {
    if (!p_.apply_m) return x;
    Eigen::VectorXd y(x.size());
    p_.apply_m(x, y);
    return y;
  }
  Eigen::VectorXd apply_a(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y(x.size());
    p_.apply_a(x, y);
    return y;
  }
  // Onto the admissible subspace: the constraint kernel, then M-orthogonal to the null space
  // (which lies inside the kernel, so the second step keeps the first).
  void admit(Eigen::VectorXd& x) const {
    if (p_.constrain) p_.constrain(x);
    for (int pass = 0; pass < 2; ++pass)
      if (basis_.cols() > 0) x -= basis_ * (m_basis_.transpose() * x);
  }

 private:
  const SymmetricEigenproblem& p_;
  Eigen::MatrixXd basis_, m_basis_;  // N̂ and M N̂, N̂ᵀ M N̂ = I
};

// Rayleigh-Ritz on the columns of S (with A S and M S): the smallest Ritz pair, after
// scaling the columns to unit M-norm. False when S's M-Gram matrix is numerically singular.
bool rayleigh_ritz(const Eigen::MatrixXd& s, const Eigen::MatrixXd& as, const Eigen::MatrixXd& ms, double& theta,
                   Eigen::VectorXd& y) {
  Eigen::MatrixXd ga = s.transpose() * as, gm = s.transpose() * ms;
  ga = 0.5 * (ga + ga.transpose());
  gm = 0.5 * (gm + gm.transpose());
  Eigen::VectorXd scale(s.cols());
  for (Eigen::Index i = 0; i < s.cols(); ++i) {
    if (!(gm(i, i) > 0.0)) return false;
    scale[i] = 1.0 / std::sqrt(gm(i, i));
  }
  ga = scale.asDiagonal() * ga * scale.asDiagonal();
  gm = scale.asDiagonal() * gm * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gram(gm);
  if (gram.info() != Eigen::Success || !(gram.eigenvalues().minCoeff() > 1e-10 * gram.eigenvalues().maxCoeff()))
    return false;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(ga, gm);
  if (ritz.info() != Eigen::Success) return false;
  theta = ritz.eigenvalues()[0];
  y = scale.asDiagonal() * ritz.eigenvectors().col(0);
  return true;
}

}  // namespace

EigenEstimate lobpcg_smallest_eigenvalue(const SymmetricEigenproblem& problem, const EigenSolverOptions& options) {
  const Eigen::Index n = problem.size;
  if (n < 1 || !problem.apply_a || !problem.precondition)
    throw Error(ErrorCode::InvalidArgument, "LOBPCG needs a problem of at least one unknown with A and a preconditioner");
  if (problem.apply_m && problem.constrain)
    throw Error(ErrorCode::Unsupported, "LOBPCG: a constraint projection with a mass matrix");
  const Solver solver(problem);

  // Start: a fixed pseudo-random vector (64-bit LCG), made admissible and M-normalised.
  Eigen::VectorXd x(n);
  uint64_t state = 0x9E3779B97F4A7C15ull;
  for (Eigen::Index i = 0; i < n; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    x[i] = static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0) - 0.5;
  }
  solver.admit(x);
  Eigen::VectorXd mx = solver.apply_m(x);
  const double x_norm = std::sqrt(std::max(0.0, x.dot(mx)));
  if (!(x_norm > 0.0))
    throw Error(ErrorCode::InvalidArgument, "the admissible subspace of the eigenproblem is empty (" +
                                                std::to_string(n) + " unknowns)");
  x /= x_norm;
  mx /= x_norm;
  Eigen::VectorXd ax = solver.apply_a(x), p, ap, mp;
  double theta = x.dot(ax);
  double residual = 0;
  for (int it = 1; it <= options.max_iterations; ++it) {
    Eigen::VectorXd r = ax - theta * mx;
    if (problem.constrain) problem.constrain(r);
    residual = r.norm() / std::max(1e-300, std::abs(theta) * mx.norm());
    if (residual <= options.tolerance) return {theta, it};
    Eigen::VectorXd w(n);
    problem.precondition(r, w);
    solver.admit(w);
    const Eigen::VectorXd aw = solver.apply_a(w), mw = solver.apply_m(w);
    const bool with_p = p.size() == n;
    Eigen::Index cols = with_p ? 3 : 2;
    Eigen::MatrixXd s(n, cols), as(n, cols), ms(n, cols);
    s.col(0) = x, s.col(1) = w, as.col(0) = ax, as.col(1) = aw, ms.col(0) = mx, ms.col(1) = mw;
    if (with_p) s.col(2) = p, as.col(2) = ap, ms.col(2) = mp;
    Eigen::VectorXd y;
    double next = theta;
    bool ok = rayleigh_ritz(s, as, ms, next, y);
    if (!ok && with_p) {  // p has become dependent: restart without it
      cols = 2;
      ok = rayleigh_ritz(s.leftCols(2), as.leftCols(2), ms.leftCols(2), next, y);
    }
    if (!ok) {  // w is numerically inside span{x}: x is as good as this precision allows
      if (residual <= 1e3 * options.tolerance) return {theta, it};
      break;
    }
    p = s.middleCols(1, cols - 1) * y.tail(cols - 1);
    ap = as.middleCols(1, cols - 1) * y.tail(cols - 1);
    mp = ms.middleCols(1, cols - 1) * y.tail(cols - 1);
    x = s.leftCols(cols) * y;
    // Refresh x and its products from scratch: keeps x admissible against round-off drift.
    solver.admit(x);
    mx = solver.apply_m(x);
    const double norm = std::sqrt(std::max(0.0, x.dot(mx)));
    x /= norm, mx /= norm;
    ax = solver.apply_a(x);
    theta = x.dot(ax);
  }
  throw Error(ErrorCode::NotConverged, "LOBPCG: smallest eigenvalue not converged in " +
                                           std::to_string(options.max_iterations) + " iterations (relative residual " +
                                           std::to_string(residual) + ")");
}

}  // namespace hxs
