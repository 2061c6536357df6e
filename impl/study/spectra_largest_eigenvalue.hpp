// SPDX-License-Identifier: BSD-3-Clause
// The largest eigenvalue of a SymmetricEigenproblem by implicitly restarted Lanczos (Spectra:
// SymEigsSolver, or SymGEigsSolver in regular-inverse mode with a mass matrix). With a
// constraint the operator is P A P (P the constraint projection), whose extra eigenvalues on
// the constraint's range are 0 and so never the largest; started in P's range, Lanczos
// applies it as P A (one projection per product).
#pragma once

#include "study/symmetric_eigenproblem.hpp"

namespace hxs {

/// Throws Error(NotConverged) when Lanczos does not converge within the options,
/// Error(InvalidArgument) for a problem of fewer than 2 unknowns.
EigenEstimate spectra_largest_eigenvalue(const SymmetricEigenproblem& problem, const EigenSolverOptions& options);

}  // namespace hxs
