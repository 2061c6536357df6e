// SPDX-License-Identifier: BSD-3-Clause
#include "study/spectra_largest_eigenvalue.hpp"

#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsSolver.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

// Spectra's operator concept: y = A x (or P A P x) on raw arrays. Lanczos starts in the
// constraint kernel (start_vector()) and every vector it applies the operator to is a
// combination of that start and of earlier results, all projected, so P A P x = P A x there:
// one projection per product, not two (on big_buddy.mesh's Stokes problem each is a BBᵀ solve).
class AOperator {
 public:
  using Scalar = double;
  explicit AOperator(const SymmetricEigenproblem& p) : p_(p), x_(p.size), y_(p.size) {}
  Eigen::Index rows() const { return p_.size; }
  Eigen::Index cols() const { return p_.size; }
  void perform_op(const double* in, double* out) const {
    x_ = Eigen::Map<const Eigen::VectorXd>(in, p_.size);
    p_.apply_a(x_, y_);
    if (p_.constrain) p_.constrain(y_);
    Eigen::Map<Eigen::VectorXd>(out, p_.size) = y_;
  }

 private:
  const SymmetricEigenproblem& p_;
  mutable Eigen::VectorXd x_, y_;
};

// The mass matrix in Spectra's regular-inverse mode: y = M x and y = M⁻¹ x.
class MOperator {
 public:
  using Scalar = double;
  explicit MOperator(const SymmetricEigenproblem& p) : p_(p), x_(p.size), y_(p.size) {}
  Eigen::Index rows() const { return p_.size; }
  Eigen::Index cols() const { return p_.size; }
  void perform_op(const double* in, double* out) const { apply(p_.apply_m, in, out); }
  void solve(const double* in, double* out) const { apply(p_.solve_m, in, out); }

 private:
  void apply(const LinearMap& f, const double* in, double* out) const {
    x_ = Eigen::Map<const Eigen::VectorXd>(in, p_.size);
    f(x_, y_);
    Eigen::Map<Eigen::VectorXd>(out, p_.size) = y_;
  }
  const SymmetricEigenproblem& p_;
  mutable Eigen::VectorXd x_, y_;
};

// Fixed pseudo-random values (64-bit LCG) in (-0.5, 0.5), projected onto the constraint kernel.
Eigen::VectorXd start_vector(const SymmetricEigenproblem& p) {
  Eigen::VectorXd v(p.size);
  uint64_t state = 0x2545F4914F6CDD1Dull;
  for (Eigen::Index i = 0; i < p.size; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    v[i] = static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0) - 0.5;
  }
  if (p.constrain) p.constrain(v);
  return v;
}

template <class Solver>
EigenEstimate run(Solver& solver, const Eigen::VectorXd& start, const EigenSolverOptions& options) {
  solver.init(start.data());
  const Eigen::Index restarts = solver.compute(Spectra::SortRule::LargestAlge, options.max_iterations, options.tolerance);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw Error(ErrorCode::NotConverged, "Lanczos (Spectra) found no largest eigenvalue in " +
                                             std::to_string(options.max_iterations) + " restarts");
  return {solver.eigenvalues()[0], static_cast<int>(restarts), Eigen::MatrixXd(), Eigen::VectorXd()};
}

}  // namespace

EigenEstimate spectra_largest_eigenvalue(const SymmetricEigenproblem& problem, const EigenSolverOptions& options) {
  if (problem.size < 2)
    throw Error(ErrorCode::InvalidArgument, "eigenproblem of " + std::to_string(problem.size) + " unknowns (at least 2)");
  const Eigen::Index ncv = std::min<Eigen::Index>(problem.size, 24);
  try {
    AOperator a(problem);
    const Eigen::VectorXd start = start_vector(problem);
    if (!(start.norm() > 0.0)) throw Error(ErrorCode::InvalidArgument, "Lanczos: the constraint kernel is empty");
    if (!problem.apply_m) {
      Spectra::SymEigsSolver<AOperator> solver(a, 1, ncv);
      return run(solver, start, options);
    }
    MOperator m(problem);
    Spectra::SymGEigsSolver<AOperator, MOperator, Spectra::GEigsMode::RegularInverse> solver(a, m, 1, ncv);
    return run(solver, start, options);
  } catch (const std::invalid_argument& e) {
    throw Error(ErrorCode::InvalidArgument, std::string("Spectra: ") + e.what());
  } catch (const std::logic_error& e) {
    throw Error(ErrorCode::Internal, std::string("Spectra: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const Error*>(&e)) throw;
    throw Error(ErrorCode::NotConverged, std::string("Spectra: ") + e.what());
  }
}

}  // namespace hxs
