// SPDX-License-Identifier: BSD-3-Clause
// The study's data matrix D (dissertation §7.1.1, transposed: one row per sample): for each
// chosen sample of a PerturbedDataset its 38 Table 3.1 statistics, then for each application
// its largest and smallest non-trivial FEM eigenvalue (Max.E., Min.E., §7.2.2.4).
#pragma once
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "study/fem_eigenvalues.hpp"
#include "study/perturbed_dataset.hpp"

namespace hxs {

/// The column keys: the 38 statistic keys (quality_statistic_info order), then
/// "max_eigen_<app>", "min_eigen_<app>" for each application in the given order.
std::vector<std::string> study_column_keys(const std::vector<FemApplication>& apps);

/// "elasticity,poisson" → the applications, in that order; throws Error(InvalidArgument) for
/// an unknown or repeated name or an empty list.
std::vector<FemApplication> parse_fem_applications(const std::string& list);

struct SampleEvaluationOptions {
  std::vector<FemApplication> apps;
  FemEigenOptions fem;
  int threads = 0;  ///< 0 = all hardware threads; values do not depend on it
  Progress progress;
};

/// Row-major samples.size() × study_column_keys(apps).size(). An eigenvalue whose solver does
/// not converge is NaN (such rows are left out of the correlation and counted there); other
/// failures throw (Error(OutOfRange) for a sample id outside the dataset, Error(Cancelled)).
std::vector<double> evaluate_samples(const PerturbedDataset& dataset, const std::vector<int64_t>& samples,
                                     const SampleEvaluationOptions& options);

}  // namespace hxs
