// SPDX-License-Identifier: BSD-3-Clause
// A symmetric (generalised) eigenproblem A x = λ M x given by its operators, restricted to an
// admissible subspace: the kernel of a constraint (applied as an orthogonal projection, Eq. 7.5)
// intersected with the M-orthogonal complement of a known null space of A. Solved by
// spectra_largest_eigenvalue() and lobpcg_smallest_eigenvalue().
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <functional>

namespace hxs {

using LinearMap = std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& y)>;
/// Y = F X column by column, for a block X of columns at once.
using BlockMap = std::function<void(const Eigen::MatrixXd& x, Eigen::MatrixXd& y)>;

struct SymmetricEigenproblem {
  int64_t size = 0;
  LinearMap apply_a;  ///< y = A x; A symmetric positive semidefinite
  LinearMap apply_m;  ///< y = M x, M symmetric positive definite; empty: M = I
  LinearMap solve_m;  ///< y = M⁻¹ x; needed with apply_m
  /// y ≈ (A + δM)⁻¹ x for a small δ > 0 (LOBPCG's preconditioner); the smallest needs it or
  /// precondition_block.
  LinearMap precondition;
  /// The same on every column of a block (LOBPCG's whole block of residuals at once, so that a
  /// sparse factor is streamed once per block, not once per column); preferred when set, and
  /// then `precondition` may be empty. It must give each column what `precondition` would.
  BlockMap precondition_block;
  /// x ← x projected onto the constraint kernel; empty: no constraint. Only with M = I.
  std::function<void(Eigen::VectorXd& x)> constrain;
  /// The same on every column of a block, used by LOBPCG when set (with `constrain`, which
  /// Lanczos uses); it must give each column what `constrain` would.
  std::function<void(Eigen::MatrixXd& x)> constrain_block;
  /// size × k: a basis of the null space of A inside the constraint kernel (need not be
  /// orthonormal); its eigenvalue 0 is trivial and excluded.
  Eigen::MatrixXd null_space;
  /// LOBPCG's size × k start vectors (a warm start, e.g. a nearby problem's eigenvectors), made
  /// admissible first. Empty, or fewer columns than the block: fixed pseudo-random ones. Lanczos
  /// ignores it.
  Eigen::MatrixXd start;
};

struct EigenSolverOptions {
  double tolerance = 1e-6;   ///< relative residual ‖A x − λ M x‖ / (λ ‖M x‖)
  int max_iterations = 500;  ///< LOBPCG iterations / Spectra restarts
  int block_size = 4;        ///< LOBPCG block (capped at size/4); >= 1
};

struct EigenEstimate {
  double value = 0;
  int iterations = 0;
  Eigen::MatrixXd vectors;  ///< LOBPCG: its final size × block Ritz vectors, the estimate's first
  Eigen::VectorXd values;   ///< LOBPCG: their Ritz values, ascending (values[0] == value)
};

}  // namespace hxs
