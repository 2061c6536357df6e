// SPDX-License-Identifier: BSD-3-Clause
#include "study/correlation_matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

TEST(CorrelationMatrix, PearsonOnKnownColumns) {
  // Columns: x, 2x + 1, −x, constant, a column with r known in closed form.
  const std::vector<double> x = {1, 2, 3, 4, 5}, y = {2, 1, 4, 3, 5};
  std::vector<double> v;
  for (size_t i = 0; i < x.size(); ++i) v.insert(v.end(), {x[i], 2 * x[i] + 1, -x[i], 7.0, y[i]});
  const Eigen::MatrixXd r = correlation_matrix(v.data(), 5, 5);
  EXPECT_NEAR(r(0, 1), 1.0, 1e-15);
  EXPECT_NEAR(r(0, 2), -1.0, 1e-15);
  EXPECT_EQ(r(0, 3), 0.0);
  EXPECT_EQ(r(3, 3), 1.0);
  // Σ(x−3)(y−3) = 8, Σ(x−3)² = Σ(y−3)² = 10 → r = 0.8.
  EXPECT_NEAR(r(0, 4), 0.8, 1e-15);
  EXPECT_NEAR(r(4, 2), -0.8, 1e-15);
  EXPECT_TRUE(r.isApprox(r.transpose(), 0.0));
}

TEST(CorrelationMatrix, BadInput) {
  const double one[2] = {1, 2};
  EXPECT_THROW(correlation_matrix(one, 1, 2), Error);
  EXPECT_THROW(correlation_matrix(one, 2, 0), Error);
  const double bad[4] = {1, 2, std::nan(""), 4};
  try {
    correlation_matrix(bad, 2, 2);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("sample 1 value 0"), std::string::npos);
  }
}

}  // namespace
}  // namespace hxs
