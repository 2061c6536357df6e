// SPDX-License-Identifier: BSD-3-Clause
// FEM correctness: second-order L2 convergence of Q1 Poisson and elasticity on refined cubes
// against closed-form solutions, the cube's Neumann Laplacian spectrum against the analytic
// one (exact discrete tensor-product values, and π² in the limit), and the iterative extreme
// eigenvalues of all three applications against dense eigen-decompositions.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "study/fem_eigenvalues.hpp"
#include "study/hex_fem_operators.hpp"

namespace hxs {
namespace {

const double kPi = 3.14159265358979323846;

#if HXS_HAVE_STUDY_SOLVERS
#define HXS_REQUIRE_SOLVERS()
#else
#define HXS_REQUIRE_SOLVERS() GTEST_SKIP() << "built without Spectra"
#endif

// The unit cube as an n³ grid, optionally with jittered interior vertices.
HexMesh unit_cube_grid(int n, double jitter = 0.0) {
  const HexMesh g = fixtures::grid(n, n, n, jitter, 7);
  std::vector<double> xyz = g.coordinates();
  for (double& c : xyz) c /= n;
  return HexMesh(std::move(xyz), g.hexes());
}

std::vector<bool> boundary_dofs(const HexMesh& mesh, int components) {
  std::vector<bool> fixed(static_cast<size_t>(components * mesh.num_vertices()), false);
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    const auto p = mesh.point(VertexId(v));
    bool on = false;
    for (double c : p) on = on || std::abs(c) < 1e-12 || std::abs(c - 1.0) < 1e-12;
    for (int c = 0; c < components; ++c) fixed[static_cast<size_t>(components * v + c)] = on;
  }
  return fixed;
}

// Solves K u = f with u = 0 on the fixed dofs.
Eigen::VectorXd solve_dirichlet(const FemMatrix& k, const Eigen::VectorXd& f, const std::vector<bool>& fixed) {
  std::vector<int64_t> free_index(fixed.size(), -1);
  int64_t nfree = 0;
  for (size_t i = 0; i < fixed.size(); ++i)
    if (!fixed[i]) free_index[i] = nfree++;
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < k.outerSize(); ++c)
    for (FemMatrix::InnerIterator it(k, c); it; ++it)
      if (free_index[it.row()] >= 0 && free_index[it.col()] >= 0)
        t.emplace_back(free_index[it.row()], free_index[it.col()], it.value());
  FemMatrix kf(nfree, nfree);
  kf.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd ff(nfree);
  for (size_t i = 0; i < fixed.size(); ++i)
    if (free_index[i] >= 0) ff[free_index[i]] = f[static_cast<Eigen::Index>(i)];
  Eigen::SimplicialLDLT<FemMatrix> ldlt(kf);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd uf = ldlt.solve(ff);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(fixed.size()));
  for (size_t i = 0; i < fixed.size(); ++i)
    if (free_index[i] >= 0) u[static_cast<Eigen::Index>(i)] = uf[free_index[i]];
  return u;
}

double sine(double x, double y, double z) { return std::sin(kPi * x) * std::sin(kPi * y) * std::sin(kPi * z); }

TEST(HexFemOperators, PoissonConvergesAtSecondOrderInL2) {
  std::vector<double> errors;
  for (int n : {4, 8, 16}) {
    const HexMesh mesh = unit_cube_grid(n);
    const Eigen::VectorXd f = assemble_load(mesh, [](double x, double y, double z) { return 3 * kPi * kPi * sine(x, y, z); }, 3);
    const Eigen::VectorXd u = solve_dirichlet(assemble_laplacian(mesh), f, boundary_dofs(mesh, 1));
    errors.push_back(l2_error(mesh, u, 1, [](double x, double y, double z, double* out) { out[0] = sine(x, y, z); }));
  }
  const double order1 = std::log2(errors[0] / errors[1]), order2 = std::log2(errors[1] / errors[2]);
  EXPECT_NEAR(order1, 2.0, 0.15) << errors[0] << " " << errors[1];
  EXPECT_NEAR(order2, 2.0, 0.1) << errors[1] << " " << errors[2];
  EXPECT_LT(errors[2], 5e-3);
}

