// SPDX-License-Identifier: BSD-3-Clause
// Solve K x = b for a sparse symmetric positive definite K by CHOLMOD's supernodal Cholesky
// (SuiteSparse, LGPL-2.1+) through Eigen's CholmodSupport. Three-dimensional Laplacians fill in
// too much for a simplicial factorisation: on a 26k-vertex tet mesh Eigen's SimplicialLDLT
// took 21 s here, the supernodal one about a second. Larger systems use an iterative solver
// (see kDirectLimit): on the 0.5 %-edge tet mesh of a sphere (650k tets, 120k unknowns)
// CHOLMOD took 80 s here and conjugate gradients 11 s, same field.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace hxs {

/// Systems larger than this are solved by conjugate gradients with an incomplete Cholesky
/// preconditioner (relative residual 1e-10, at most 5000 iterations) instead.
inline constexpr Eigen::Index kDirectLimit = 20000;

/// Throws Error(NotConverged) when K is not positive definite or the solve fails.
Eigen::VectorXd cholmod_solve_spd(const Eigen::SparseMatrix<double>& K, const Eigen::VectorXd& b);

}  // namespace hxs
