// SPDX-License-Identifier: BSD-3-Clause
// hxs_dataset_*, hxs_study_*, hxs_correlation_matrix, hxs_ward_clustering,
// hxs_mesh_fem_eigenvalues: the metric study of dissertation ch. 7. The two handles are
// defined here, the only file that uses them.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/memory_budget.hpp"
#include "guard.hpp"
#include "handles.hpp"
#include "quality/quality_statistic.hpp"
#include "study/correlation_matrix.hpp"
#include "study/evaluate_samples.hpp"
#include "study/fem_eigenvalues.hpp"
#include "study/perturbed_dataset.hpp"
#include "study/study_analysis.hpp"
#include "study/ward_clustering.hpp"
#include "study/write_perturbed_dataset.hpp"
#include "study/write_study_outputs.hpp"

static_assert(HXS_FEM_COUNT == hxs::kNumFemApplications, "FEM application ids");
static_assert(HXS_FEM_STOKES == static_cast<int>(hxs::FemApplication::Stokes), "FEM application ids");

struct hxs_dataset_s {
  static constexpr uint64_t kMagic = 0x6878736473657431ull;  // "hxsdset1"
  static constexpr const char* kTypeName = "dataset";
  uint64_t magic = kMagic;
  hxs::PerturbedDataset dataset;
  int64_t num_minimum = 0;
};

struct hxs_study_s {
  static constexpr uint64_t kMagic = 0x6878737374647931ull;  // "hxsstdy1"
  static constexpr const char* kTypeName = "study";
  uint64_t magic = kMagic;
  std::vector<hxs::FemApplication> apps;
  int k = 8;
  std::vector<hxs::StudyModel> models;
  std::optional<hxs::StudyAnalysis> analysis;
};

using hxs::ErrorCode;
using hxs::capi::fail;
using hxs::capi::require;

namespace {

struct StudySettings {
  hxs::SampleEvaluationOptions evaluation;
  hxs::MemoryBudget budget;
};

StudySettings study_settings(const hxs_study_options* given) {
  const hxs_study_options o = hxs::capi::read_options(given, hxs_study_options_init, "options");
  if (o.threads < 0) fail(ErrorCode::InvalidArgument, "options.threads is negative (" + std::to_string(o.threads) + ")");
  if (!(o.tolerance > 0.0 && o.tolerance <= 0.1))
    fail(ErrorCode::InvalidArgument, "options.tolerance " + std::to_string(o.tolerance) + " outside (0, 0.1]");
  if (o.max_iterations < 1 || o.max_iterations > 100000)
    fail(ErrorCode::InvalidArgument, "options.max_iterations " + std::to_string(o.max_iterations) + " outside [1, 100000]");
  if (!(o.lame_mu > 0.0) || !(o.lame_lambda >= 0.0) || !std::isfinite(o.lame_mu) || !std::isfinite(o.lame_lambda))
    fail(ErrorCode::InvalidArgument, "options: Lame parameters need mu > 0 and lambda >= 0");
  StudySettings s;
  s.evaluation.apps = hxs::parse_fem_applications(o.applications ? o.applications : "elasticity,poisson,stokes");
  s.evaluation.fem.lame = {o.lame_lambda, o.lame_mu};
  s.evaluation.fem.solver.tolerance = o.tolerance;
  s.evaluation.fem.solver.max_iterations = o.max_iterations;
  s.evaluation.threads = o.threads;
  s.evaluation.progress = hxs::capi::to_progress(o.progress, o.user_data);
  s.budget = hxs::MemoryBudget(o.memory_limit_bytes);
  return s;
}

// The largest FEM system among the applications (elasticity and Stokes: 3 unknowns per
// vertex, Poisson 1), evaluated one sample at a time per thread.
double fem_estimate(int64_t vertices, int64_t hexes, const std::vector<hxs::FemApplication>& apps) {
  double most = 0;
  for (hxs::FemApplication a : apps)
    most = std::max(most, hxs::MemoryEstimate::fem(vertices, hexes, a == hxs::FemApplication::Poisson ? 1 : 3));
  return most;
}

// Static strings for the eigenvalue columns ("max_eigen_elasticity", ...).
const char* eigen_key(hxs::FemApplication app, bool max) {
  static const char* const kKeys[2 * hxs::kNumFemApplications] = {
      "max_eigen_elasticity", "min_eigen_elasticity", "max_eigen_poisson",
      "min_eigen_poisson",    "max_eigen_stokes",     "min_eigen_stokes"};
  return kKeys[2 * static_cast<int>(app) + (max ? 0 : 1)];
}

const hxs::StudyAnalysis& analysed(hxs_study_t* study) {
  hxs_study_s& s = const_cast<hxs_study_s&>(hxs::capi::deref(study));
  if (!s.analysis) s.analysis = hxs::analyze_study(s.models, s.apps, s.k);
  return *s.analysis;
}

// num_values = rows * num_columns, checked.
hxs_id rows_of(hxs_id num_values, hxs_id num_columns) {
  hxs::capi::checked_count(num_values, "num_values");
  if (num_columns < 1 || num_values % num_columns != 0)
    fail(ErrorCode::InvalidArgument, "num_values " + std::to_string(num_values) + " is not a multiple of num_columns " +
                                         std::to_string(num_columns));
  return num_values / num_columns;
}

}  // namespace

