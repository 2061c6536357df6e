// SPDX-License-Identifier: BSD-3-Clause
#include "study/fem_eigen_model.hpp"

#include <algorithm>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/unit_scale.hpp"
#include "study/fem_pattern.hpp"
#include "study/hex_fem_operators.hpp"
#if HXS_HAVE_STUDY_SOLVERS
#include "study/lobpcg_smallest_eigenvalue.hpp"
#include "study/sparse_cholesky.hpp"
#include "study/spectra_largest_eigenvalue.hpp"
#endif

namespace hxs {

int sample_block_size(const Eigen::VectorXd& reference_ritz_values, int block_size) {
  // LOBPCG's first vector converges at a rate set by the gap between θ₀ and the first Ritz
  // value outside the block: a block of b suffices when θ_b is well above θ₀. Measured on
  // big_buddy.mesh (θ₂/θ₀ = 1.18 for elasticity and Stokes): b = 2 took 10–13 elasticity and
  // 18–20 Stokes iterations against 7–8 and 14–16 with b = 4, each of them cheaper, 2.5 s
  // instead of 3.4 s for the two; on the Cube's (near-)multiple eigenvalues (Poisson, Stokes:
  // θ₂ ≈ θ₀) b = 2 took 59 Stokes iterations instead of 20, so there the block stays.
  constexpr double kSeparated = 1.1;
  const Eigen::Index known = reference_ritz_values.size();
  for (int b = 2; b < block_size && b < known; ++b)
    if (reference_ritz_values[b] >= kSeparated * reference_ritz_values[0]) return b;
  return block_size;
}

#if HXS_HAVE_STUDY_SOLVERS
namespace {

double mean_diagonal(const FemMatrix& m) {
  return m.rows() > 0 ? m.diagonal().sum() / static_cast<double>(m.rows()) : 0.0;
}

// a + δI, in a copy of a's storage when its diagonal is in its pattern (FemPattern's always
// is): the values of the sparse sum a + δ·I, without forming it (which took 0.5 s of
// big_buddy.mesh's elasticity matrix, as long as its numeric factorisation).
FemMatrix plus_identity(const FemMatrix& a, double delta) {
  FemMatrix out = a;
  out.makeCompressed();
  const int* outer = out.outerIndexPtr();
  const int* inner = out.innerIndexPtr();
  double* values = out.valuePtr();
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    const int* end = inner + outer[j + 1];
    const int* diagonal = std::lower_bound(inner + outer[j], end, static_cast<int>(j));
    if (diagonal == end || *diagonal != j) {  // not in the pattern: the general sum
      FemMatrix identity(a.rows(), a.rows());
      identity.setIdentity();
      return a + delta * identity;
    }
    values[diagonal - inner] += delta;
  }
  return out;
}

void check_mesh(const HexMesh& mesh) {
  if (mesh.num_hexes() == 0) throw Error(ErrorCode::InvalidMesh, "FEM eigenvalues of a mesh without hexes");
  // The eigenvalues scale with a power of the length that depends on the mass option; far from
  // unit size the assembly over- or underflows, so such meshes are refused, not misjudged.
  if (unit_scale_exponent(mesh) != 0)
    throw Error(ErrorCode::Unsupported, "FEM eigenvalues need a mesh whose extent is within [2^-30, 2^64]; scale it");
  for (int64_t h = 0; h < mesh.num_hexes(); ++h)  // the topology's check, without building it
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j)
        if (mesh.hex_vertex(HexId(h), i) == mesh.hex_vertex(HexId(h), j))
          throw Error(ErrorCode::InvalidMesh, "hex " + std::to_string(h) + " uses vertex " +
                                                  std::to_string(mesh.hex_vertex(HexId(h), i).value()) + " twice");
}

}  // namespace

struct FemEigenModel::Impl {
  FemApplication app;
  FemEigenOptions options;
  int64_t num_vertices;
  FemPattern pattern;  // elasticity: A's (3 dofs per vertex); Poisson, Stokes: the scalar Laplacian's
  SparseCholesky::Ordering preconditioner_ordering, bbt_ordering;
  FemEigenvalues reference;
  Eigen::MatrixXd low_start;
  EigenSolverOptions sample_solver;  // options.solver with the samples' block size
  // Idle preconditioner factors, refactored in place by the next sample on any thread (at
  // most one per thread at a time): a factor's values depend only on the matrix, never on
  // which factor object held what before.
  mutable std::mutex pool_mutex;
  mutable std::vector<std::unique_ptr<SparseCholesky>> pool;

