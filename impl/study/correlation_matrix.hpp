// SPDX-License-Identifier: BSD-3-Clause
// The Pearson product-moment correlation matrix of dissertation Eq. 7.1–7.2 (K. Pearson,
// 1895) between the columns of a data matrix.
#pragma once
#include <Eigen/Core>
#include <cstdint>

namespace hxs {

/// `values`: rows × cols, row-major (one row per sample). Returns the cols × cols matrix of
/// r_{x,y}; a column constant over the samples has no linear correlation: 0 against every
/// other column, 1 on the diagonal. Sums run in row order, so the result is deterministic.
/// Throws Error(InvalidArgument) for fewer than 2 rows, no column, or a value that is not
/// finite (naming its row and column).
Eigen::MatrixXd correlation_matrix(const double* values, int64_t rows, int64_t cols);

}  // namespace hxs
