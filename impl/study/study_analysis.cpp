// SPDX-License-Identifier: BSD-3-Clause
#include "study/study_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "quality/quality_statistic.hpp"
#include "study/correlation_matrix.hpp"
#include "study/evaluate_samples.hpp"

namespace hxs {
namespace {

std::vector<RankedMetric> ranking(const Eigen::MatrixXd& c, Eigen::Index column) {
  std::vector<RankedMetric> r;
  for (int i = 0; i < kNumQualityStatistics; ++i) r.push_back({i, c(i, column)});
  std::stable_sort(r.begin(), r.end(), [](const RankedMetric& a, const RankedMetric& b) { return std::abs(a.r) > std::abs(b.r); });
  return r;
}

void mean_abs(const Eigen::MatrixXd& c, Eigen::Index column, double& average, double& extreme, double& all) {
  double sa = 0, se = 0;
  int na = 0, ne = 0;
  for (int i = 0; i < kNumQualityStatistics; ++i) {
    const double v = std::abs(c(i, column));
    if (quality_statistic_info(i).kind == StatisticKind::Average) sa += v, ++na;
    else se += v, ++ne;
  }
  average = sa / na, extreme = se / ne, all = (sa + se) / (na + ne);
}

}  // namespace

StudyAnalysis analyze_study(const std::vector<StudyModel>& models, const std::vector<FemApplication>& apps, int k) {
  if (models.empty()) throw Error(ErrorCode::InvalidArgument, "study analysis of no model");
  StudyAnalysis out;
  out.keys = study_column_keys(apps);
  out.apps = apps;
  const int64_t cols = static_cast<int64_t>(out.keys.size());
  if (k < 1 || k > cols)
    throw Error(ErrorCode::InvalidArgument, "cluster count " + std::to_string(k) + " outside [1, " + std::to_string(cols) + "]");
  out.k = k;
  out.correlation = Eigen::MatrixXd::Zero(cols, cols);
  for (const StudyModel& m : models) {
    if (m.values.size() != static_cast<size_t>(m.num_samples * cols))
      throw Error(ErrorCode::InvalidArgument, "model '" + m.name + "': " + std::to_string(m.values.size()) +
                                                  " values for " + std::to_string(m.num_samples) + " samples of " +
                                                  std::to_string(cols) + " columns");
    // Rows with a NaN (an eigenvalue that did not converge) are left out.
    std::vector<double> rows;
    int64_t used = 0;
    for (int64_t i = 0; i < m.num_samples; ++i) {
      const double* row = m.values.data() + i * cols;
      if (std::any_of(row, row + cols, [](double v) { return std::isnan(v); })) continue;
      rows.insert(rows.end(), row, row + cols);
      ++used;
    }
    if (used < 2)
      throw Error(ErrorCode::InvalidArgument, "model '" + m.name + "' has " + std::to_string(used) +
                                                  " usable samples; the correlation needs at least 2");
    out.model_correlations.push_back(correlation_matrix(rows.data(), used, cols));
    out.model_used_samples.push_back(used);
    out.correlation += out.model_correlations.back();
  }
  out.correlation /= static_cast<double>(models.size());
  out.tree = ward_clustering(out.correlation.cwiseAbs());
  out.groups = cut_ward_tree(out.tree, k);
  for (size_t a = 0; a < apps.size(); ++a) {
    ApplicationFindings f;
    f.app = apps[a];
    const Eigen::Index max_col = kNumQualityStatistics + 2 * static_cast<Eigen::Index>(a), min_col = max_col + 1;
    f.max_ranking = ranking(out.correlation, max_col);
    f.min_ranking = ranking(out.correlation, min_col);
    mean_abs(out.correlation, max_col, f.max_average, f.max_extreme, f.max_all);
    mean_abs(out.correlation, min_col, f.min_average, f.min_extreme, f.min_all);
    out.findings.push_back(std::move(f));
  }
  return out;
}

}  // namespace hxs