  std::unique_ptr<SparseCholesky> preconditioner_factor(const FemMatrix& shifted_matrix) const {
    std::unique_ptr<SparseCholesky> factor;
    {
      const std::lock_guard<std::mutex> lock(pool_mutex);
      if (!pool.empty()) factor = std::move(pool.back()), pool.pop_back();
    }
    if (!factor) return std::make_unique<SparseCholesky>(shifted_matrix, preconditioner_ordering);
    factor->refactor(shifted_matrix);
    return factor;
  }
  void give_back(std::unique_ptr<SparseCholesky> factor) const {
    const std::lock_guard<std::mutex> lock(pool_mutex);
    pool.push_back(std::move(factor));
  }

  Impl(const HexMesh& mesh, FemApplication a, const FemEigenOptions& o)
      : app(a), options(o), num_vertices(mesh.num_vertices()),
        pattern(mesh.hexes(), mesh.num_vertices(), a == FemApplication::Elasticity ? 3 : 1) {}

  // Elasticity: A; Poisson, Stokes: the scalar Laplacian (Stokes' A is L ⊗ I₃).
  FemMatrix assemble(const HexMesh& mesh) const {
    if (app == FemApplication::Elasticity)
      return pattern.assemble([&](int64_t h) { return elasticity_element(mesh, h, options.lame); });
    return pattern.assemble([&](int64_t h) { return laplacian_element(mesh, h); });
  }

  FemMatrix assemble_m(const HexMesh& mesh) const {
    if (options.mass != FemMass::Consistent) return FemMatrix();
    const FemMatrix m = assemble_mass(mesh);
    return app == FemApplication::Elasticity ? expand_components(m) : m;
  }

  // LOBPCG's preconditioner matrix A + δM (Stokes: L + δI, applied per component): the shift
  // keeps it positive definite on the null space and is small against the smallest
  // non-trivial eigenvalue, so the preconditioner is nearly (A − 0·M)⁻¹ on the rest.
  static FemMatrix shifted(const FemMatrix& scalar_or_a, const FemMatrix& m) {
    if (m.rows() == 0) return plus_identity(scalar_or_a, 1e-6 * mean_diagonal(scalar_or_a));
    return scalar_or_a + (1e-6 * mean_diagonal(scalar_or_a) / mean_diagonal(m)) * m;
  }

  // The eigenproblem of `mesh` whose assemble() is `k` and mass `m`, each factor in the
  // model's orderings, LOBPCG started from low_start (empty: cold); `low` gets its final block.
  FemEigenvalues solve(const HexMesh& mesh, const FemMatrix& k, const FemMatrix& m, const EigenSolverOptions& solver,
                       EigenEstimate* low) const {
    const FemMatrix a = app == FemApplication::Stokes ? expand_components(k) : FemMatrix();
    const FemMatrix& op = app == FemApplication::Stokes ? a : k;
    std::unique_ptr<SparseCholesky> held = preconditioner_factor(shifted(k, m));
    const SparseCholesky& factor = *held;
    const bool with_mass = m.rows() > 0;
    std::unique_ptr<SparseCholesky> mass_factor;
    if (with_mass) mass_factor = std::make_unique<SparseCholesky>(m);
    SymmetricEigenproblem problem;
    problem.size = op.rows();
    problem.apply_a = [&op](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y.noalias() = op * x; };
    if (with_mass) {
      problem.apply_m = [&m](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y.noalias() = m * x; };
      problem.solve_m = [&mass_factor](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = mass_factor->solve(x); };
    }
    // LOBPCG preconditions its whole block at once: one sweep of the factor per 8 columns.
    if (app == FemApplication::Stokes) {  // (L ⊗ I₃ + δI)⁻¹ through its scalar block
      problem.precondition_block = [&factor](const Eigen::MatrixXd& x, Eigen::MatrixXd& y) {
        // The three components of every column side by side: 3·cols right-hand sides of L.
        const Eigen::Index n = x.rows() / 3, k = x.cols();
        Eigen::MatrixXd parts(n, 3 * k);
        for (Eigen::Index j = 0; j < k; ++j)
          for (int c = 0; c < 3; ++c)
            parts.col(3 * j + c) = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<3>>(x.col(j).data() + c, n);
        const Eigen::MatrixXd solved = factor.solve_block(parts);
        y.resize(x.rows(), k);
        for (Eigen::Index j = 0; j < k; ++j)
          for (int c = 0; c < 3; ++c)
            Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<3>>(y.col(j).data() + c, n) = solved.col(3 * j + c);
      };
    } else {
      problem.precondition_block = [&factor](const Eigen::MatrixXd& x, Eigen::MatrixXd& y) { y = factor.solve_block(x); };
    }
    switch (app) {
      case FemApplication::Elasticity:
        problem.null_space = rigid_body_modes(mesh);
        break;
      case FemApplication::Poisson:
        problem.null_space = constant_modes(mesh.num_vertices(), 1);
        break;
      case FemApplication::Stokes:
        problem.null_space = constant_modes(mesh.num_vertices(), 3);
        break;
    }
    FemMatrix b;
    std::unique_ptr<SparseCholesky> bbt;
    if (app == FemApplication::Stokes) {
      b = assemble_divergence(mesh);
      bbt = std::make_unique<SparseCholesky>(FemMatrix(b * FemMatrix(b.transpose())), bbt_ordering);
      // Eq. 7.5: d* = (I − Bᵀ(BBᵀ)⁻¹B) d, the closest vector to d with B d* = 0.
      problem.constrain = [&b, &bbt](Eigen::VectorXd& x) {
        const Eigen::VectorXd lambda = bbt->solve(b * x);
        x.noalias() -= b.transpose() * lambda;
      };
      problem.constrain_block = [&b, &bbt](Eigen::MatrixXd& x) {
        const Eigen::MatrixXd lambda = bbt->solve_block(b * x);
        x.noalias() -= b.transpose() * lambda;
      };
    }
    FemEigenvalues result;
    result.unknowns = problem.size;
    problem.start = low_start;
    EigenEstimate lo = lobpcg_smallest_eigenvalue(problem, solver);
    // Lanczos starts cold: the largest eigenvector sits on the stiffest hex, which the
    // perturbation moves, so the reference's would be a poor and possibly deflating start.
    problem.start = Eigen::MatrixXd();
    const EigenEstimate hi = spectra_largest_eigenvalue(problem, solver);
    result.smallest = lo.value;
    result.smallest_iterations = lo.iterations;
    result.largest = hi.value;
    result.largest_iterations = hi.iterations;
    if (low) *low = std::move(lo);
    give_back(std::move(held));  // not after a throw: a failed factor stays unusable
    return result;
  }
};

