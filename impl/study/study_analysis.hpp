// SPDX-License-Identifier: BSD-3-Clause
// The analysis of dissertation §7.2 over one or more models: each model's correlation matrix
// over its samples, their average C̄ (Fig. 7.4(g)), Ward clustering of the rows of |C̄| cut into
// k groups (Fig. 7.5), for each application the 38 statistics ranked by |r| with Max.E. and
// Min.E. (Figs. 7.7–7.12), and the two qualitative findings of §7.2.2.4 in numbers.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "study/fem_eigenvalues.hpp"
#include "study/ward_clustering.hpp"

namespace hxs {

struct StudyModel {
  std::string name;
  int64_t num_hexes = 0;
  int64_t num_minimum_samples = 0;  ///< |Hmin| of its dataset
  int64_t num_samples = 0;          ///< rows of values (|Have|)
  std::vector<double> values;       ///< num_samples × #columns, row-major (evaluate_samples)
};

struct RankedMetric {
  int statistic = 0;  ///< quality_statistic_info index
  double r = 0;       ///< its correlation with the eigenvalue (C̄)
};

struct ApplicationFindings {
  FemApplication app = FemApplication::Elasticity;
  std::vector<RankedMetric> max_ranking, min_ranking;  ///< by |r| descending, ties by index
  /// Mean |r| with Max.E. / Min.E. over the 18 average statistics and over the 20 minimum and
  /// maximum ones; finding (1) holds when the average ones are larger, finding (2) when the
  /// Max.E. means exceed the Min.E. means.
  double max_average = 0, max_extreme = 0, min_average = 0, min_extreme = 0;
  double max_all = 0, min_all = 0;  ///< mean |r| over all 38 statistics
};

struct StudyAnalysis {
  std::vector<std::string> keys;  ///< study_column_keys(apps)
  std::vector<FemApplication> apps;
  std::vector<Eigen::MatrixXd> model_correlations;
  std::vector<int64_t> model_used_samples;  ///< rows without a NaN eigenvalue
  Eigen::MatrixXd correlation;    ///< C̄, the plain average over the models
  WardTree tree;                  ///< of the rows of |C̄|
  int k = 8;
  std::vector<int> groups;        ///< per column, 0..k-1
  std::vector<ApplicationFindings> findings;  ///< per application
};

/// Throws Error(InvalidArgument) for no model, a model with values of the wrong size, fewer than
/// 2 usable samples in a model, or k outside [1, #columns].
StudyAnalysis analyze_study(const std::vector<StudyModel>& models, const std::vector<FemApplication>& apps, int k);

}  // namespace hxs
