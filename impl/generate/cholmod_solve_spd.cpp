// SPDX-License-Identifier: BSD-3-Clause
#include "generate/cholmod_solve_spd.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>

#include <string>

#include "core/error.hpp"

namespace hxs {

Eigen::VectorXd cholmod_solve_spd(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b) {
  if (K.rows() > kDirectLimit) {
    // A 3D factor grows like n^(4/3) in memory: beyond the limit, preconditioned conjugate
    // gradients (bounded iterations) instead.
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double>> cg;
    cg.setTolerance(1e-10);
    cg.setMaxIterations(5000);
    cg.compute(K);
    if (cg.info() != Eigen::Success) throw Error(ErrorCode::NotConverged, "incomplete Cholesky preconditioner failed");
    Eigen::VectorXd x = cg.solve(b);
    if (cg.info() != Eigen::Success || !x.allFinite())
      throw Error(ErrorCode::NotConverged, "conjugate gradients did not converge in 5000 iterations (residual " +
                                               std::to_string(cg.error()) + ")");
    return x;
  }
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(K);
  if (solver.info() != Eigen::Success)
    throw Error(ErrorCode::NotConverged, "sparse Cholesky factorisation failed (matrix not positive definite)");
  Eigen::VectorXd x = solver.solve(b);
  if (solver.info() != Eigen::Success || !x.allFinite()) throw Error(ErrorCode::NotConverged, "sparse Cholesky solve failed");
  return x;
}

}  // namespace hxs