FemEigenModel::FemEigenModel(const HexMesh& reference, FemApplication app, const FemEigenOptions& options) {
  fem_application_name(app);  // range check
  check_mesh(reference);
  if (app == FemApplication::Stokes && options.mass == FemMass::Consistent)
    throw Error(ErrorCode::Unsupported, "Stokes eigenvalues with a consistent mass matrix (only the identity)");
  if (app == FemApplication::Elasticity) check_lame(options.lame);
  impl_ = std::make_unique<Impl>(reference, app, options);
  const FemMatrix k = impl_->assemble(reference);
  const FemMatrix m = impl_->assemble_m(reference);
  impl_->preconditioner_ordering = SparseCholesky::fill_reducing_ordering(Impl::shifted(k, m));
  if (app == FemApplication::Stokes) {
    const FemMatrix b = assemble_divergence(reference);
    impl_->bbt_ordering = SparseCholesky::fill_reducing_ordering(FemMatrix(b * FemMatrix(b.transpose())));
  }
  EigenEstimate low;
  impl_->reference = impl_->solve(reference, k, m, options.solver, &low);
  impl_->sample_solver = options.solver;
  impl_->sample_solver.block_size = sample_block_size(low.values, options.solver.block_size);
  impl_->low_start = low.vectors.leftCols(std::min<Eigen::Index>(low.vectors.cols(), impl_->sample_solver.block_size));
}

FemEigenModel::~FemEigenModel() = default;

const FemEigenvalues& FemEigenModel::reference() const { return impl_->reference; }

FemEigenvalues FemEigenModel::eigenvalues(const HexMesh& sample) const {
  if (sample.num_vertices() != impl_->num_vertices || sample.hexes() != impl_->pattern.hexes())
    throw Error(ErrorCode::InvalidArgument, "FEM eigenvalues of a sample whose hexes are not the reference's");
  check_mesh(sample);
  return impl_->solve(sample, impl_->assemble(sample), impl_->assemble_m(sample), impl_->sample_solver, nullptr);
}

#else

struct FemEigenModel::Impl {};

FemEigenModel::FemEigenModel(const HexMesh&, FemApplication app, const FemEigenOptions&) {
  throw Error(ErrorCode::Unsupported, std::string("FEM eigenvalues (") + fem_application_name(app) +
                                          "): hexstruct was built without Spectra");
}
FemEigenModel::~FemEigenModel() = default;
const FemEigenvalues& FemEigenModel::reference() const { throw Error(ErrorCode::Unsupported, "no FEM eigenvalues"); }
FemEigenvalues FemEigenModel::eigenvalues(const HexMesh&) const {
  throw Error(ErrorCode::Unsupported, "no FEM eigenvalues");
}

#endif

}  // namespace hxs
