// SPDX-License-Identifier: BSD-3-Clause
// Analysis, outputs and sample evaluation on small, fast inputs.
#include "study/study_analysis.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/quality_statistic.hpp"
#include "study/correlation_matrix.hpp"
#include "study/evaluate_samples.hpp"
#include "study/fem_eigen_model.hpp"
#include "study/write_study_outputs.hpp"

namespace hxs {
namespace {

StudyModel synthetic_model(const std::string& name, int64_t rows, uint64_t seed, size_t cols) {
  StudyModel m;
  m.name = name;
  m.num_hexes = 10;
  m.num_samples = rows;
  uint64_t s = seed;
  for (int64_t i = 0; i < rows; ++i) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    const double t = static_cast<double>(s >> 11) / 9007199254740992.0;
    for (size_t c = 0; c < cols; ++c) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      const double noise = static_cast<double>(s >> 11) / 9007199254740992.0;
      // Averages follow t closely, extremes loosely; the eigenvalue columns are t.
      const bool average = c < kNumQualityStatistics && quality_statistic_info(static_cast<int>(c)).kind == StatisticKind::Average;
      m.values.push_back(c >= kNumQualityStatistics ? t : average ? t + 0.1 * noise : t + 2.0 * noise);
    }
  }
  return m;
}

TEST(StudyAnalysis, AveragesRanksAndFindings) {
  const std::vector<FemApplication> apps = {FemApplication::Poisson};
  const size_t cols = 40;
  const std::vector<StudyModel> models = {synthetic_model("a", 50, 1, cols), synthetic_model("b", 30, 2, cols)};
  const StudyAnalysis a = analyze_study(models, apps, 8);
  ASSERT_EQ(a.keys.size(), cols);
  EXPECT_EQ(a.keys[38], "max_eigen_poisson");
  EXPECT_EQ(a.keys[39], "min_eigen_poisson");
  const Eigen::MatrixXd ca = correlation_matrix(models[0].values.data(), 50, 40);
  const Eigen::MatrixXd cb = correlation_matrix(models[1].values.data(), 30, 40);
  EXPECT_TRUE(a.correlation.isApprox(0.5 * (ca + cb), 1e-14));
  ASSERT_EQ(a.groups.size(), cols);
  EXPECT_EQ(*std::max_element(a.groups.begin(), a.groups.end()), 7);
  ASSERT_EQ(a.findings.size(), 1u);
  const ApplicationFindings& f = a.findings[0];
  for (size_t i = 1; i < f.max_ranking.size(); ++i) EXPECT_GE(std::abs(f.max_ranking[i - 1].r), std::abs(f.max_ranking[i].r));
  EXPECT_EQ(f.max_ranking.size(), 38u);
  EXPECT_GT(f.max_average, f.max_extreme);  // built in by synthetic_model
  double sum = 0;
  for (int i = 0; i < 38; ++i) sum += std::abs(a.correlation(i, 38));
  EXPECT_NEAR(f.max_all, sum / 38, 1e-14);
  EXPECT_EQ(quality_statistic_info(f.max_ranking[0].statistic).kind, StatisticKind::Average);
}

