// SPDX-License-Identifier: BSD-3-Clause
// FemEigenModel: its reference is fem_eigenvalues() exactly; a sample's warm-started
// eigenvalues (reference orderings, reference Ritz vectors as LOBPCG's start) agree with a cold
// solve of that sample to 1e-8 relative (measured: < 1e-12 on big_buddy.mesh's samples, the
// solvers' relative residual being 1e-6); the warm start is used (an exact start converges at
// once); results do not depend on the order samples are solved in (nor on which pooled
// factor a sample's preconditioner is refactored in).
#include "study/fem_eigen_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "study/lobpcg_smallest_eigenvalue.hpp"
#include "study/perturbed_dataset.hpp"
#include "study/hex_fem_operators.hpp"
#include "study/sparse_cholesky.hpp"

#include <Eigen/SparseCholesky>

namespace hxs {
namespace {

#if HXS_HAVE_STUDY_SOLVERS

class FemEigenModelSamples : public ::testing::TestWithParam<FemApplication> {};

TEST_P(FemEigenModelSamples, WarmStartedEqualsColdWithinTolerance) {
  const HexMesh mesh = fixtures::grid(4, 3, 3, 0.1, 5);
  DatasetOptions d;
  d.alpha = 2;
  d.beta = 2;
  const PerturbedDataset ds = generate_perturbed_dataset(mesh, d);
  const std::vector<int64_t> have = ds.average_samples();
  ASSERT_GE(have.size(), 3u);
  const FemEigenModel model(ds.reference_mesh(), GetParam());
  const FemEigenvalues ref = fem_eigenvalues(mesh, GetParam());
  EXPECT_EQ(model.reference().smallest, ref.smallest);
  EXPECT_EQ(model.reference().largest, ref.largest);
  std::vector<FemEigenvalues> warm;
  for (size_t i = 0; i < 3; ++i) {
    const HexMesh sample = ds.sample_mesh(have[i]);
    const FemEigenvalues w = model.eigenvalues(sample);
    const FemEigenvalues c = fem_eigenvalues(sample, GetParam());
    EXPECT_NEAR(w.smallest, c.smallest, 1e-8 * c.smallest) << "sample " << have[i];
    EXPECT_NEAR(w.largest, c.largest, 1e-8 * c.largest) << "sample " << have[i];
    EXPECT_NE(w.smallest, ref.smallest);  // the sample's own operator, not the reference's
    warm.push_back(w);
  }
  // Solved in another order: the same bits (no state carried from sample to sample).
  for (size_t i = 3; i-- > 0;) {
    const FemEigenvalues again = model.eigenvalues(ds.sample_mesh(have[i]));
    EXPECT_EQ(again.smallest, warm[i].smallest);
    EXPECT_EQ(again.largest, warm[i].largest);
  }
}

INSTANTIATE_TEST_SUITE_P(AllApplications, FemEigenModelSamples,
                         ::testing::Values(FemApplication::Elasticity, FemApplication::Poisson, FemApplication::Stokes),
                         [](const ::testing::TestParamInfo<FemApplication>& info) {
                           return std::string(fem_application_name(info.param));
                         });

TEST(FemEigenModel, SampleBlockSizeFollowsTheReferenceGap) {
  const auto values = [](std::initializer_list<double> v) {
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    Eigen::Index i = 0;
    for (double x : v) out[i++] = x;
    return out;
  };
  EXPECT_EQ(sample_block_size(values({1.0, 1.02, 1.18, 1.3}), 4), 2);  // big_buddy's elasticity
  EXPECT_EQ(sample_block_size(values({1.0, 1.0, 1.0, 1.55}), 4), 3);   // a triple eigenvalue
  EXPECT_EQ(sample_block_size(values({1.0, 1.0, 1.001, 1.016}), 4), 4);  // the Cube's Stokes
  EXPECT_EQ(sample_block_size(values({1.0, 2.0, 3.0, 4.0}), 2), 2);
  EXPECT_EQ(sample_block_size(values({1.0}), 1), 1);
  EXPECT_EQ(sample_block_size(Eigen::VectorXd(), 4), 4);
}

TEST(FemEigenModel, RefusesAnotherConnectivity) {
  const FemEigenModel model(fixtures::grid(2, 2, 2), FemApplication::Poisson);
  EXPECT_THROW(model.eigenvalues(fixtures::grid(2, 2, 3)), Error);
}

TEST(Lobpcg, StartsFromTheGivenVectors) {
  // Diagonal A = diag(0, 1, 2, ..., n-1) with null space e_0: the smallest non-trivial
  // eigenvalue is 1 with eigenvector e_1; started there (block 1) LOBPCG stops at once.
  const int n = 40;
  SymmetricEigenproblem p;
  p.size = n;
  p.apply_a = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y = x;
    for (int i = 0; i < x.size(); ++i) y[i] *= i;
  };
  p.precondition = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) { y = x; };
  p.null_space = Eigen::MatrixXd::Identity(n, 1);
  EigenSolverOptions o;
  o.block_size = 1;
  const EigenEstimate cold = lobpcg_smallest_eigenvalue(p, o);
  EXPECT_NEAR(cold.value, 1.0, 1e-9);
  EXPECT_GT(cold.iterations, 1);
  p.start = Eigen::MatrixXd::Zero(n, 1);
  p.start(1, 0) = 1.0;
  const EigenEstimate warm = lobpcg_smallest_eigenvalue(p, o);
  EXPECT_EQ(warm.iterations, 1);
  EXPECT_DOUBLE_EQ(warm.value, 1.0);
  ASSERT_EQ(warm.vectors.rows(), n);
  EXPECT_NEAR(std::abs(warm.vectors(1, 0)), 1.0, 1e-12);
  p.start = Eigen::MatrixXd::Zero(n - 1, 1);
  EXPECT_THROW(lobpcg_smallest_eigenvalue(p, o), Error);
}

