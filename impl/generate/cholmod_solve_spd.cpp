// SPDX-License-Identifier: BSD-3-Clause
#include "generate/cholmod_solve_spd.hpp"

#include <Eigen/CholmodSupport>

#include "core/error.hpp"

namespace hxs {

Eigen::VectorXd cholmod_solve_spd(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b) {
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(K);
  if (solver.info() != Eigen::Success)
    throw Error(ErrorCode::NotConverged, "sparse Cholesky factorisation failed (matrix not positive definite)");
  Eigen::VectorXd x = solver.solve(b);
  if (solver.info() != Eigen::Success || !x.allFinite()) throw Error(ErrorCode::NotConverged, "sparse Cholesky solve failed");
  return x;
}

}  // namespace hxs
