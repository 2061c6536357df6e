// SPDX-License-Identifier: BSD-3-Clause
#include "study/sparse_cholesky.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

using Matrix = Eigen::SparseMatrix<double>;

void check_square(const Matrix& matrix) {
  if (matrix.rows() != matrix.cols())
    throw Error(ErrorCode::InvalidArgument, "Cholesky factor of a " + std::to_string(matrix.rows()) + " x " +
                                                std::to_string(matrix.cols()) + " matrix");
}

}  // namespace

// What Eigen's SimplicialLLT does inside (AMD on the full symmetric pattern, then the upper
// triangle of P A Pᵀ), split so that the ordering can be kept and the factorisation repeated.
struct SparseCholesky::Impl {
  Eigen::SimplicialLLT<Matrix, Eigen::Upper, Eigen::NaturalOrdering<int>> llt;
  Ordering p;
  int64_t n = 0;
};

SparseCholesky::Ordering SparseCholesky::fill_reducing_ordering(const Matrix& matrix) {
  check_square(matrix);
  Matrix full;
  full = matrix.selfadjointView<Eigen::Lower>();
  Ordering inverse;
  Eigen::AMDOrdering<int>()(full, inverse);
  return inverse.inverse();
}

SparseCholesky::SparseCholesky(const Matrix& matrix) : SparseCholesky(matrix, fill_reducing_ordering(matrix)) {}

SparseCholesky::SparseCholesky(const Matrix& matrix, const Ordering& ordering) : impl_(std::make_unique<Impl>()) {
  check_square(matrix);
  if (ordering.size() != matrix.rows())
    throw Error(ErrorCode::InvalidArgument, "Cholesky ordering of " + std::to_string(ordering.size()) + " for " +
                                                std::to_string(matrix.rows()) + " rows");
  impl_->n = matrix.rows();
  impl_->p = ordering;
  Matrix permuted(matrix.rows(), matrix.rows());
  permuted.selfadjointView<Eigen::Upper>() = matrix.selfadjointView<Eigen::Lower>().twistedBy(ordering);
  impl_->llt.analyzePattern(permuted);
  factor(permuted);
}

void SparseCholesky::refactor(const Matrix& matrix) {
  if (matrix.rows() != impl_->n || matrix.cols() != impl_->n)
    throw Error(ErrorCode::InvalidArgument, "Cholesky refactor of a " + std::to_string(matrix.rows()) + " x " +
                                                std::to_string(matrix.cols()) + " matrix for " + std::to_string(impl_->n) +
                                                " rows");
  Matrix permuted(matrix.rows(), matrix.rows());
  permuted.selfadjointView<Eigen::Upper>() = matrix.selfadjointView<Eigen::Lower>().twistedBy(impl_->p);
  factor(permuted);
}

void SparseCholesky::factor(const Matrix& permuted) {
  impl_->llt.factorize(permuted);
  if (impl_->llt.info() != Eigen::Success)
    throw Error(ErrorCode::NotConverged, "sparse Cholesky: the " + std::to_string(permuted.rows()) +
                                             "-row matrix is not numerically positive definite");
}

SparseCholesky::~SparseCholesky() = default;

int64_t SparseCholesky::size() const { return impl_->n; }

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  if (b.size() != impl_->n)
    throw Error(ErrorCode::InvalidArgument, "sparse Cholesky solve with " + std::to_string(b.size()) + " values for " +
                                                std::to_string(impl_->n) + " rows");
  const Eigen::VectorXd y = impl_->llt.solve(Eigen::VectorXd(impl_->p * b));
  return impl_->p.inverse() * y;
}

}  // namespace hxs
