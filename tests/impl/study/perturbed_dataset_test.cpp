// SPDX-License-Identifier: BSD-3-Clause
#include "study/perturbed_dataset.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/quality_statistic.hpp"
#include "study/write_perturbed_dataset.hpp"

#include <filesystem>
#include <fstream>

namespace hxs {
namespace {

DatasetOptions small_options(int threads) {
  DatasetOptions o;
  o.alpha = 4;
  o.beta = 3;
  o.seed = 11;
  o.threads = threads;
  return o;
}

TEST(PerturbedDataset, ControlsElevenMinimumAndTenAverageStatistics) {
  ASSERT_EQ(controlled_minimum_statistics().size(), 11u);
  ASSERT_EQ(controlled_average_statistics().size(), 10u);
  for (int s : controlled_minimum_statistics()) EXPECT_EQ(quality_statistic_info(s).kind, StatisticKind::Minimum);
  for (int s : controlled_average_statistics()) {
    EXPECT_EQ(quality_statistic_info(s).kind, StatisticKind::Average);
    EXPECT_NE(quality_statistic_info(s).metric, HexMetric::Dimension);
  }
}

TEST(PerturbedDataset, SamplesHitTheirSubRangesAndStayValid) {
  const HexMesh mesh = fixtures::grid(3, 3, 3, 0.1, 3);
  const DatasetOptions options = small_options(2);
  const PerturbedDataset d = generate_perturbed_dataset(mesh, options);
  const QualityReport q0 = evaluate_mesh_quality(mesh);
  int64_t level1 = 0, level2 = 0;
  for (int64_t i = 0; i < d.num_samples(); ++i) {
    const DatasetSample& s = d.samples[static_cast<size_t>(i)];
    const HexMesh m = d.sample_mesh(i);
    EXPECT_EQ(m.hexes(), mesh.hexes());
    const QualityReport q = evaluate_mesh_quality(m);
    EXPECT_GT(q.statistic(20), 0.0) << "sample " << i << " has a non-positive scaled Jacobian";
    // The controlled statistic lies in its sub-range of [lower bound, value on the parent].
    const double lb = hex_metric_info(quality_statistic_info(s.statistic).metric).table_bounds.lower;
    double top;
    int count;
    if (s.level == SampleLevel::Minimum) {
      ++level1;
      EXPECT_EQ(s.parent, -1);
      top = q0.statistic(s.statistic), count = options.alpha;
    } else {
      ++level2;
      ASSERT_GE(s.parent, 0);
      ASSERT_LT(s.parent, i);
      EXPECT_EQ(d.samples[static_cast<size_t>(s.parent)].level, SampleLevel::Minimum);
      top = evaluate_mesh_quality(d.sample_mesh(s.parent)).statistic(s.statistic), count = options.beta;
    }
    const double w = (top - lb) / count, v = q.statistic(s.statistic);
    EXPECT_GE(v, lb + s.sub_range * w - 1e-12) << "sample " << i;
    EXPECT_LE(v, lb + (s.sub_range + 1) * w + 1e-12) << "sample " << i;
  }
  EXPECT_GT(level1, 11);  // of at most 44 targets
  EXPECT_LE(level1, 44);
  EXPECT_GT(level2, level1);
  EXPECT_LE(level2, level1 * 30);
  EXPECT_EQ(static_cast<int64_t>(d.average_samples().size()), level2);
  EXPECT_EQ(d.coordinates.size(), static_cast<size_t>(d.num_samples() * 3 * mesh.num_vertices()));
}

TEST(PerturbedDataset, SameSeedSameBytesForAnyThreadCount) {
  const HexMesh mesh = fixtures::grid(3, 2, 2);
  const PerturbedDataset a = generate_perturbed_dataset(mesh, small_options(1));
  const PerturbedDataset b = generate_perturbed_dataset(mesh, small_options(2));
  ASSERT_GT(a.num_samples(), 0);
  EXPECT_EQ(a.coordinates, b.coordinates);
  ASSERT_EQ(a.num_samples(), b.num_samples());
  for (size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].statistic, b.samples[i].statistic);
    EXPECT_EQ(a.samples[i].parent, b.samples[i].parent);
  }
  DatasetOptions other = small_options(2);
  other.seed = 12;
  EXPECT_NE(generate_perturbed_dataset(mesh, other).coordinates, a.coordinates);
}

TEST(PerturbedDataset, BadOptionsAreRefused) {
  const HexMesh mesh = fixtures::grid(2, 2, 2);
  auto expect_invalid = [&](DatasetOptions o) {
    try {
      generate_perturbed_dataset(mesh, o);
      FAIL() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    }
  };
  DatasetOptions o;
  o.alpha = 0;
  expect_invalid(o);
  o = {};
  o.beta = -1;
  expect_invalid(o);
  o = {};
  o.noise = std::nan("");
  expect_invalid(o);
  o = {};
  o.max_trials = 0;
  expect_invalid(o);
  try {
    generate_perturbed_dataset(HexMesh(), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
  EXPECT_THROW(PerturbedDataset().sample_mesh(0), Error);
}

TEST(PerturbedDataset, CancelledByProgress) {
  DatasetOptions o = small_options(1);
  o.progress = Progress([](double, const char*) { return true; });
  try {
    generate_perturbed_dataset(fixtures::grid(2, 2, 2), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
}

TEST(PerturbedDataset, OneFileRoundTrip) {
  const PerturbedDataset d = generate_perturbed_dataset(fixtures::grid(2, 2, 1), small_options(2));
  const std::string path = (std::filesystem::temp_directory_path() / "hxs_dataset_roundtrip.hxsd").string();
  write_perturbed_dataset(path, d);
  const PerturbedDataset back = read_perturbed_dataset(path);
  EXPECT_EQ(back.coordinates, d.coordinates);
  EXPECT_EQ(back.hexes, d.hexes);
  ASSERT_EQ(back.num_samples(), d.num_samples());
  EXPECT_EQ(back.samples.back().parent, d.samples.back().parent);
  // The body is raw little-endian: 8 bytes per id and per coordinate after the header.
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t body = bytes.find("\nbinary\n") + 8;
  ASSERT_EQ(bytes.size() - body, 8 * (d.hexes.size() + d.coordinates.size()));
  int64_t first_id = 0;
  for (int b = 7; b >= 0; --b) first_id = (first_id << 8) | static_cast<unsigned char>(bytes[body + b]);
  EXPECT_EQ(first_id, d.hexes[0]);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 3);
  try {
    read_perturbed_dataset(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Format);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hxs
