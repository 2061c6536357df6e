// SPDX-License-Identifier: BSD-3-Clause
// The two-level perturbation dataset of dissertation §7.1.3 (Algorithm 4). From an input mesh
// H0, level 1 (Hmin) aims each of the 11 minimum statistics with a lower bound and ↑ trend
// (Table 3.1) at α even sub-ranges of [lower bound, its value on H0] by perturbing the
// vertices of one random hex; level 2 (Have) aims each of the 10 average statistics with a lower
// bound and ↑ trend at β sub-ranges of [lower bound, its value on the Hmin parent] by perturbing
// a random subset of the interior vertices. A target is sought with at most Imax trials: a
// trial adds a random vector |v| ≤ s to each chosen vertex (s starts at a fraction of the mean
// edge length); a result above the sub-range keeps the perturbed mesh and doubles s, one below
// it discards the trial and halves s.
//
// Never inverted or tangled: each vertex stays inside its bounding sphere (centre: its H0
// position, radius: half its shortest H0 edge, so no two vertices can cross) and a result is
// kept only if every statistic that was inside its Table 3.1 "Range?" bounds on H0 still is
// (in particular minimum scaled Jacobian and Jacobian > 0). Samples whose controlled statistics
// fall into the same sub-ranges as an earlier sample of the same level and parent are
// discarded. Connectivity, hex count and structure never change.
//
// Deterministic: every target draws from its own generator seeded by (seed, level, parent,
// statistic, sub-range), targets run in parallel and are collected in order, so the dataset
// is byte-identical for any thread count.
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/progress.hpp"

namespace hxs {

struct DatasetOptions {
  int alpha = 8;            ///< sub-ranges per minimum statistic, >= 1
  int beta = 8;             ///< sub-ranges per average statistic, >= 0 (0: level 1 only)
  int max_trials = 5;       ///< Imax
  double noise = 0.1;       ///< initial s as a fraction of the mean edge length, (0, 1]
  double vertex_fraction = 0.5;  ///< level 2: probability that an interior vertex moves, (0, 1]
  uint64_t seed = 1;
  int threads = 0;          ///< 0 = all hardware threads; the result does not depend on it
  Progress progress;
};

enum class SampleLevel : int { Minimum = 1, Average = 2 };

struct DatasetSample {
  SampleLevel level = SampleLevel::Minimum;
  int statistic = 0;    ///< the controlled Table 3.1 statistic (quality_statistic_info index)
  int sub_range = 0;    ///< 0 = lowest
  int64_t parent = -1;  ///< level 2: the index of its Hmin sample; level 1: -1 (H0)
};

/// Samples share one connectivity; each has one coordinate array (#vertices × 3).
struct PerturbedDataset {
  std::vector<int64_t> hexes;  ///< #hexes × 8, as the input
  int64_t num_vertices = 0;
  std::vector<double> coordinates;  ///< num_samples() × #vertices × 3
  std::vector<DatasetSample> samples;
  /// H0, the unperturbed input (#vertices × 3); empty for a dataset read from a file.
  std::vector<double> base_coordinates;

  int64_t num_samples() const { return static_cast<int64_t>(samples.size()); }
  int64_t num_hexes() const { return static_cast<int64_t>(hexes.size() / 8); }
  const double* sample_coordinates(int64_t sample) const;
  /// Throws Error(OutOfRange) for a sample outside [0, num_samples()).
  HexMesh sample_mesh(int64_t sample) const;
  /// The mesh every sample's FEM eigenvalues are warm-started and preconditioned from
  /// (FemEigenModel): H0 when known, else sample 0. Error(OutOfRange) for an empty dataset.
  HexMesh reference_mesh() const;
  /// The indices of the level-2 samples (Have), ascending.
  std::vector<int64_t> average_samples() const;
};

/// The 11 minimum statistics with a lower bound and ↑ trend (quality_statistic_info indices).
const std::vector<int>& controlled_minimum_statistics();
/// The 10 average statistics with a lower bound and ↑ trend. Table 3.1 lists 11 such (it
/// marks "mean dimension" ↑); the dissertation controls 10 (N_ave = 10), so the dimension —
/// a length, not a shape measure, whose maximum the table marks ↓ — is left out.
const std::vector<int>& controlled_average_statistics();

/// Throws Error(InvalidArgument) for options out of range or a mesh without hexes or with
/// a zero mean edge length, Error(Cancelled) from the progress callback.
PerturbedDataset generate_perturbed_dataset(const HexMesh& mesh, const DatasetOptions& options = {});

}  // namespace hxs
