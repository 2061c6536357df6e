// SPDX-License-Identifier: BSD-3-Clause
// A sparse Cholesky factorisation of a symmetric positive definite matrix: supernodal and
// multifrontal, on Eigen's dense kernels (MPL-2.0), with an AMD fill-reducing ordering
// (Eigen's). It replaced Eigen's simplicial LLᵀ, which had replaced SuiteSparse CHOLMOD (whose
// Supernodal module is GPL-2+, so that libhexstruct links no copyleft code). Measured on the
// 56,853-row elasticity matrix of big_buddy.mesh (load 5–6 on 2 cores): 0.46–0.52 s per
// numeric factorisation against 1.5–2.1 s for Eigen's simplicial LLᵀ (and 4.9 s for CHOLMOD
// supernodal with Debian's reference BLAS), one solve 0.032 s against 0.046 s, four at once
// 0.063 s. METIS's nested dissection (Apache-2.0) was tried on the same matrix: 11 % more
// fill and 24 % more flops than AMD, so AMD stays. No BLAS and no threads: the bits depend on
// the inputs only.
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
  /// on big_buddy.mesh's elasticity matrix it costs more than a numeric factorisation.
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

  /// Factors `matrix` anew in this factor's memory: it must have the pattern (the same index
  /// arrays once compressed) of the matrix this factor was built from, whose symbolic
  /// analysis is kept (Error(InvalidArgument) otherwise). Fresh factors of big_buddy.mesh's
  /// elasticity matrix spent 15 % of a sample's time page-faulting their memory in. Throws as
  /// the constructor; after a throw the factor is unusable.
  void refactor(const Eigen::SparseMatrix<double>& matrix);

  int64_t size() const;
  /// x = matrix⁻¹ b. Const and free of workspace, so one factor may serve many threads at once.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// X = matrix⁻¹ B for every column of B at once: the supernodal sweeps stream the factor once
  /// per block instead of once per column (the solves are memory-bound: 4 columns of
  /// big_buddy.mesh's elasticity cost 2 single solves). Each column agrees with solve() of it
  /// alone to round-off (the dense products differ with the block's width).
  Eigen::MatrixXd solve_block(const Eigen::MatrixXd& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hxs
