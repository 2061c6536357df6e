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
  // (which lies inside the kernel, so the second step keeps the first). Column by column.
  void admit(Eigen::MatrixXd& x) const {
    constrain(x);
    for (int pass = 0; pass < 2; ++pass)
      if (basis_.cols() > 0) x -= basis_ * (m_basis_.transpose() * x);
  }
  void constrain(Eigen::MatrixXd& x) const {
    if (p_.constrain_block) {
      p_.constrain_block(x);
    } else if (p_.constrain) {
      for (Eigen::Index j = 0; j < x.cols(); ++j) {
        Eigen::VectorXd v = x.col(j);
        p_.constrain(v);
        x.col(j) = v;
      }
    }
  }
  Eigen::MatrixXd precondition(const Eigen::MatrixXd& r) const {
    Eigen::MatrixXd z(r.rows(), r.cols());
    if (p_.precondition_block) {
      p_.precondition_block(r, z);
      return z;
    }
    Eigen::VectorXd zj(r.rows());
    for (Eigen::Index j = 0; j < r.cols(); ++j) {
      p_.precondition(r.col(j), zj);
      z.col(j) = zj;
    }
    return z;
  }

 private:
  const SymmetricEigenproblem& p_;
  Eigen::MatrixXd basis_, m_basis_;  // N̂ and M N̂, N̂ᵀ M N̂ = I
};

// Rayleigh-Ritz on the columns of S (with A S and M S), made robust against a nearly
// dependent S as in SVQB (Stathopoulos and Wu, SIAM J. Sci. Comput. 23(6), 2002): columns
// scaled to unit M-norm, then only the directions of S's M-Gram matrix above 1e-10 of its
// largest eigenvalue kept. Returns the coefficients (S.cols() × b) of the b smallest Ritz
// vectors and their values; false when fewer than b directions remain.
bool rayleigh_ritz(const Eigen::MatrixXd& s, const Eigen::MatrixXd& as, const Eigen::MatrixXd& ms, Eigen::Index b,
                   Eigen::VectorXd& theta, Eigen::MatrixXd& coefficients) {
  Eigen::MatrixXd ga = s.transpose() * as, gm = s.transpose() * ms;
  ga = 0.5 * (ga + ga.transpose());
  gm = 0.5 * (gm + gm.transpose());
  Eigen::VectorXd scale(s.cols());
  for (Eigen::Index i = 0; i < s.cols(); ++i) scale[i] = gm(i, i) > 0.0 ? 1.0 / std::sqrt(gm(i, i)) : 0.0;
  ga = scale.asDiagonal() * ga * scale.asDiagonal();
  gm = scale.asDiagonal() * gm * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> gram(gm);
  if (gram.info() != Eigen::Success) return false;
  const double top = gram.eigenvalues().maxCoeff();
  Eigen::Index kept = 0;
  for (Eigen::Index i = 0; i < gm.rows(); ++i) kept += gram.eigenvalues()[i] > 1e-10 * top;
  if (kept < b) return false;
  Eigen::MatrixXd c(gm.rows(), kept);  // S·diag(scale)·c is M-orthonormal
  for (Eigen::Index i = gm.rows() - kept, j = 0; i < gm.rows(); ++i, ++j)
    c.col(j) = gram.eigenvectors().col(i) / std::sqrt(gram.eigenvalues()[i]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(c.transpose() * ga * c);
  if (ritz.info() != Eigen::Success) return false;
  theta = ritz.eigenvalues().head(b);
  coefficients = scale.asDiagonal() * c * ritz.eigenvectors().leftCols(b);
  return true;
}

}  // namespace

