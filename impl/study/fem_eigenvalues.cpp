// SPDX-License-Identifier: BSD-3-Clause
#include "study/fem_eigenvalues.hpp"

#include <memory>
#include <string>

#include "core/error.hpp"
#include "core/unit_scale.hpp"
#if HXS_HAVE_STUDY_SOLVERS
#include "study/sparse_cholesky.hpp"
#include "study/lobpcg_smallest_eigenvalue.hpp"
#include "study/spectra_largest_eigenvalue.hpp"
#endif

namespace hxs {

const char* fem_application_name(FemApplication app) {
  switch (app) {
    case FemApplication::Elasticity:
      return "elasticity";
    case FemApplication::Poisson:
      return "poisson";
    case FemApplication::Stokes:
      return "stokes";
  }
  throw Error(ErrorCode::OutOfRange, "unknown FEM application " + std::to_string(static_cast<int>(app)));
}

#if HXS_HAVE_STUDY_SOLVERS
namespace {

double mean_diagonal(const FemMatrix& m) {
  return m.rows() > 0 ? m.diagonal().sum() / static_cast<double>(m.rows()) : 0.0;
}

}  // namespace

FemEigenvalues fem_eigenvalues(const HexMesh& mesh, FemApplication app, const FemEigenOptions& options) {
  fem_application_name(app);  // range check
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
  if (app == FemApplication::Stokes && options.mass == FemMass::Consistent)
    throw Error(ErrorCode::Unsupported, "Stokes eigenvalues with a consistent mass matrix (only the identity)");
  FemMatrix a, m;
  Eigen::MatrixXd null_space;
  switch (app) {
    case FemApplication::Elasticity:
      a = assemble_elasticity(mesh, options.lame);
      null_space = rigid_body_modes(mesh);
      if (options.mass == FemMass::Consistent) m = expand_components(assemble_mass(mesh));
      break;
    case FemApplication::Poisson:
      a = assemble_laplacian(mesh);
      null_space = constant_modes(mesh.num_vertices(), 1);
      if (options.mass == FemMass::Consistent) m = assemble_mass(mesh);
      break;
    case FemApplication::Stokes:
      a = expand_components(assemble_laplacian(mesh));  // scalar block assembled again below
      null_space = constant_modes(mesh.num_vertices(), 3);
      break;
  }
  const bool with_mass = m.rows() > 0;
  FemMatrix identity(a.rows(), a.rows());
  identity.setIdentity();
  // The shift keeps A + δM positive definite on the null space; small against the smallest
  // non-trivial eigenvalue, so the preconditioner is nearly (A − 0·M)⁻¹ on the rest.
  const double delta = 1e-6 * mean_diagonal(a) / (with_mass ? mean_diagonal(m) : 1.0);
  // Stokes: A ⊗ I₃ is factorised through its scalar block, one solve per component.
  const FemMatrix scalar = app == FemApplication::Stokes ? assemble_laplacian(mesh) : FemMatrix();
  FemMatrix scalar_identity(scalar.rows(), scalar.rows());
  scalar_identity.setIdentity();
  const SparseCholesky shifted(app == FemApplication::Stokes ? FemMatrix(scalar + delta * scalar_identity)
                                                                  : FemMatrix(a + delta * (with_mass ? m : identity)));
  std::unique_ptr<SparseCholesky> mass_factor;
  if (with_mass) mass_factor = std::make_unique<SparseCholesky>(m);

  SymmetricEigenproblem problem;
  problem.size = a.rows();
  problem.apply_a = [&a](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y.noalias() = a * x; };
  if (with_mass) {
    problem.apply_m = [&m](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y.noalias() = m * x; };
    problem.solve_m = [&mass_factor](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = mass_factor->solve(x); };
  }
  if (app == FemApplication::Stokes) {
    problem.precondition = [&shifted](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
      y.resize(x.size());
      const Eigen::Index n = x.size() / 3;
      for (int c = 0; c < 3; ++c) {
        const Eigen::VectorXd part = shifted.solve(Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<3>>(x.data() + c, n));
        Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<3>>(y.data() + c, n) = part;
      }
    };
  } else {
    problem.precondition = [&shifted](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = shifted.solve(x); };
  }
  problem.null_space = null_space;

  FemMatrix b;
  std::unique_ptr<SparseCholesky> bbt;
  if (app == FemApplication::Stokes) {
    b = assemble_divergence(mesh);
    const FemMatrix gram = b * FemMatrix(b.transpose());
    bbt = std::make_unique<SparseCholesky>(gram);
    // Eq. 7.5: d* = (I − Bᵀ(BBᵀ)⁻¹B) d, the closest vector to d with B d* = 0.
    problem.constrain = [&b, &bbt](Eigen::VectorXd& x) {
      const Eigen::VectorXd lambda = bbt->solve(b * x);
      x.noalias() -= b.transpose() * lambda;
    };
  }
  FemEigenvalues result;
  result.unknowns = problem.size;
  const EigenEstimate low = lobpcg_smallest_eigenvalue(problem, options.solver);
  const EigenEstimate high = spectra_largest_eigenvalue(problem, options.solver);
  result.smallest = low.value;
  result.smallest_iterations = low.iterations;
  result.largest = high.value;
  result.largest_iterations = high.iterations;
  return result;
}

#else

FemEigenvalues fem_eigenvalues(const HexMesh&, FemApplication app, const FemEigenOptions&) {
  throw Error(ErrorCode::Unsupported, std::string("FEM eigenvalues (") + fem_application_name(app) +
                                          "): hexstruct was built without Spectra");
}

#endif

}  // namespace hxs
