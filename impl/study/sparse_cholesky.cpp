// SPDX-License-Identifier: BSD-3-Clause
#include "study/sparse_cholesky.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cassert>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

using Matrix = Eigen::SparseMatrix<double>;
using Block = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// L Lᵀ w = w in place for the K columns of the row-major block w (row i at w + i·stride), L the
// factor in compressed columns with each column's diagonal first. Column by column the
// operations and their order are those of a single right-hand side, so the bits do not depend
// on K or on the other columns.
template <int K>
void sweep(const Matrix& l, double* w, Eigen::Index stride) {
  const int* outer = l.outerIndexPtr();
  const int* inner = l.innerIndexPtr();
  const double* value = l.valuePtr();
  const Eigen::Index n = l.cols();
  for (Eigen::Index j = 0; j < n; ++j) {  // L y = b
    double* wj = w + j * stride;
    const double d = value[outer[j]];
    for (int c = 0; c < K; ++c) wj[c] /= d;
    for (int q = outer[j] + 1; q < outer[j + 1]; ++q) {
      double* wi = w + static_cast<Eigen::Index>(inner[q]) * stride;
      const double lij = value[q];
      for (int c = 0; c < K; ++c) wi[c] -= lij * wj[c];
    }
  }
  for (Eigen::Index j = n; j-- > 0;) {  // Lᵀ x = y
    double* wj = w + j * stride;
    double s[K];
    for (int c = 0; c < K; ++c) s[c] = wj[c];
    for (int q = outer[j] + 1; q < outer[j + 1]; ++q) {
      const double* wi = w + static_cast<Eigen::Index>(inner[q]) * stride;
      const double lij = value[q];
      for (int c = 0; c < K; ++c) s[c] -= lij * wi[c];
    }
    const double d = value[outer[j]];
    for (int c = 0; c < K; ++c) wj[c] = s[c] / d;
  }
}

template <int K>
void sweep_columns(const Matrix& l, Block& w, Eigen::Index first) {
  sweep<K>(l, w.data() + first, w.cols());
}

void sweep_any(const Matrix& l, Block& w, Eigen::Index first, Eigen::Index count) {
  switch (count) {
    case 1: return sweep_columns<1>(l, w, first);
    case 2: return sweep_columns<2>(l, w, first);
    case 3: return sweep_columns<3>(l, w, first);
    case 4: return sweep_columns<4>(l, w, first);
    case 5: return sweep_columns<5>(l, w, first);
    case 6: return sweep_columns<6>(l, w, first);
    case 7: return sweep_columns<7>(l, w, first);
    default: return sweep_columns<8>(l, w, first);
  }
}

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
  // solve()'s sweeps read each column's diagonal first, as Eigen's simplicial factor stores it.
  const Matrix& l = impl_->llt.matrixL().nestedExpression();
  for (Eigen::Index j = 0; j < l.cols(); ++j)
    assert(l.outerIndexPtr()[j] < l.outerIndexPtr()[j + 1] && l.innerIndexPtr()[l.outerIndexPtr()[j]] == j);
}

SparseCholesky::~SparseCholesky() = default;

int64_t SparseCholesky::size() const { return impl_->n; }

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  const Eigen::MatrixXd x = solve_block(Eigen::MatrixXd(b));
  return x.col(0);
}

Eigen::MatrixXd SparseCholesky::solve_block(const Eigen::MatrixXd& b) const {
  if (b.rows() != impl_->n)
    throw Error(ErrorCode::InvalidArgument, "sparse Cholesky solve with " + std::to_string(b.rows()) + " values for " +
                                                std::to_string(impl_->n) + " rows");
  const Matrix& l = impl_->llt.matrixL().nestedExpression();
  const int* order = impl_->p.indices().data();  // row i of b is row order[i] of the permuted system
  Block w(b.rows(), b.cols());
  for (Eigen::Index i = 0; i < b.rows(); ++i) w.row(order[i]) = b.row(i);
  for (Eigen::Index first = 0; first < b.cols(); first += 8) sweep_any(l, w, first, std::min<Eigen::Index>(8, b.cols() - first));
  Eigen::MatrixXd x(b.rows(), b.cols());
  for (Eigen::Index i = 0; i < b.rows(); ++i) x.row(i) = w.row(order[i]);
  return x;
}

}  // namespace hxs
