// SPDX-License-Identifier: BSD-3-Clause
#include "study/hex_statistics_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "core/hex_topology.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/quality_statistic.hpp"

namespace hxs {
namespace {

uint64_t bits(double v) {
  uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The tracker's statistics must be the full evaluation's to the bit (NaN and -0 included).
void expect_same_bits(const HexStatisticsTracker& t, const std::vector<double>& xyz, const HexMesh& mesh,
                      const std::string& where) {
  const QualityReport full = evaluate_mesh_quality(HexMesh(xyz, mesh.hexes()));
  for (int i = 0; i < kNumQualityStatistics; ++i)
    ASSERT_EQ(bits(t.statistics()[static_cast<size_t>(i)]), bits(full.statistic(i)))
        << where << ": " << quality_statistic_info(i).key << " tracked " << t.statistics()[static_cast<size_t>(i)]
        << " full " << full.statistic(i);
}

// 17 × 17 × 15 = 4335 hexes: two quality chunks, the second ending in a partial block, so the
// sums' chunk, lane and tail order all matter.
HexMesh test_mesh() { return fixtures::grid(17, 17, 15, 0.15, 7); }

void move_vertex(std::vector<double>& xyz, int64_t v, double r, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-r, r);
  for (int c = 0; c < 3; ++c) xyz[static_cast<size_t>(3 * v + c)] += d(rng);
}

TEST(HexStatisticsTracker, ResetEqualsFullEvaluation) {
  const HexMesh mesh = test_mesh();
  ASSERT_GT(mesh.num_hexes(), kQualityChunkHexes);
  ASSERT_NE(mesh.num_hexes() % kHexBlockLanes, 0);
  HexStatisticsTracker t(mesh);
  t.reset(mesh.coordinates());
  expect_same_bits(t, mesh.coordinates(), mesh, "reset");
}

TEST(HexStatisticsTracker, RandomMoveSequencesWithReverts) {
  const HexMesh mesh = test_mesh();
  std::mt19937_64 rng(3);
  HexStatisticsTracker t(mesh);
  std::vector<double> xyz = mesh.coordinates(), previous;
  t.reset(xyz);
  int reverted = 0;
  for (int step = 0; step < 60; ++step) {
    previous = xyz;
    std::vector<int64_t> moved;
    if (step % 3 != 2) {
      // Level 1: the corners of one hex; now and then far enough to invert or flatten it.
      const HexId h(static_cast<int64_t>(rng() % static_cast<uint64_t>(mesh.num_hexes())));
      const double r = step % 5 == 0 ? 1.5 : 0.1;
      for (int a = 0; a < 8; ++a) moved.push_back(mesh.hex_vertex(h, a).value());
      for (int64_t v : moved) move_vertex(xyz, v, r, rng);
    } else {
      // Level 2: a random third of all vertices.
      for (int64_t v = 0; v < mesh.num_vertices(); ++v)
        if (rng() % 3 == 0) moved.push_back(v), move_vertex(xyz, v, 0.05, rng);
    }
    t.update(xyz, moved);
    expect_same_bits(t, xyz, mesh, "step " + std::to_string(step));
    if (rng() % 2 == 0) {
      t.revert();
      xyz = previous;
      ++reverted;
      expect_same_bits(t, xyz, mesh, "revert of step " + std::to_string(step));
    }
  }
  EXPECT_GT(reverted, 10);
  EXPECT_THROW(HexStatisticsTracker(mesh).revert(), Error);
}

TEST(HexStatisticsTracker, ValuesHandedInByTheCallerAreUsed) {
  // As the level-2 inversion checks do: after each vertex move the kernel's values of its
  // hexes go to the tracker (another reference determinant, which must not matter); one hex
  // of each vertex is withdrawn instead and must be evaluated by end_update().
  const HexMesh mesh = test_mesh();
  const HexTopology& topo = mesh.topology();
  std::mt19937_64 rng(5);
  HexStatisticsTracker t(mesh);
  std::vector<double> xyz = mesh.coordinates();
  t.reset(xyz);
  for (int step = 0; step < 6; ++step) {
    const std::vector<double> previous = xyz;
    std::vector<int64_t> moved;
    t.begin_update(step % 2 == 0);
    for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
      if (rng() % 4 != 0) continue;
      move_vertex(xyz, v, 0.05, rng);
      moved.push_back(v);
      const auto hexes = topo.vertex_hexes(VertexId(v));
      HexCornerBlock block;
      HexValueBlock out;
      for (size_t first = 0; first < hexes.size(); first += kHexBlockLanes) {
        const size_t count = std::min<size_t>(kHexBlockLanes, hexes.size() - first);
        for (size_t l = 0; l < kHexBlockLanes; ++l)
          for (int c = 0; c < 8; ++c) {
            const int64_t w = mesh.hex_vertex(hexes[first + (l < count ? l : 0)], c).value();
            block.x[c][l] = xyz[static_cast<size_t>(3 * w)];
            block.y[c][l] = xyz[static_cast<size_t>(3 * w + 1)];
            block.z[c][l] = xyz[static_cast<size_t>(3 * w + 2)];
          }
        evaluate_hex_block(block, verdict_reference_determinant(0.7), out);
        for (size_t l = 0; l < count; ++l) t.set_hex(hexes[first + l].value(), out, static_cast<int>(l));
      }
      t.forget_hex(hexes[0].value());
    }
    t.end_update(xyz, moved);
    expect_same_bits(t, xyz, mesh, "handed-in step " + std::to_string(step));
    if (step % 3 == 1) {
      t.revert();
      xyz = previous;
      expect_same_bits(t, xyz, mesh, "revert of handed-in step " + std::to_string(step));
    }
  }
}

TEST(HexStatisticsTracker, CoordinatesOutsideTheScalingWindow) {
  // A mesh 2^-40 in size is evaluated in scaled coordinates by evaluate_mesh_quality(); the
  // tracker defers to it, and picks up per hex again once back inside the window.
  const HexMesh mesh = fixtures::grid(4, 3, 3, 0.2, 2);
  std::vector<double> tiny = mesh.coordinates();
  for (double& c : tiny) c = std::ldexp(c, -40);
  HexStatisticsTracker t(mesh);
  t.reset(tiny);
  expect_same_bits(t, tiny, mesh, "tiny reset");
  std::vector<double> xyz = mesh.coordinates();
  std::vector<int64_t> moved = {5};
  xyz[15] += 0.05;
  t.update(xyz, moved);  // every hex changed, though only vertex 5 is named
  expect_same_bits(t, xyz, mesh, "back to unit size");
  t.revert();
  expect_same_bits(t, tiny, mesh, "revert to tiny");
  t.update(xyz, moved);
  expect_same_bits(t, xyz, mesh, "unit size again");
  std::vector<double> tiny2 = tiny;
  tiny2[15] = std::ldexp(xyz[15], -40);
  t.update(tiny2, moved);
  expect_same_bits(t, tiny2, mesh, "tiny again");
}

}  // namespace
}  // namespace hxs