// u_c = sin(πx) sin(πy) sin(πz) for every component c; f = −div σ(u).
void elastic_load(double lambda, double mu, int i, double x, double y, double z, double& f) {
  const double p[3] = {x, y, z};
  const double phi = sine(x, y, z);
  double mixed = 0;  // Σ_{c≠i} ∂_i ∂_c φ / π²
  for (int c = 0; c < 3; ++c) {
    if (c == i) continue;
    const int o = 3 - i - c;
    mixed += std::cos(kPi * p[i]) * std::cos(kPi * p[c]) * std::sin(kPi * p[o]);
  }
  f = 3 * mu * kPi * kPi * phi - (mu + lambda) * kPi * kPi * (mixed - phi);
}

TEST(HexFemOperators, ElasticityConvergesAtSecondOrderInL2) {
  const LameParameters lame{0.8, 1.3};
  std::vector<double> errors;
  const int sizes[3] = {4, 6, 9};
  for (int n : sizes) {
    const HexMesh mesh = unit_cube_grid(n);
    Eigen::VectorXd f(3 * mesh.num_vertices());
    for (int i = 0; i < 3; ++i) {
      const Eigen::VectorXd fi = assemble_load(mesh, [&](double x, double y, double z) {
        double v;
        elastic_load(lame.lambda, lame.mu, i, x, y, z, v);
        return v;
      }, 3);
      for (int64_t v = 0; v < mesh.num_vertices(); ++v) f[3 * v + i] = fi[v];
    }
    const Eigen::VectorXd u = solve_dirichlet(assemble_elasticity(mesh, lame), f, boundary_dofs(mesh, 3));
    errors.push_back(l2_error(mesh, u, 3, [](double x, double y, double z, double* out) {
      out[0] = out[1] = out[2] = sine(x, y, z);
    }));
  }
  // Observed order between refinements n1 < n2: log(e1 / e2) / log(n2 / n1).
  EXPECT_NEAR(std::log(errors[0] / errors[1]) / std::log(1.5), 2.0, 0.25) << errors[0] << " " << errors[1];
  EXPECT_NEAR(std::log(errors[1] / errors[2]) / std::log(1.5), 2.0, 0.15) << errors[1] << " " << errors[2];
}

TEST(HexFemOperators, NullSpacesAreExact) {
  const HexMesh mesh = unit_cube_grid(3, 0.2);
  const FemMatrix lap = assemble_laplacian(mesh);
  EXPECT_LT((lap * constant_modes(mesh.num_vertices(), 1)).norm(), 1e-12);
  const FemMatrix el = assemble_elasticity(mesh, {1.0, 1.0});
  EXPECT_LT((el * rigid_body_modes(mesh)).norm(), 1e-11);
  const FemMatrix div = assemble_divergence(mesh);
  EXPECT_LT((div * constant_modes(mesh.num_vertices(), 3)).norm(), 1e-13);
  // Total volume: the mass matrix sums to it; the divergence of u = x is |h| per hex.
  EXPECT_NEAR(assemble_mass(mesh).sum(), 1.0, 1e-12);
  Eigen::VectorXd ux = Eigen::VectorXd::Zero(3 * mesh.num_vertices());
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) ux[3 * v] = mesh.point(VertexId(v))[0];
  EXPECT_NEAR((div * ux).sum(), 1.0, 1e-12);
}

TEST(HexFemOperators, InvertedHexIsRefusedWithItsId) {
  try {
    assemble_laplacian(fixtures::inverted_cube());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("hex 0"), std::string::npos);
  }
}

// 1-D linear elements on a uniform Neumann grid: generalised eigenvalue of mode k.
double mode_1d(int k, double h) {
  const double c = std::cos(k * kPi * h);
  return 6.0 / (h * h) * (1.0 - c) / (2.0 + c);
}

TEST(FemEigenvalues, CubeNeumannLaplacianMatchesTheAnalyticSpectrum) {
  HXS_REQUIRE_SOLVERS();
  FemEigenOptions options;
  options.mass = FemMass::Consistent;
  options.solver.tolerance = 1e-10;
  double previous_error = 0;
  for (int n : {4, 8}) {
    const double h = 1.0 / n;
    const FemEigenvalues e = fem_eigenvalues(unit_cube_grid(n), FemApplication::Poisson, options);
    // Q1 with 2×2×2 Gauss is the tensor product of 1-D elements: exact discrete values.
    EXPECT_NEAR(e.smallest, mode_1d(1, h), 1e-8 * mode_1d(1, h));
    EXPECT_NEAR(e.largest, 3 * mode_1d(n, h), 1e-7 * e.largest);
    // The continuous Neumann Laplacian's first non-zero eigenvalue is π², approached at O(h²).
    const double error = (e.smallest - kPi * kPi) / (kPi * kPi);
    // (the consistent mass overestimates each 1-D mode by the factor 1 + π²h²/12 + O(h⁴)).
    EXPECT_NEAR(error / (h * h), kPi * kPi / 12, 0.05);
    if (previous_error > 0) EXPECT_NEAR(previous_error / error, 4.0, 0.2);
    previous_error = error;
  }
}