TEST(Lobpcg, BlockMapsGiveWhatTheirColumnMapsGive) {
  // A = diag(0, 1, ..., n-1) with null space e_0 and the constraint x_{n-1} = 0, preconditioned
  // by a diagonal (A + I)⁻¹: the block maps and the column maps give the same iterations.
  const int n = 60;
  SymmetricEigenproblem p;
  p.size = n;
  p.apply_a = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y = x;
    for (int i = 0; i < x.size(); ++i) y[i] *= 0.5 + 0.25 * i * i / 7.0 - (i == 0 ? 0.5 : 0.0);
  };
  auto column = [](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    y = x;
    for (int i = 0; i < x.size(); ++i) y[i] /= 1.0 + 0.25 * i * i / 7.0;
  };
  p.precondition = column;
  p.constrain = [](Eigen::VectorXd& x) { x[x.size() - 1] = 0.0; };
  p.null_space = Eigen::MatrixXd::Identity(n, 1);
  EigenSolverOptions o;
  o.block_size = 3;
  const EigenEstimate by_column = lobpcg_smallest_eigenvalue(p, o);
  EXPECT_NEAR(by_column.value, 0.5 + 0.25 / 7.0, 1e-9);
  p.precondition = nullptr;
  p.precondition_block = [column](const Eigen::MatrixXd& x, Eigen::MatrixXd& y) {
    y.resize(x.rows(), x.cols());
    Eigen::VectorXd out;
    for (Eigen::Index j = 0; j < x.cols(); ++j) column(x.col(j), out), y.col(j) = out;
  };
  p.constrain_block = [](Eigen::MatrixXd& x) { x.row(x.rows() - 1).setZero(); };
  const EigenEstimate by_block = lobpcg_smallest_eigenvalue(p, o);
  EXPECT_EQ(by_block.value, by_column.value);
  EXPECT_EQ(by_block.iterations, by_column.iterations);
  p.precondition_block = nullptr;
  EXPECT_THROW(lobpcg_smallest_eigenvalue(p, o), Error);  // no preconditioner at all
}

#endif

TEST(SparseCholesky, KeptOrderingGivesTheSameFactor) {
  const int n = 30;
  FemMatrix a(n, n);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 4.0 + 0.1 * i);
    if (i + 1 < n) t.emplace_back(i + 1, i, -1.0), t.emplace_back(i, i + 1, -1.0);
    if (i + 7 < n) t.emplace_back(i + 7, i, -0.5), t.emplace_back(i, i + 7, -0.5);
  }
  a.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const SparseCholesky own(a);
  const SparseCholesky kept(a, SparseCholesky::fill_reducing_ordering(a));
  const Eigen::VectorXd x = own.solve(b);
  EXPECT_LE((a * x - b).norm(), 1e-13 * b.norm());
  EXPECT_EQ(kept.solve(b), x);
  // Refactored in place with other values of the pattern: the same bits as a fresh factor.
  FemMatrix other = a;
  for (int i = 0; i < n; ++i) other.coeffRef(i, i) += 1.0 + 0.01 * i;
  SparseCholesky reused(a, SparseCholesky::fill_reducing_ordering(a));
  reused.refactor(other);
  EXPECT_EQ(reused.solve(b), SparseCholesky(other, SparseCholesky::fill_reducing_ordering(a)).solve(b));
  EXPECT_NE(reused.solve(b), x);
  EXPECT_THROW(reused.refactor(FemMatrix(n - 1, n - 1)), Error);
  FemMatrix indefinite = a;
  indefinite.coeffRef(3, 3) = -10.0;
  EXPECT_THROW(SparseCholesky{indefinite}, Error);
  EXPECT_THROW(SparseCholesky(a, SparseCholesky::Ordering(n - 1)), Error);
  // Many right-hand sides at once: each column agrees with its own solve and solves the system.
  Eigen::MatrixXd many(n, 11);
  for (int j = 0; j < 11; ++j) many.col(j) = Eigen::VectorXd::LinSpaced(n, -1.0 - j, 2.0 + 0.5 * j).array().sin();
  const Eigen::MatrixXd xs = own.solve_block(many);
  ASSERT_EQ(xs.rows(), n);
  ASSERT_EQ(xs.cols(), 11);
  for (int j = 0; j < 11; ++j) {
    EXPECT_LE((xs.col(j) - own.solve(Eigen::VectorXd(many.col(j)))).norm(), 1e-14 * xs.col(j).norm()) << "column " << j;
    EXPECT_LE((a * xs.col(j) - many.col(j)).norm(), 1e-13 * many.col(j).norm()) << "column " << j;
  }
  EXPECT_EQ(own.solve_block(Eigen::MatrixXd(n, 0)).cols(), 0);
  EXPECT_THROW(own.solve_block(Eigen::MatrixXd(n + 1, 2)), Error);
}

