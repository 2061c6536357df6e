// SPDX-License-Identifier: BSD-3-Clause
// The foldover-free energy: its value at the ideal cube and its gradient against central
// differences.
#include "optimize/hex_foldover_free_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "fixtures/mesh_fixtures.hpp"

namespace hxs {
namespace {

// Within 4 ulp of 1/cbrt over the whole normal range the energy meets (χ² from 1e-300 to 1e300),
// and the library's cbrt outside it.
TEST(InverseCubeRoot, MatchesTheLibraryCubeRootToAFewUlp) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = std::pow(10.0, exponent(rng));
    const double expected = 1.0 / std::cbrt(x);
    worst = std::max(worst, std::abs(inverse_cube_root(x) - expected) / expected);
  }
  EXPECT_LT(worst, 4 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(inverse_cube_root(8.0), 0.5);
  EXPECT_EQ(inverse_cube_root(0.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(inverse_cube_root(1e-310), 1.0 / std::cbrt(1e-310));
  EXPECT_TRUE(std::isnan(inverse_cube_root(std::nan(""))));
}

TEST(HexFoldoverFreeEnergy, UnitCubeOfReferenceSizeOneIsAtTheMinimumValue) {
  const HexMesh cube = fixtures::unit_cube();
  const HexFoldoverFreeEnergy energy(cube.hexes(), cube.num_vertices(), {1.0}, 0.5, 1);
  const auto value = energy.evaluate(cube.coordinates(), 1e-12, nullptr);
  // Every corner: (1-θ)·3 + θ·2 = 5/2.
  EXPECT_NEAR(value.energy, 2.5, 1e-9);
  EXPECT_NEAR(value.min_det, 1.0, 1e-12);
  EXPECT_EQ(value.inverted_corners, 0);
}

TEST(HexFoldoverFreeEnergy, GradientMatchesCentralDifferences) {
  const HexMesh grid = fixtures::grid(3, 2, 2, 0.25, 5);
  const std::vector<double> sizes(static_cast<size_t>(grid.num_hexes()), 1.0);
  const HexFoldoverFreeEnergy energy(grid.hexes(), grid.num_vertices(), sizes, 0.4, 1);
  const double eps = 0.05;
  std::vector<double> x = grid.coordinates();
  std::vector<double> gradient;
  energy.evaluate(x, eps, &gradient);
  const double step = 1e-6;
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double keep = x[i];
    x[i] = keep + step;
    const double up = energy.evaluate(x, eps, nullptr).energy;
    x[i] = keep - step;
    const double down = energy.evaluate(x, eps, nullptr).energy;
    x[i] = keep;
    worst = std::max(worst, std::abs((up - down) / (2 * step) - gradient[i]) / std::max(1.0, std::abs(gradient[i])));
  }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace
}  // namespace hxs
