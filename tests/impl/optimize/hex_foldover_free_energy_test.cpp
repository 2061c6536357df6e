// SPDX-License-Identifier: BSD-3-Clause
// The foldover-free energy: its value at the ideal cube and its gradient against central
// differences.
#include "optimize/hex_foldover_free_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fixtures/mesh_fixtures.hpp"

namespace hxs {
namespace {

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
