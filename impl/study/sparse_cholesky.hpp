// SPDX-License-Identifier: BSD-3-Clause
// A sparse Cholesky factorisation of a symmetric positive definite matrix: Eigen's simplicial
// LLᵀ with an AMD fill-reducing ordering (MPL-2.0). It replaced SuiteSparse CHOLMOD, whose
// Supernodal module is GPL-2+, so that libhexstruct links no copyleft code; measured on the
// 56,853-row elasticity matrix of big_buddy.mesh it factors as fast as CHOLMOD's supernodal
// LLᵀ with Debian's reference BLAS (4.1 s vs 4.9 s) and solves as fast (0.07 s), and on the
// 15,232-row BBᵀ of Stokes as fast as CHOLMOD's simplicial one (0.11 s vs 0.12 s). It uses no
// BLAS, so its bits do not depend on the machine's BLAS or thread count.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace hxs {

class SparseCholesky {
 public:
  /// A symmetric permutation P; the factor is that of P A Pᵀ.
  using Ordering = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

  /// AMD's fill-reducing ordering of `matrix`'s pattern (square; lower triangle read). It
  /// depends on the pattern only, so matrices sharing one (the study's samples) compute it once:
  /// it is a quarter of the cost of factoring big_buddy.mesh's elasticity matrix.
  static Ordering fill_reducing_ordering(const Eigen::SparseMatrix<double>& matrix);

  /// Factorises `matrix` (square, symmetric; only its lower triangle is read) in its own
  /// fill_reducing_ordering(). Throws Error(InvalidArgument) for a non-square matrix,
  /// Error(NotConverged) if it is not numerically positive definite.
  explicit SparseCholesky(const Eigen::SparseMatrix<double>& matrix);
  /// The same in a given ordering of matrix's size (the same factor as above when it is
  /// fill_reducing_ordering(matrix)).
  SparseCholesky(const Eigen::SparseMatrix<double>& matrix, const Ordering& ordering);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Factors `matrix` anew in this factor's memory: it must have the pattern of the matrix this
  /// factor was built from (the symbolic analysis is kept). Fresh factors of big_buddy.mesh's
  /// elasticity matrix spent 15 % of a sample's time page-faulting their memory in. Throws as
  /// the constructor; after a throw the factor is unusable.
  void refactor(const Eigen::SparseMatrix<double>& matrix);

  int64_t size() const;
  /// x = matrix⁻¹ b. Const and free of workspace, so one factor may serve many threads at once.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// X = matrix⁻¹ B for every column of B at once: the triangular sweeps stream the factor once
  /// per 8 columns instead of once per column (the solves are memory-bound: 4 columns of
  /// big_buddy.mesh's elasticity cost about as much as 1.5 single solves). Each column's result
  /// has the same bits as solve() of that column alone, whatever the other columns.
  Eigen::MatrixXd solve_block(const Eigen::MatrixXd& b) const;

 private:
  void factor(const Eigen::SparseMatrix<double>& permuted);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hxs
