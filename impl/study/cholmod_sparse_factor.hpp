// SPDX-License-Identifier: BSD-3-Clause
// A sparse Cholesky factorisation of a symmetric positive definite matrix through SuiteSparse
// CHOLMOD (T. Davis et al., ACM TOMS 35(3), 2008), kept opaque so CHOLMOD's header stays in
// cholmod_sparse_factor.cpp.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace hxs {

class CholmodSparseFactor {
 public:
  /// Matrices up to this many rows use CHOLMOD's simplicial factorisation (no BLAS, so the
  /// same bits whatever BLAS or thread count the machine has), larger ones the supernodal one.
  static constexpr int64_t kSimplicialLimit = 20000;

  /// Factorises `matrix` (square, symmetric; only its lower triangle is read). Throws
  /// Error(NotConverged) if it is not numerically positive definite, Error(Unsupported) when
  /// built without CHOLMOD.
  explicit CholmodSparseFactor(const Eigen::SparseMatrix<double>& matrix);
  ~CholmodSparseFactor();
  CholmodSparseFactor(const CholmodSparseFactor&) = delete;
  CholmodSparseFactor& operator=(const CholmodSparseFactor&) = delete;

  int64_t size() const;
  /// x = matrix⁻¹ b. Each call is independent; one factor must not be used from two threads
  /// at once (CHOLMOD's workspace is per factor).
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hxs
