// SPDX-License-Identifier: BSD-3-Clause
// The extreme non-trivial eigenvalues of the three FEM systems of dissertation §7.2.2 on one
// mesh: linear elasticity (null space: the 6 rigid-body motions), Poisson (the constants) and
// Stokes (the component-wise velocity Laplacian on the kernel of the Q0 divergence B, reached
// by the projection I − Bᵀ(BBᵀ)⁻¹B of Eq. 7.5 with BBᵀ factorised by a sparse Cholesky; null space: the
// constant velocities). The dissertation's eigenproblem is the plain Rayleigh quotient
// xᵀAx / xᵀx (mass = Identity); with mass = Consistent it is A x = λ M x, whose eigenvalues
// approximate the continuous operator's (used to check the discretisation).
#pragma once
#include <cstdint>
#include <string>

#include "core/hex_mesh.hpp"
#include "study/hex_fem_operators.hpp"
#include "study/symmetric_eigenproblem.hpp"

namespace hxs {

/// The numeric values are the C ABI's HXS_FEM_* ids and are pinned.
enum class FemApplication : int { Elasticity = 0, Poisson = 1, Stokes = 2 };
inline constexpr int kNumFemApplications = 3;

/// "elasticity", "poisson", "stokes".
const char* fem_application_name(FemApplication app);

enum class FemMass : int { Identity = 0, Consistent = 1 };

struct FemEigenOptions {
  LameParameters lame;                 ///< elasticity only
  FemMass mass = FemMass::Identity;    ///< Consistent is not offered for Stokes (Unsupported)
  EigenSolverOptions solver;
};

struct FemEigenvalues {
  double smallest = 0;  ///< smallest non-trivial (Min.E.)
  double largest = 0;   ///< largest (Max.E.)
  int64_t unknowns = 0;
  int smallest_iterations = 0;
  int largest_iterations = 0;
};

/// Throws Error(InvalidMesh) for an inverted or degenerate hex, Error(NotConverged) when a
/// solver does not converge, Error(Unsupported) when built without Spectra.
FemEigenvalues fem_eigenvalues(const HexMesh& mesh, FemApplication app, const FemEigenOptions& options = {});

}  // namespace hxs