TEST(StudyAnalysis, BadInput) {
  const std::vector<FemApplication> apps = {FemApplication::Poisson};
  EXPECT_THROW(analyze_study({}, apps, 8), Error);
  StudyModel m = synthetic_model("a", 5, 1, 40);
  EXPECT_THROW(analyze_study({m}, apps, 0), Error);
  EXPECT_THROW(analyze_study({m}, apps, 41), Error);
  m.values.pop_back();
  EXPECT_THROW(analyze_study({m}, apps, 8), Error);
  StudyModel nan_rows = synthetic_model("n", 3, 1, 40);
  nan_rows.values[39] = nan_rows.values[79] = std::nan("");  // two rows lose their eigenvalue
  try {
    analyze_study({nan_rows}, apps, 8);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1 usable samples"), std::string::npos);
  }
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WriteStudyOutputs, WritesEveryTableAndPicture) {
  const std::vector<FemApplication> apps = {FemApplication::Elasticity, FemApplication::Stokes};
  const std::vector<StudyModel> models = {synthetic_model("cube grid", 20, 3, 42), synthetic_model("cube grid", 20, 4, 42)};
  const StudyAnalysis a = analyze_study(models, apps, 5);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("hxs_study_out_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_study_outputs(dir.string(), models, a, 1.5);
  for (const char* f : {"summary.json", "report.md", "correlation.csv", "clusters.csv", "correlation.svg", "dendrogram.svg",
                        "samples_cube_grid.csv", "samples_cube_grid_2.csv", "correlation_cube_grid_2.csv",
                        "parallel_coordinates_cube_grid.svg", "ranking_elasticity.svg", "ranking_stokes.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  const std::string json = read_text(dir / "summary.json");
  for (const char* key : {"\"samples\": 40", "\"metrics\": [\"min_diagonal\"", "\"max_eigen_elasticity\", \"min_eigen_elasticity\", "
                          "\"max_eigen_stokes\", \"min_eigen_stokes\"]", "\"correlation\": [", "\"clusters\": [[", "\"seconds\": 1.500"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  size_t rows = 0;
  for (size_t p = json.find("\"correlation\""); (p = json.find("\n    [", p + 1)) != std::string::npos;) ++rows;
  EXPECT_EQ(rows, 42u);
  const std::string svg = read_text(dir / "dendrogram.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const std::string csv = read_text(dir / "samples_cube_grid.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 21);  // header + 20 samples
  EXPECT_THROW(write_study_outputs((dir / "missing" / "deeper").string(), models, a, 0), Error);
  std::filesystem::remove_all(dir);
}

TEST(EvaluateSamples, RowsAreStatisticsThenEigenvaluesForAnyThreadCount) {
#if !HXS_HAVE_STUDY_SOLVERS
  GTEST_SKIP() << "built without Spectra";
#endif
  const HexMesh mesh = fixtures::grid(2, 2, 2, 0.1, 5);
  DatasetOptions d;
  d.alpha = 2;
  d.beta = 2;
  const PerturbedDataset ds = generate_perturbed_dataset(mesh, d);
  ASSERT_GT(ds.num_samples(), 1);
  SampleEvaluationOptions o;
  o.apps = parse_fem_applications("poisson,elasticity");
  std::vector<int64_t> ids = {0, ds.num_samples() - 1};
  o.threads = 1;
  const std::vector<double> one = evaluate_samples(ds, ids, o);
  o.threads = 2;
  EXPECT_EQ(evaluate_samples(ds, ids, o), one);
  ASSERT_EQ(one.size(), 2u * 42u);
  const HexMesh last = ds.sample_mesh(ids[1]);
  EXPECT_EQ(one[42 + 20], evaluate_mesh_quality(last).statistic(20));
  // Warm-started from the dataset's reference (FemEigenModel), within tolerance of a cold solve.
  const FemEigenvalues p = FemEigenModel(ds.reference_mesh(), FemApplication::Poisson, o.fem).eigenvalues(last);
  EXPECT_EQ(one[42 + 38], p.largest);
  EXPECT_EQ(one[42 + 39], p.smallest);
  const FemEigenvalues cold = fem_eigenvalues(last, FemApplication::Poisson, o.fem);
  EXPECT_NEAR(one[42 + 39], cold.smallest, 1e-8 * cold.smallest);
  EXPECT_GT(one[42 + 41], 0.0);
  EXPECT_THROW(evaluate_samples(ds, {ds.num_samples()}, o), Error);
}

TEST(EvaluateSamples, ApplicationLists) {
  EXPECT_EQ(parse_fem_applications("stokes,poisson"), (std::vector<FemApplication>{FemApplication::Stokes, FemApplication::Poisson}));
  EXPECT_THROW(parse_fem_applications(""), Error);
  EXPECT_THROW(parse_fem_applications("poisson,poisson"), Error);
  EXPECT_THROW(parse_fem_applications("heat"), Error);
  EXPECT_EQ(study_column_keys({FemApplication::Stokes}).back(), "min_eigen_stokes");
}

}  // namespace
}  // namespace hxs
