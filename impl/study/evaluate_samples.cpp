// SPDX-License-Identifier: BSD-3-Clause
#include "study/evaluate_samples.hpp"

#include <limits>
#include <memory>
#include <sstream>

#include "core/error.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "core/parallel_chunks.hpp"
#include "quality/quality_statistic.hpp"
#include "study/fem_eigen_model.hpp"

namespace hxs {

std::vector<std::string> study_column_keys(const std::vector<FemApplication>& apps) {
  std::vector<std::string> keys;
  for (int i = 0; i < kNumQualityStatistics; ++i) keys.emplace_back(quality_statistic_info(i).key);
  for (FemApplication app : apps) {
    keys.push_back(std::string("max_eigen_") + fem_application_name(app));
    keys.push_back(std::string("min_eigen_") + fem_application_name(app));
  }
  return keys;
}

std::vector<FemApplication> parse_fem_applications(const std::string& list) {
  std::vector<FemApplication> apps;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    bool found = false;
    for (int a = 0; a < kNumFemApplications; ++a) {
      const FemApplication app = static_cast<FemApplication>(a);
      if (name != fem_application_name(app)) continue;
      for (FemApplication seen : apps)
        if (seen == app) throw Error(ErrorCode::InvalidArgument, "application '" + name + "' listed twice");
      apps.push_back(app);
      found = true;
    }
    if (!found)
      throw Error(ErrorCode::InvalidArgument, "unknown application '" + name + "' (elasticity, poisson, stokes)");
  }
  if (apps.empty()) throw Error(ErrorCode::InvalidArgument, "no application in '" + list + "'");
  return apps;
}

std::vector<double> evaluate_samples(const PerturbedDataset& dataset, const std::vector<int64_t>& samples,
                                     const SampleEvaluationOptions& options) {
  const size_t cols = kNumQualityStatistics + 2 * options.apps.size();
  for (int64_t s : samples) dataset.sample_coordinates(s);  // range check before any work
  std::vector<double> values(samples.size() * cols);
  if (samples.empty()) return values;
  // One model per application, from the dataset's reference rather than from any evaluated
  // sample, so every sample's values are the same whichever thread or rank evaluates it. A
  // reference that does not converge or is invalid leaves its application to cold solves per sample.
  const HexMesh reference = dataset.reference_mesh();
  std::vector<std::unique_ptr<FemEigenModel>> models(options.apps.size());
  parallel_chunks(static_cast<int64_t>(options.apps.size()), options.threads, Progress(), "FEM reference", [&](int64_t a) {
    try {
      models[static_cast<size_t>(a)] = std::make_unique<FemEigenModel>(reference, options.apps[static_cast<size_t>(a)], options.fem);
    } catch (const Error& err) {
      if (err.code() != ErrorCode::NotConverged && err.code() != ErrorCode::InvalidMesh) throw;
    }
  });
  parallel_chunks(static_cast<int64_t>(samples.size()), options.threads, options.progress, "evaluating samples",
                  [&](int64_t i) {
                    const HexMesh mesh = dataset.sample_mesh(samples[static_cast<size_t>(i)]);
                    double* row = values.data() + static_cast<size_t>(i) * cols;
                    QualityOptions q;
                    q.threads = 1;
                    const QualityReport report = evaluate_mesh_quality(mesh, q);
                    for (int k = 0; k < kNumQualityStatistics; ++k) row[k] = report.statistic(k);
                    for (size_t a = 0; a < options.apps.size(); ++a) {
                      double* e = row + kNumQualityStatistics + 2 * a;
                      try {
                        const FemEigenvalues ev = models[a] ? models[a]->eigenvalues(mesh)
                                                            : fem_eigenvalues(mesh, options.apps[a], options.fem);
                        e[0] = ev.largest, e[1] = ev.smallest;
                      } catch (const Error& err) {
                        if (err.code() != ErrorCode::NotConverged) throw;
                        e[0] = e[1] = std::numeric_limits<double>::quiet_NaN();
                      }
                    }
                  });
  return values;
}

}  // namespace hxs
