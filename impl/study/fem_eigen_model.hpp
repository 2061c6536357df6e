// SPDX-License-Identifier: BSD-3-Clause
// The FEM eigenvalues of many meshes sharing one connectivity, as the study's samples do: what
// depends on the connectivity alone, or changes little between samples, is built once from a
// reference mesh (the unperturbed input) and reused for every sample:
//  - the sparsity pattern and element-to-value maps of A (FemPattern): no triplets per sample;
//  - the fill-reducing orderings of LOBPCG's preconditioner A + δM and of Stokes' BBᵀ, with
//    the supernodal symbolic analysis of the preconditioner (pooled factors are refactored in
//    place; on big_buddy.mesh AMD alone takes 0.7 s, the numeric elasticity factor 0.5 s);
//  - LOBPCG's start block: the reference's converged Ritz vectors (a warm start: 7–8
//    iterations instead of 12 for elasticity, 5 instead of 9 for Poisson, 14–16 instead of 30
//    for Stokes on big_buddy.mesh's samples), and the samples' block size from the
//    reference's Ritz values (sample_block_size: 2 instead of 4 on big_buddy.mesh, where
//    θ₂ ≥ 1.1 θ₀: 10–13 elasticity and 18–20 Stokes iterations, but each much cheaper).
// Each sample still factors its own A + δM and BBᵀ: the reference's A + δI as a fixed
// preconditioner was measured too, and took 54 LOBPCG iterations for elasticity instead of 8
// (the perturbation changes element stiffnesses several-fold), costing more than the factor.
// A sample's eigenvalues converge to the same relative residual as a cold solve and agree with
// it within that tolerance (tests/impl/study/fem_eigen_model_test.cpp). Every sample starts
// from the same reference, so results are the same bits whichever thread or rank solves it.
#pragma once
#include <memory>

#include "core/hex_mesh.hpp"
#include "study/fem_eigenvalues.hpp"

namespace hxs {

/// The LOBPCG block size for a model's samples, from its reference's final Ritz values
/// (ascending, θ₀ first) and the solver's block size: the smallest b in [2, block_size) with
/// θ_b ≥ 1.1 θ₀, else block_size. The samples are small perturbations of the reference, so a
/// gap there is a gap in theirs; a smaller block costs fewer solves per iteration.
int sample_block_size(const Eigen::VectorXd& reference_ritz_values, int block_size);

class FemEigenModel {
 public:
  /// Solves the reference cold (pseudo-random start, its own preconditioner): reference()
  /// is then exactly fem_eigenvalues(reference, app, options). Throws as fem_eigenvalues().
  FemEigenModel(const HexMesh& reference, FemApplication app, const FemEigenOptions& options = {});
  ~FemEigenModel();
  FemEigenModel(const FemEigenModel&) = delete;
  FemEigenModel& operator=(const FemEigenModel&) = delete;

  const FemEigenvalues& reference() const;

  /// The eigenvalues of `sample`, which must have the reference's hexes (Error(InvalidArgument)
  /// otherwise); throws as fem_eigenvalues(). Const: safe from many threads at once.
  FemEigenvalues eigenvalues(const HexMesh& sample) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hxs
