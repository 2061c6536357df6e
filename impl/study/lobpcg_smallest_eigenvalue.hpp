// SPDX-License-Identifier: BSD-3-Clause
// The smallest non-trivial eigenvalue of a SymmetricEigenproblem by the locally optimal block
// preconditioned conjugate gradient method, a block of a few vectors (A. Knyazev, SIAM J. Sci. Comput.
// 23(2), 2001) — the preconditioned Rayleigh-quotient minimisation of dissertation §7.2.2 —
// with every search direction projected onto the constraint kernel (Eq. 7.5) and made
// M-orthogonal to the null space, so the trivial eigenvalue 0 is never found. With the
// preconditioner (A + δM)⁻¹ of an unconstrained problem this is shift-and-invert in all but name
// and converges in a few iterations; for Stokes the projected (A + δI)⁻¹ preconditions the
// reduced operator of the dissertation's Schur complement without forming it.
#pragma once

#include "study/symmetric_eigenproblem.hpp"

namespace hxs {

/// Deterministic (the start vector comes from a fixed generator). Throws Error(NotConverged)
/// after options.max_iterations without reaching the tolerance, Error(InvalidArgument) when
/// the admissible subspace is empty or the problem lacks a preconditioner.
EigenEstimate lobpcg_smallest_eigenvalue(const SymmetricEigenproblem& problem, const EigenSolverOptions& options);

}  // namespace hxs