extern "C" {

hxs_status hxs_dataset_generate(const hxs_mesh_t* mesh, const hxs_dataset_options* options, hxs_dataset_t** out_dataset) {
  if (out_dataset) *out_dataset = nullptr;
  return hxs::capi::guarded([&] {
    const hxs::HexMesh& m = hxs::capi::deref(mesh).mesh;
    require(out_dataset, "out_dataset");
    const hxs_dataset_options o = hxs::capi::read_options(options, hxs_dataset_options_init, "options");
    if (o.threads < 0) fail(ErrorCode::InvalidArgument, "options.threads is negative (" + std::to_string(o.threads) + ")");
    // At most 11 alpha Hmin samples, each with up to 10 beta Have children (Algorithm 4).
    const int64_t samples = 11 * int64_t{std::max(o.alpha, 0)} * (1 + 10 * int64_t{std::max(o.beta, 0)});
    hxs::MemoryBudget(o.memory_limit_bytes)
        .require(hxs::MemoryEstimate::dataset(m.num_vertices(), m.num_hexes(), samples), "the perturbed dataset");
    hxs::DatasetOptions d;
    d.alpha = o.alpha, d.beta = o.beta, d.max_trials = o.max_trials, d.noise = o.noise;
    d.vertex_fraction = o.vertex_fraction, d.seed = static_cast<uint64_t>(o.seed), d.threads = o.threads;
    d.progress = hxs::capi::to_progress(o.progress, o.user_data);
    auto handle = std::make_unique<hxs_dataset_s>();
    handle->dataset = hxs::generate_perturbed_dataset(m, d);
    handle->num_minimum = handle->dataset.num_samples() - static_cast<int64_t>(handle->dataset.average_samples().size());
    *out_dataset = handle.release();
  });
}

void hxs_dataset_destroy(hxs_dataset_t* dataset) {
  if (!dataset || dataset->magic != hxs_dataset_s::kMagic) return;
  dataset->magic = 0;
  delete dataset;
}

hxs_status hxs_dataset_num_samples(const hxs_dataset_t* dataset, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const hxs_dataset_s& d = hxs::capi::deref(dataset);
    require(out_count, "out_count");
    *out_count = d.dataset.num_samples();
  });
}

hxs_status hxs_dataset_num_minimum_samples(const hxs_dataset_t* dataset, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    const hxs_dataset_s& d = hxs::capi::deref(dataset);
    require(out_count, "out_count");
    *out_count = d.num_minimum;
  });
}

hxs_status hxs_dataset_get_sample(const hxs_dataset_t* dataset, hxs_id sample, int32_t* out_level, int32_t* out_statistic,
                                  int32_t* out_sub_range, hxs_id* out_parent) {
  return hxs::capi::guarded([&] {
    const hxs_dataset_s& d = hxs::capi::deref(dataset);
    require(out_level, "out_level");
    require(out_statistic, "out_statistic");
    require(out_sub_range, "out_sub_range");
    require(out_parent, "out_parent");
    d.dataset.sample_coordinates(sample);  // range check
    const hxs::DatasetSample& s = d.dataset.samples[static_cast<size_t>(sample)];
    *out_level = static_cast<int32_t>(s.level);
    *out_statistic = s.statistic;
    *out_sub_range = s.sub_range;
    *out_parent = s.parent;
  });
}

hxs_status hxs_dataset_copy_sample_coordinates(const hxs_dataset_t* dataset, hxs_id sample, double* out_xyz,
                                               hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs_dataset_s& d = hxs::capi::deref(dataset);
    const double* xyz = d.dataset.sample_coordinates(sample);
    hxs::capi::copy_out(xyz, static_cast<size_t>(3 * d.dataset.num_vertices), out_xyz, capacity, out_required);
  });
}

