// SPDX-License-Identifier: BSD-3-Clause
#include "study/ward_clustering.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

// Eq. 7.4 from scratch: |i||j|/(|i|+|j|) ‖c_i − c_j‖².
double ward_distance(const Eigen::MatrixXd& f, const std::vector<int64_t>& i, const std::vector<int64_t>& j) {
  Eigen::RowVectorXd ci = Eigen::RowVectorXd::Zero(f.cols()), cj = ci;
  for (int64_t a : i) ci += f.row(a);
  for (int64_t b : j) cj += f.row(b);
  ci /= static_cast<double>(i.size()), cj /= static_cast<double>(j.size());
  const double ni = static_cast<double>(i.size()), nj = static_cast<double>(j.size());
  return ni * nj / (ni + nj) * (ci - cj).squaredNorm();
}

TEST(WardClustering, HandWorkedLine) {
  Eigen::MatrixXd f(5, 1);
  f << 0, 1, 5, 6, 20;
  const WardTree t = ward_clustering(f);
  ASSERT_EQ(t.merges.size(), 4u);
  const int64_t want[4][2] = {{0, 1}, {2, 3}, {5, 6}, {4, 7}};
  const double height[4] = {0.5, 0.5, 25.0, 231.2};
  for (int m = 0; m < 4; ++m) {
    EXPECT_EQ(t.merges[m].a, want[m][0]);
    EXPECT_EQ(t.merges[m].b, want[m][1]);
    EXPECT_NEAR(t.merges[m].height, height[m], 1e-12);
  }
  EXPECT_EQ(t.merges[3].size, 5);
  EXPECT_EQ(t.leaf_order, (std::vector<int64_t>{4, 0, 1, 2, 3}));  // merge a (the smaller id) drawn left
  EXPECT_EQ(cut_ward_tree(t, 2), (std::vector<int>{0, 0, 0, 0, 1}));
  EXPECT_EQ(cut_ward_tree(t, 3), (std::vector<int>{0, 0, 1, 1, 2}));
  EXPECT_EQ(cut_ward_tree(t, 5), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(cut_ward_tree(t, 1), (std::vector<int>{0, 0, 0, 0, 0}));
}

TEST(WardClustering, LanceWilliamsReproducesEquation74) {
  Eigen::MatrixXd f(12, 6);
  uint64_t s = 5;
  for (Eigen::Index i = 0; i < f.rows(); ++i)
    for (Eigen::Index j = 0; j < f.cols(); ++j) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      f(i, j) = static_cast<double>(s >> 11) / 9007199254740992.0;
    }
  const WardTree t = ward_clustering(f);
  std::vector<std::vector<int64_t>> members;
  for (int64_t i = 0; i < 12; ++i) members.push_back({i});
  double last = 0;
  for (const WardMerge& m : t.merges) {
    const auto& a = members[static_cast<size_t>(m.a)];
    const auto& b = members[static_cast<size_t>(m.b)];
    EXPECT_NEAR(m.height, ward_distance(f, a, b), 1e-12 * (1 + m.height));
    EXPECT_GE(m.height, last - 1e-12);  // Ward heights never decrease
    last = m.height;
    std::vector<int64_t> u = a;
    u.insert(u.end(), b.begin(), b.end());
    EXPECT_EQ(m.size, static_cast<int64_t>(u.size()));
    members.push_back(u);
  }
  std::vector<int64_t> sorted = t.leaf_order;
  std::sort(sorted.begin(), sorted.end());
  for (int64_t i = 0; i < 12; ++i) EXPECT_EQ(sorted[static_cast<size_t>(i)], i);
  // Each cut has exactly k groups.
  for (int k = 1; k <= 12; ++k) {
    const std::vector<int> g = cut_ward_tree(t, k);
    EXPECT_EQ(*std::max_element(g.begin(), g.end()), k - 1);
  }
}

TEST(WardClustering, BadInput) {
  EXPECT_THROW(ward_clustering(Eigen::MatrixXd(0, 3)), Error);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(3, 2);
  f(1, 1) = std::nan("");
  EXPECT_THROW(ward_clustering(f), Error);
  const WardTree t = ward_clustering(Eigen::MatrixXd::Identity(3, 3));
  EXPECT_THROW(cut_ward_tree(t, 0), Error);
  EXPECT_THROW(cut_ward_tree(t, 4), Error);
  EXPECT_EQ(ward_clustering(Eigen::MatrixXd::Ones(1, 2)).merges.size(), 0u);
}

}  // namespace
}  // namespace hxs