EigenEstimate lobpcg_smallest_eigenvalue(const SymmetricEigenproblem& problem, const EigenSolverOptions& options) {
  const Eigen::Index n = problem.size;
  if (n < 1 || !problem.apply_a || (!problem.precondition && !problem.precondition_block))
    throw Error(ErrorCode::InvalidArgument, "LOBPCG needs a problem of at least one unknown with A and a preconditioner");
  if (problem.apply_m && problem.constrain)
    throw Error(ErrorCode::Unsupported, "LOBPCG: a constraint projection with a mass matrix");
  const Solver solver(problem);
  // A block of a few vectors: the smallest eigenvalue is often (nearly) multiple — 3 on a
  // cube — and one vector would then converge at the rate of the tiny gap.
  const Eigen::Index b = std::max<Eigen::Index>(1, std::min<Eigen::Index>(options.block_size, n / 4));

  // Start: the given vectors, then fixed pseudo-random ones (64-bit LCG), made admissible.
  if (problem.start.cols() > 0 && problem.start.rows() != n)
    throw Error(ErrorCode::InvalidArgument, "LOBPCG start vectors of " + std::to_string(problem.start.rows()) +
                                                " rows for " + std::to_string(n) + " unknowns");
  Eigen::MatrixXd x(n, b);
  uint64_t state = 0x9E3779B97F4A7C15ull;
  for (Eigen::Index j = 0; j < b; ++j) {
    Eigen::VectorXd v(n);
    if (j < problem.start.cols()) {
      v = problem.start.col(j);
    } else {
      for (Eigen::Index i = 0; i < n; ++i) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        v[i] = static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0) - 0.5;
      }
    }
    x.col(j) = v;
  }
  solver.admit(x);
  auto apply_all = [&](const Eigen::MatrixXd& v, bool mass) {
    Eigen::MatrixXd out(n, v.cols());
    for (Eigen::Index j = 0; j < v.cols(); ++j) out.col(j) = mass ? solver.apply_m(v.col(j)) : solver.apply_a(v.col(j));
    return out;
  };
  Eigen::MatrixXd ax = apply_all(x, false), mx = apply_all(x, true), p, ap, mp;
  Eigen::VectorXd theta;
  Eigen::MatrixXd coefficients;
  if (!rayleigh_ritz(x, ax, mx, b, theta, coefficients))
    throw Error(ErrorCode::InvalidArgument, "the admissible subspace of the eigenproblem is too small (" +
                                                std::to_string(n) + " unknowns)");
  x = x * coefficients, ax = ax * coefficients, mx = mx * coefficients;
  double residual = 0;
  for (int it = 1; it <= options.max_iterations; ++it) {
    Eigen::MatrixXd r = ax - mx * theta.asDiagonal();
    solver.constrain(r);
    residual = r.col(0).norm() / std::max(1e-300, std::abs(theta[0]) * mx.col(0).norm());
    if (residual <= options.tolerance) return {theta[0], it, x, theta};
    Eigen::MatrixXd w = solver.precondition(r);
    solver.admit(w);
    const Eigen::MatrixXd aw = apply_all(w, false), mw = apply_all(w, true);
    const Eigen::Index cols = p.cols() == b ? 3 * b : 2 * b;
    Eigen::MatrixXd s(n, cols), as(n, cols), ms(n, cols);
    s << x, w, (cols == 3 * b ? p : Eigen::MatrixXd(n, 0));
    as << ax, aw, (cols == 3 * b ? ap : Eigen::MatrixXd(n, 0));
    ms << mx, mw, (cols == 3 * b ? mp : Eigen::MatrixXd(n, 0));
    if (!rayleigh_ritz(s, as, ms, b, theta, coefficients)) {
      if (residual <= 1e3 * options.tolerance) return {theta[0], it, x, theta};  // as good as this precision allows
      break;
    }
    const Eigen::MatrixXd tail = coefficients.bottomRows(cols - b);
    p = s.rightCols(cols - b) * tail, ap = as.rightCols(cols - b) * tail, mp = ms.rightCols(cols - b) * tail;
    x = s * coefficients, ax = as * coefficients, mx = ms * coefficients;
    if (it % 16 == 0) {  // against round-off drift: re-admit x and recompute its products
      solver.admit(x);
      ax = apply_all(x, false), mx = apply_all(x, true);
      if (!rayleigh_ritz(x, ax, mx, b, theta, coefficients)) break;
      x = x * coefficients, ax = ax * coefficients, mx = mx * coefficients;
      p.resize(0, 0);
    }
  }
  throw Error(ErrorCode::NotConverged, "LOBPCG: smallest eigenvalue not converged in " +
                                           std::to_string(options.max_iterations) + " iterations (relative residual " +
                                           std::to_string(residual) + ")");
}

}  // namespace hxs
