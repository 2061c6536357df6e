// SPDX-License-Identifier: BSD-3-Clause
#include "study/sparse_cholesky.hpp"

#include <Eigen/SparseCholesky>
#include <string>

#include "core/error.hpp"

namespace hxs {

struct SparseCholesky::Impl {
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> llt;
  int64_t n = 0;
};

SparseCholesky::SparseCholesky(const Eigen::SparseMatrix<double>& matrix) : impl_(std::make_unique<Impl>()) {
  if (matrix.rows() != matrix.cols())
    throw Error(ErrorCode::InvalidArgument, "Cholesky factor of a " + std::to_string(matrix.rows()) + " x " +
                                                std::to_string(matrix.cols()) + " matrix");
  impl_->n = matrix.rows();
  impl_->llt.compute(matrix);
  if (impl_->llt.info() != Eigen::Success)
    throw Error(ErrorCode::NotConverged, "sparse Cholesky: the " + std::to_string(matrix.rows()) +
                                             "-row matrix is not numerically positive definite");
}

SparseCholesky::~SparseCholesky() = default;

int64_t SparseCholesky::size() const { return impl_->n; }

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  if (b.size() != impl_->n)
    throw Error(ErrorCode::InvalidArgument, "sparse Cholesky solve with " + std::to_string(b.size()) + " values for " +
                                                std::to_string(impl_->n) + " rows");
  return impl_->llt.solve(b);
}

}  // namespace hxs