TEST(SparseCholesky, SupernodalFactorOfAnElasticityMatrixSolvesAsEigensSimplicial) {
  // A jittered 5×4×3 grid's elasticity matrix plus a small shift (as LOBPCG's preconditioner):
  // fronts of many widths, children merging into parents. Against Eigen's simplicial LLᵀ.
  const HexMesh mesh = fixtures::grid(5, 4, 3, 0.2, 11);
  const FemMatrix k = assemble_elasticity(mesh, LameParameters{0.8, 1.3});
  FemMatrix identity(k.rows(), k.rows());
  identity.setIdentity();
  const FemMatrix a = k + 1e-6 * identity;
  const Eigen::SimplicialLLT<FemMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> reference(a);
  ASSERT_EQ(reference.info(), Eigen::Success);
  SparseCholesky factor(a);
  Eigen::MatrixXd b(a.rows(), 5);
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    for (Eigen::Index i = 0; i < b.rows(); ++i) b(i, j) = std::cos(0.37 * static_cast<double>(i) + 1.3 * j);
  const Eigen::MatrixXd x = factor.solve_block(b);
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    const Eigen::VectorXd expected = reference.solve(Eigen::VectorXd(b.col(j)));
    EXPECT_LE((x.col(j) - expected).norm(), 1e-8 * expected.norm()) << "column " << j;  // cond ≈ 1e7
    EXPECT_LE((a * x.col(j) - b.col(j)).norm(), 1e-10 * b.col(j).norm()) << "column " << j;
  }
  // Refactored with other values: the fresh factor's solution; another pattern is refused.
  const FemMatrix other = assemble_elasticity(fixtures::grid(5, 4, 3, 0.2, 12), LameParameters{0.8, 1.3}) + 1e-6 * identity;
  factor.refactor(other);
  const Eigen::VectorXd y = factor.solve(Eigen::VectorXd(b.col(0)));
  EXPECT_LE((other * y - b.col(0)).norm(), 1e-10 * b.col(0).norm());
  EXPECT_EQ(y, SparseCholesky(other).solve(Eigen::VectorXd(b.col(0))));
  FemMatrix pruned = a;
  pruned.prune([](Eigen::Index i, Eigen::Index j, double) { return !(i == 3 && j == 0) && !(i == 0 && j == 3); });
  ASSERT_LT(pruned.nonZeros(), a.nonZeros());
  EXPECT_THROW(factor.refactor(pruned), Error);
}

TEST(SparseCholesky, ForestsDiagonalsAndOneRow) {
  // Two disconnected dense-ish blocks and isolated diagonal entries: an elimination forest
  // with several roots, supernodes of one column and wide ones.
  const int n = 23;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 10.0 + i);
  for (int block = 0; block < 2; ++block)
    for (int i = 8 * block; i < 8 * block + 7; ++i)
      for (int j = i + 1; j < 8 * block + 7; ++j) t.emplace_back(i, j, -0.5 - 0.01 * j), t.emplace_back(j, i, -0.5 - 0.01 * j);
  FemMatrix a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  const SparseCholesky factor(a);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, -2.0);
  EXPECT_LE((a * factor.solve(b) - b).norm(), 1e-14 * b.norm());
  FemMatrix one(1, 1);
  one.insert(0, 0) = 4.0;
  EXPECT_DOUBLE_EQ(SparseCholesky(one).solve(Eigen::VectorXd::Constant(1, 2.0))[0], 0.5);
}

}  // namespace
}  // namespace hxs