// The dense reference: eigenvalues of A (or A − λM) restricted to the orthogonal complement
// of the null space inside the kernel of B.
Eigen::VectorXd dense_restricted_spectrum(const Eigen::MatrixXd& a, const Eigen::MatrixXd& constraint,
                                          const Eigen::MatrixXd& null_space) {
  Eigen::MatrixXd basis;
  if (constraint.rows() > 0) {
    Eigen::FullPivLU<Eigen::MatrixXd> lu(constraint);
    basis = lu.kernel();
  } else {
    basis = Eigen::MatrixXd::Identity(a.rows(), a.rows());
  }
  // Orthonormal kernel basis, then remove the null space.
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(basis);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(basis.rows(), basis.cols());
  Eigen::MatrixXd nq = Eigen::HouseholderQR<Eigen::MatrixXd>(null_space).householderQ() *
                       Eigen::MatrixXd::Identity(null_space.rows(), null_space.cols());
  q -= nq * (nq.transpose() * q);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(q, Eigen::ComputeThinU);
  const Eigen::Index rank = basis.cols() - null_space.cols();
  const Eigen::MatrixXd z = svd.matrixU().leftCols(rank);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(z.transpose() * a * z);
  return eig.eigenvalues();
}

class FemEigenvaluesAgainstDense : public ::testing::TestWithParam<FemApplication> {};

TEST_P(FemEigenvaluesAgainstDense, ExtremesMatch) {
  HXS_REQUIRE_SOLVERS();
  const FemApplication app = GetParam();
  const HexMesh mesh = unit_cube_grid(3, 0.25);
  const LameParameters lame{2.0, 0.7};
  Eigen::MatrixXd a, b, null_space;
  switch (app) {
    case FemApplication::Elasticity:
      a = Eigen::MatrixXd(assemble_elasticity(mesh, lame));
      null_space = rigid_body_modes(mesh);
      break;
    case FemApplication::Poisson:
      a = Eigen::MatrixXd(assemble_laplacian(mesh));
      null_space = constant_modes(mesh.num_vertices(), 1);
      break;
    case FemApplication::Stokes:
      a = Eigen::MatrixXd(expand_components(assemble_laplacian(mesh)));
      b = Eigen::MatrixXd(assemble_divergence(mesh));
      null_space = constant_modes(mesh.num_vertices(), 3);
      break;
  }
  const Eigen::VectorXd want = dense_restricted_spectrum(a, b, null_space);
  FemEigenOptions options;
  options.lame = lame;
  options.solver.tolerance = 1e-10;
  const FemEigenvalues got = fem_eigenvalues(mesh, app, options);
  EXPECT_GT(want[0], 1e-6);  // the trivial eigenvalues are gone from the reference
  EXPECT_NEAR(got.smallest, want[0], 1e-7 * want[0]);
  EXPECT_NEAR(got.largest, want[want.size() - 1], 1e-7 * want[want.size() - 1]);
}

INSTANTIATE_TEST_SUITE_P(AllApplications, FemEigenvaluesAgainstDense,
                         ::testing::Values(FemApplication::Elasticity, FemApplication::Poisson, FemApplication::Stokes),
                         [](const auto& info) { return std::string(fem_application_name(info.param)); });

TEST(FemEigenvalues, StokesWithMassIsUnsupportedAndEmptyMeshInvalid) {
  HXS_REQUIRE_SOLVERS();
  FemEigenOptions options;
  options.mass = FemMass::Consistent;
  try {
    fem_eigenvalues(unit_cube_grid(2), FemApplication::Stokes, options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
  }
  try {
    fem_eigenvalues(HexMesh(), FemApplication::Poisson);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
  }
}

}  // namespace
}  // namespace hxs