hxs_status hxs_dataset_write(const hxs_dataset_t* dataset, const char* path) {
  return hxs::capi::guarded([&] {
    const hxs_dataset_s& d = hxs::capi::deref(dataset);
    require(path, "path");
    hxs::write_perturbed_dataset(path, d.dataset);
  });
}

hxs_status hxs_study_num_columns(const hxs_study_options* options, hxs_id* out_count) {
  return hxs::capi::guarded([&] {
    require(out_count, "out_count");
    *out_count = static_cast<hxs_id>(hxs::kNumQualityStatistics + 2 * study_settings(options).evaluation.apps.size());
  });
}

hxs_status hxs_study_column_key(hxs_id column, const hxs_study_options* options, const char** out_key) {
  return hxs::capi::guarded([&] {
    require(out_key, "out_key");
    const std::vector<hxs::FemApplication> apps = study_settings(options).evaluation.apps;
    const hxs_id columns = static_cast<hxs_id>(hxs::kNumQualityStatistics + 2 * apps.size());
    if (column < 0 || column >= columns)
      fail(ErrorCode::OutOfRange, "column " + std::to_string(column) + " of " + std::to_string(columns));
    if (column < hxs::kNumQualityStatistics) {
      *out_key = hxs::quality_statistic_info(static_cast<int>(column)).key;
    } else {
      const hxs_id e = column - hxs::kNumQualityStatistics;
      *out_key = eigen_key(apps[static_cast<size_t>(e / 2)], e % 2 == 0);
    }
  });
}

hxs_status hxs_dataset_evaluate(const hxs_dataset_t* dataset, hxs_id first, hxs_id count, const hxs_study_options* options,
                                double* out_values, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const hxs_dataset_s& d = hxs::capi::deref(dataset);
    const StudySettings s = study_settings(options);
    if (first < 0 || count < 0 || first > d.dataset.num_samples() || count > d.dataset.num_samples() - first)
      fail(ErrorCode::OutOfRange, "rows " + std::to_string(first) + " + " + std::to_string(count) + " of " +
                                      std::to_string(d.dataset.num_samples()) + " samples");
    const size_t size = static_cast<size_t>(count) * (hxs::kNumQualityStatistics + 2 * s.evaluation.apps.size());
    if (!out_values || capacity < 0 || static_cast<size_t>(capacity) < size) {
      const double* none = nullptr;
      hxs::capi::copy_out(none, size, out_values, capacity, out_required);
      return;
    }
    s.budget.require(fem_estimate(d.dataset.num_vertices, d.dataset.num_hexes(), s.evaluation.apps), "the sample evaluation");
    std::vector<int64_t> ids(static_cast<size_t>(count));
    for (hxs_id i = 0; i < count; ++i) ids[static_cast<size_t>(i)] = first + i;
    const std::vector<double> values = hxs::evaluate_samples(d.dataset, ids, s.evaluation);
    hxs::capi::copy_out(values.data(), values.size(), out_values, capacity, out_required);
  });
}

hxs_status hxs_mesh_fem_eigenvalues(const hxs_mesh_t* mesh, hxs_fem_application application,
                                    const hxs_study_options* options, double* out_smallest, double* out_largest) {
  return hxs::capi::guarded([&] {
    const hxs::HexMesh& m = hxs::capi::deref(mesh).mesh;
    require(out_smallest, "out_smallest");
    require(out_largest, "out_largest");
    const StudySettings s = study_settings(options);
    if (application < 0 || application >= HXS_FEM_COUNT)
      fail(ErrorCode::OutOfRange, "unknown FEM application " + std::to_string(application));
    s.budget.require(fem_estimate(m.num_vertices(), m.num_hexes(), {static_cast<hxs::FemApplication>(application)}),
                     "the FEM eigenvalues");
    // The eigen-solvers take no callback: progress is checked before and after the solve, so
    // a cancelling callback stops the call (HXS_ERROR_CANCELLED, nothing written) at the start.
    s.evaluation.progress.report(0.0, "FEM eigenvalues");
    const hxs::FemEigenvalues e = hxs::fem_eigenvalues(m, static_cast<hxs::FemApplication>(application), s.evaluation.fem);
    s.evaluation.progress.report(1.0, "FEM eigenvalues");
    *out_smallest = e.smallest;
    *out_largest = e.largest;
  });
}

