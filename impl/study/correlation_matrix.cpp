// SPDX-License-Identifier: BSD-3-Clause
#include "study/correlation_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace hxs {

Eigen::MatrixXd correlation_matrix(const double* values, int64_t rows, int64_t cols) {
  if (rows < 2 || cols < 1 || !values)
    throw Error(ErrorCode::InvalidArgument, "correlation of " + std::to_string(rows) + " samples of " +
                                                std::to_string(cols) + " values (at least 2 samples, 1 value)");
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> d(values, rows, cols);
  for (int64_t i = 0; i < rows; ++i)
    for (int64_t j = 0; j < cols; ++j)
      if (!std::isfinite(d(i, j)))
        throw Error(ErrorCode::InvalidArgument, "correlation: sample " + std::to_string(i) + " value " +
                                                    std::to_string(j) + " is not finite");
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(cols);
  for (int64_t i = 0; i < rows; ++i) mean += d.row(i).transpose();
  mean /= static_cast<double>(rows);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(cols, cols);
  for (int64_t i = 0; i < rows; ++i) {
    const Eigen::VectorXd c = d.row(i).transpose() - mean;
    cov.noalias() += c * c.transpose();
  }
  Eigen::MatrixXd r(cols, cols);
  for (int64_t a = 0; a < cols; ++a)
    for (int64_t b = 0; b < cols; ++b) {
      const double den = std::sqrt(cov(a, a)) * std::sqrt(cov(b, b));
      // Relative to the column's magnitude: spread at round-off level counts as constant.
      const bool flat = !(cov(a, a) > 1e-28 * (mean[a] * mean[a] + 1e-300) * rows) ||
                        !(cov(b, b) > 1e-28 * (mean[b] * mean[b] + 1e-300) * rows);
      r(a, b) = a == b ? 1.0 : flat || !(den > 0) ? 0.0 : std::clamp(cov(a, b) / den, -1.0, 1.0);
    }
  return r;
}

}  // namespace hxs
