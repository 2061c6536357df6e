// SPDX-License-Identifier: BSD-3-Clause
#include "study/cholmod_sparse_factor.hpp"

#include <Eigen/CholmodSupport>
#include <string>

#include "core/error.hpp"

namespace hxs {

struct CholmodSparseFactor::Impl {
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  int64_t n = 0;
};

CholmodSparseFactor::CholmodSparseFactor(const Eigen::SparseMatrix<double>& matrix) : impl_(std::make_unique<Impl>()) {
  if (matrix.rows() != matrix.cols())
    throw Error(ErrorCode::InvalidArgument, "Cholesky factor of a " + std::to_string(matrix.rows()) + " x " +
                                                std::to_string(matrix.cols()) + " matrix");
  impl_->n = matrix.rows();
  // Simplicial (no BLAS) up to kSimplicialLimit rows, so small systems factor bit for bit alike
  // whatever BLAS the machine has; supernodal above, where BLAS-3 pays (reproducible with a
  // BLAS whose results do not depend on its thread count, as Debian's reference BLAS).
  impl_->llt.setMode(matrix.rows() <= kSimplicialLimit ? Eigen::CholmodSimplicialLLt : Eigen::CholmodSupernodalLLt);
  impl_->llt.compute(matrix);
  if (impl_->llt.info() != Eigen::Success)
    throw Error(ErrorCode::NotConverged, "CHOLMOD: the " + std::to_string(matrix.rows()) +
                                             "-row matrix is not numerically positive definite");
}

CholmodSparseFactor::~CholmodSparseFactor() = default;

int64_t CholmodSparseFactor::size() const { return impl_->n; }

Eigen::VectorXd CholmodSparseFactor::solve(const Eigen::VectorXd& b) const {
  if (b.size() != impl_->n)
    throw Error(ErrorCode::InvalidArgument, "CHOLMOD solve with " + std::to_string(b.size()) + " values for " +
                                                std::to_string(impl_->n) + " rows");
  Eigen::VectorXd x = impl_->llt.solve(b);
  if (impl_->llt.info() != Eigen::Success) throw Error(ErrorCode::NotConverged, "CHOLMOD solve failed");
  return x;
}

}  // namespace hxs