hxs_status hxs_correlation_matrix(const double* values, hxs_id num_values, hxs_id num_columns, double* out_matrix,
                                  hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    require(values, "values");
    const hxs_id num_samples = rows_of(num_values, num_columns);
    const size_t size = static_cast<size_t>(num_columns) * static_cast<size_t>(num_columns);
    if (!out_matrix || capacity < 0 || static_cast<size_t>(capacity) < size) {  // the size first, no work
      const double* none = nullptr;
      hxs::capi::copy_out(none, size, out_matrix, capacity, out_required);
      return;
    }
    const Eigen::MatrixXd c = hxs::correlation_matrix(values, num_samples, num_columns);
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = c;
    hxs::capi::copy_out(rows.data(), static_cast<size_t>(rows.size()), out_matrix, capacity, out_required);
  });
}

hxs_status hxs_ward_clustering(const double* features, hxs_id num_values, hxs_id num_columns, int32_t k,
                               int32_t* out_groups, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    require(features, "features");
    const hxs_id num_rows = rows_of(num_values, num_columns);
    if (!out_groups || capacity < 0 || capacity < num_rows) {  // the size first, no work
      const int32_t* none = nullptr;
      hxs::capi::copy_out(none, static_cast<size_t>(num_rows), out_groups, capacity, out_required);
      return;
    }
    const Eigen::MatrixXd f =
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(features, num_rows, num_columns);
    const std::vector<int> groups = hxs::cut_ward_tree(hxs::ward_clustering(f), k);
    hxs::capi::copy_out(groups.data(), groups.size(), out_groups, capacity, out_required);
  });
}

hxs_status hxs_study_create(int32_t k, const hxs_study_options* options, hxs_study_t** out_study) {
  if (out_study) *out_study = nullptr;
  return hxs::capi::guarded([&] {
    require(out_study, "out_study");
    const StudySettings s = study_settings(options);
    const int columns = static_cast<int>(hxs::kNumQualityStatistics + 2 * s.evaluation.apps.size());
    if (k < 1 || k > columns)
      fail(ErrorCode::InvalidArgument, "k = " + std::to_string(k) + " groups of " + std::to_string(columns) + " columns");
    auto handle = std::make_unique<hxs_study_s>();
    handle->apps = s.evaluation.apps;
    handle->k = k;
    *out_study = handle.release();
  });
}

void hxs_study_destroy(hxs_study_t* study) {
  if (!study || study->magic != hxs_study_s::kMagic) return;
  study->magic = 0;
  delete study;
}

hxs_status hxs_study_add_model(hxs_study_t* study, const char* name, hxs_id num_hexes, hxs_id num_minimum_samples,
                               const double* values, hxs_id num_values) {
  return hxs::capi::guarded([&] {
    hxs_study_s& s = const_cast<hxs_study_s&>(hxs::capi::deref(study));
    require(name, "name");
    const size_t cols = hxs::kNumQualityStatistics + 2 * s.apps.size();
    const hxs_id num_samples = rows_of(num_values, static_cast<hxs_id>(cols));
    const size_t rows = static_cast<size_t>(num_samples);
    hxs::capi::checked_count(num_hexes, "num_hexes");
    hxs::capi::checked_count(num_minimum_samples, "num_minimum_samples");
    if (rows > 0) require(values, "values");
    hxs::StudyModel m;
    m.name = name;
    m.num_hexes = num_hexes;
    m.num_minimum_samples = num_minimum_samples;
    m.num_samples = num_samples;
    m.values.assign(values, values + rows * cols);
    s.models.push_back(std::move(m));
    s.analysis.reset();
  });
}

hxs_status hxs_study_copy_correlation(hxs_study_t* study, double* out_matrix, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = analysed(study).correlation;
    hxs::capi::copy_out(rows.data(), static_cast<size_t>(rows.size()), out_matrix, capacity, out_required);
  });
}

hxs_status hxs_study_copy_groups(hxs_study_t* study, int32_t* out_groups, hxs_id capacity, hxs_id* out_required) {
  return hxs::capi::guarded([&] {
    const std::vector<int>& g = analysed(study).groups;
    hxs::capi::copy_out(g.data(), g.size(), out_groups, capacity, out_required);
  });
}

hxs_status hxs_study_write(hxs_study_t* study, const char* folder, double seconds) {
  return hxs::capi::guarded([&] {
    require(folder, "folder");
    const hxs::StudyAnalysis& a = analysed(study);
    hxs::write_study_outputs(folder, study->models, a, seconds);
  });
}

}  // extern "C"
