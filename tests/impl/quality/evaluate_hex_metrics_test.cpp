// SPDX-License-Identifier: BSD-3-Clause
// Metric tables with closed-form expectations (unit cube, boxes, pure shear, degenerate and
// inverted hexes under Verdict's conventions) and invariance checks. The VTK oracle tests are
// in vtk_verdict_oracle_test.cpp.
#include "quality/evaluate_hex_metrics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/hex_reference.hpp"

namespace hxs {
namespace {

using M = HexMetric;
constexpr int kN = kNumHexMetrics;
constexpr double kHuge = kVerdictHuge;

HexCorners unit_cube() {
  HexCorners c;
  for (int k = 0; k < 8; ++k)
    for (int d = 0; d < 3; ++d) c[k][d] = hex_ref::kCornerUvw[k][d];
  return c;
}

// The unit cube mapped by x -> J x.
HexCorners affine(const double (&j)[3][3]) {
  HexCorners c = unit_cube(), out;
  for (int k = 0; k < 8; ++k)
    for (int r = 0; r < 3; ++r) out[k][r] = j[r][0] * c[k][0] + j[r][1] * c[k][1] + j[r][2] * c[k][2];
  return out;
}

HexCorners box(double a, double b, double c) {
  const double j[3][3] = {{a, 0, 0}, {0, b, 0}, {0, 0, c}};
  return affine(j);
}

HexCorners sheared(double s) {
  const double j[3][3] = {{1, s, 0}, {0, 1, 0}, {0, 0, 1}};
  return affine(j);
}

struct MetricCase {
  std::string name;
  HexCorners corners;
  double reference_volume;
  std::array<double, kN> want;  // NaN: no closed form asserted
};

void expect_case(const MetricCase& c) {
  const HexMetricValues got = evaluate_hex_metrics(c.corners, c.reference_volume);
  for (int m = 0; m < kN; ++m) {
    const double want = c.want[static_cast<size_t>(m)];
    if (std::isnan(want)) continue;
    EXPECT_NEAR(got.value[static_cast<size_t>(m)], want, 1e-12 + 1e-12 * std::fabs(want))
        << c.name << ": " << hex_metric_info(static_cast<M>(m)).name;
  }
}

// Closed forms for an a x b x c box with reference volume v0 (derivations in the comments).
std::array<double, kN> box_values(double a, double b, double c, double v0) {
  const double v = a * b * c, l2 = a * a + b * b + c * c;
  const double areas2 = a * a * b * b + b * b * c * c + c * c * a * a;
  const double lo = std::fmin(a, std::fmin(b, c)), hi = std::fmax(a, std::fmax(b, c));
  // Verdict weighs the reference by the cube of pow(v0, 0.33333333333), not by v0 itself
  // (1.1e-9 relative at v0 = 1e-24); the expectation follows Verdict.
  const double s = std::pow(v0, 0.33333333333), w0 = s * s * s;
  const double tau = std::fmin(v / w0, w0 / v), size = tau * tau;
  const double shape = 3 * std::cbrt(v * v) / l2;
  std::array<double, kN> w{};
  w[int(M::Diagonal)] = 1;                       // all diagonals equal
  w[int(M::Dimension)] = v / std::sqrt(areas2);  // V / (2 |grad V|), |dV/dx_i| = bc/4 ...
  w[int(M::Distortion)] = 1;                     // constant Jacobian
  w[int(M::EdgeRatio)] = hi / lo;
  w[int(M::Jacobian)] = v;
  w[int(M::MaxEdgeRatio)] = hi / lo;                              // principal axes 4a, 4b, 4c
  w[int(M::AspectFrobenius)] = std::sqrt(l2 * areas2) / (3 * v);  // |J|_F |adj J|_F / (3 det J)
  w[int(M::MeanAspectFrobenius)] = w[int(M::AspectFrobenius)];
  w[int(M::Oddy)] = (a * a * a * a + b * b * b * b + c * c * c * c - l2 * l2 / 3) / std::pow(v, 4.0 / 3.0);
  w[int(M::RelativeSizeSquared)] = size;
  w[int(M::ScaledJacobian)] = 1;
  w[int(M::Shape)] = shape;
  w[int(M::ShapeAndSize)] = shape * size;
  w[int(M::Shear)] = 1;
  w[int(M::ShearAndSize)] = size;
  w[int(M::Skew)] = 0;
  w[int(M::Stretch)] = std::sqrt(3.0) * lo / std::sqrt(l2);
  w[int(M::Taper)] = 0;
  w[int(M::Volume)] = v;
  return w;
}

// Closed forms for the unit cube sheared by x += s y (an affine map with det 1: every corner
// sees edges a = (1,0,0), b = (s,1,0), c = (0,0,1)).
std::array<double, kN> shear_values(double s) {
  const double r = std::sqrt(1 + s * s);
  std::array<double, kN> w{};
  w[int(M::Diagonal)] = std::sqrt(((1 - s) * (1 - s) + 2) / ((1 + s) * (1 + s) + 2));
  w[int(M::Dimension)] = 1 / std::sqrt(3 + s * s);  // sum |dV/dp_i|^2 = (|BxC|^2+|CxA|^2+|AxB|^2)/2
  w[int(M::Distortion)] = 1;
  w[int(M::EdgeRatio)] = r;
  w[int(M::Jacobian)] = 1;
  w[int(M::MaxEdgeRatio)] = r;
  w[int(M::AspectFrobenius)] = 1 + s * s / 3;  // |J|_F^2 = |adj J|_F^2 = 3 + s^2
  w[int(M::MeanAspectFrobenius)] = 1 + s * s / 3;
  w[int(M::Oddy)] = 2 * s * s + 2 * s * s * s * s / 3;  // |G|^2 - tr(G)^2/3, G = J^T J
  w[int(M::RelativeSizeSquared)] = 1;
  w[int(M::ScaledJacobian)] = 1 / r;
  w[int(M::Shape)] = 3 / (3 + s * s);
  w[int(M::ShapeAndSize)] = 3 / (3 + s * s);
  w[int(M::Shear)] = 1 / r;
  w[int(M::ShearAndSize)] = 1 / r;
  w[int(M::Skew)] = s / r;
  w[int(M::Stretch)] = std::sqrt(3.0) / std::sqrt((1 + s) * (1 + s) + 2);
  w[int(M::Taper)] = 0;
  w[int(M::Volume)] = 1;
  return w;
}

TEST(EvaluateHexMetrics, UnitCubeHasEveryMetricsUnitCubeValue) {
  const HexMetricValues got = evaluate_hex_metrics(unit_cube(), 1.0);
  for (int m = 0; m < kN; ++m) {
    const HexMetricInfo& info = hex_metric_info(static_cast<M>(m));
    EXPECT_NEAR(got.value[static_cast<size_t>(m)], info.unit_cube_value, 1e-15) << info.name;
  }
  EXPECT_FALSE(got.frobenius_sentinel);
}

TEST(EvaluateHexMetrics, ClosedFormTable) {
  const std::vector<MetricCase> cases = {
      {"unit cube", unit_cube(), 1.0, box_values(1, 1, 1, 1)},
      {"unit cube, reference 8", unit_cube(), 8.0, box_values(1, 1, 1, 8)},
      {"box 1x2x3", box(1, 2, 3), 6.0, box_values(1, 2, 3, 6)},
      {"box 1x2x3, reference 2", box(1, 2, 3), 2.0, box_values(1, 2, 3, 2)},
      {"flat box 5x5x0.01", box(5, 5, 0.01), 1.0, box_values(5, 5, 0.01, 1)},
      {"cube scaled 1e-8", box(1e-8, 1e-8, 1e-8), 1e-24, box_values(1e-8, 1e-8, 1e-8, 1e-24)},
      {"cube scaled 1e8", box(1e8, 1e8, 1e8), 1e24, box_values(1e8, 1e8, 1e8, 1e24)},
      {"shear 0.25", sheared(0.25), 1.0, shear_values(0.25)},
      {"shear 1", sheared(1.0), 1.0, shear_values(1.0)},
      {"shear 3", sheared(3.0), 1.0, shear_values(3.0)},
  };
  for (const MetricCase& c : cases) expect_case(c);
}

TEST(EvaluateHexMetrics, DegenerateAndInvertedHexesGetVerdictsConventions) {
  const double nan = std::nan("");
  auto row = [&](std::initializer_list<std::pair<M, double>> values) {
    std::array<double, kN> w;
    w.fill(nan);
    for (const auto& [m, v] : values) w[static_cast<size_t>(m)] = v;
    return w;
  };
  HexCorners collapsed = unit_cube();
  collapsed[6] = collapsed[2];  // edge 2-6 of length 0; corners 2 and 6 get det 0
  HexCorners inverted = unit_cube();
  for (int k = 0; k < 4; ++k) std::swap(inverted[k], inverted[k + 4]);  // every det = -1
  HexCorners point = unit_cube();
  for (auto& p : point) p = {0.5, 0.5, 0.5};
  HexCorners flat = unit_cube();
  for (int k = 4; k < 8; ++k) flat[k][2] = 0;  // top on bottom: zero volume

  const std::vector<MetricCase> cases = {
      {"collapsed edge", collapsed, 1.0,
       row({{M::ScaledJacobian, kHuge},  // a zero-length edge: Verdict returns 1e30
            {M::Shear, 0},
            {M::ShearAndSize, 0},
            {M::Shape, 0},
            {M::ShapeAndSize, 0},
            {M::EdgeRatio, kHuge},
            {M::Stretch, 0},
            {M::Oddy, kHuge},
            {M::Jacobian, 0},
            {M::AspectFrobenius, kHuge / 3},
            {M::MeanAspectFrobenius, 2 * kHuge / 24}})},
      {"inverted", inverted, 1.0,
       row({{M::Volume, -1},
            {M::Jacobian, -1},
            {M::ScaledJacobian, -1},
            {M::Shear, 0},
            {M::Shape, 0},
            {M::RelativeSizeSquared, 0},
            {M::ShapeAndSize, 0},
            {M::ShearAndSize, 0},
            {M::AspectFrobenius, kHuge / 3},
            {M::MeanAspectFrobenius, 8 * kHuge / 24},
            {M::Oddy, kHuge},
            {M::Distortion, 1},
            {M::Dimension, 1 / std::sqrt(3.0)},
            {M::Diagonal, 1},
            {M::EdgeRatio, 1},
            {M::Stretch, 1},
            {M::Skew, 0},
            {M::Taper, 0},
            {M::MaxEdgeRatio, 1}})},
      {"one point", point, 1.0,
       row({{M::ScaledJacobian, kHuge},
            {M::Skew, kHuge},
            {M::EdgeRatio, kHuge},
            {M::MaxEdgeRatio, kHuge},
            {M::Taper, kHuge},
            {M::Diagonal, kHuge},
            {M::Stretch, kHuge},
            {M::Oddy, kHuge},
            {M::Volume, 0},
            {M::Jacobian, 0},
            {M::Shear, 0},
            {M::Shape, 0},
            {M::RelativeSizeSquared, 0},
            {M::AspectFrobenius, kHuge / 3},
            {M::MeanAspectFrobenius, 8 * kHuge / 24}})},
      {"flat", flat, 1.0,
       row({{M::Volume, 0},
            {M::Jacobian, 0},
            {M::Shear, 0},
            {M::Shape, 0},
            {M::RelativeSizeSquared, 0},
            {M::ScaledJacobian, kHuge},
            {M::Oddy, kHuge},
            {M::EdgeRatio, kHuge},
            {M::MaxEdgeRatio, kHuge},
            {M::Skew, kHuge},
            {M::Stretch, 0}})},
      {"unit cube, reference 0", unit_cube(), 0.0,
       row({{M::RelativeSizeSquared, 0}, {M::ShapeAndSize, 0}, {M::ShearAndSize, 0}, {M::Shape, 1}})},
  };
  for (const MetricCase& c : cases) expect_case(c);

  // A point-hex has no volume gradient: Verdict's dimension and distortion divide 0 by 0.
  const HexMetricValues p = evaluate_hex_metrics(point, 1.0);
  EXPECT_TRUE(std::isnan(p.value[int(M::Dimension)]));
  EXPECT_TRUE(std::isnan(p.value[int(M::Distortion)]));
  EXPECT_TRUE(p.frobenius_sentinel);
  EXPECT_TRUE(evaluate_hex_metrics(collapsed, 1.0).frobenius_sentinel);
  EXPECT_TRUE(evaluate_hex_metrics(inverted, 1.0).frobenius_sentinel);
}

TEST(EvaluateHexMetrics, DegenerateValuesAreRecognised) {
  EXPECT_TRUE(is_degenerate_value(M::ScaledJacobian, kHuge, false));
  EXPECT_TRUE(is_degenerate_value(M::Jacobian, -kHuge, false));
  EXPECT_TRUE(is_degenerate_value(M::Dimension, std::nan(""), false));
  EXPECT_TRUE(is_degenerate_value(M::Distortion, -INFINITY, false));
  EXPECT_TRUE(is_degenerate_value(M::AspectFrobenius, kHuge / 3, true));
  EXPECT_TRUE(is_degenerate_value(M::MeanAspectFrobenius, 1.5, true));
  EXPECT_FALSE(is_degenerate_value(M::Oddy, 1.5, true));
  EXPECT_FALSE(is_degenerate_value(M::AspectFrobenius, 1.5, false));
  EXPECT_FALSE(is_degenerate_value(M::Shear, 0.0, false));
}

// -------------------------------------------------------------------------------------------
// Invariance

HexCorners perturbed_cube(std::mt19937_64& rng, double amount) {
  std::uniform_real_distribution<double> u(-amount, amount);
  HexCorners c = unit_cube();
  for (auto& p : c)
    for (double& x : p) x += u(rng);
  return c;
}

double tolerance(M m, double want, double length) {
  const int k = hex_metric_info(m).length_dimension;
  return 1e-12 * std::fmax(std::fabs(want), std::pow(length, k));
}

void expect_same_metrics(const HexMetricValues& got, const HexMetricValues& want, double length,
                         const std::string& what, bool size_metrics_too = true) {
  for (int m = 0; m < kN; ++m) {
    const M metric = static_cast<M>(m);
    if (!size_metrics_too &&
        (metric == M::RelativeSizeSquared || metric == M::ShapeAndSize || metric == M::ShearAndSize))
      continue;
    const double w = want.value[static_cast<size_t>(m)], g = got.value[static_cast<size_t>(m)];
    EXPECT_NEAR(g, w, tolerance(metric, w, length)) << what << ": " << hex_metric_info(metric).name;
  }
}

// The 24 rotations of the reference cube as corner relabelings: corner c of the rotated hex is
// corner perm[c] of the original (parametric (u,v,w) -> R (u,v,w) about the cube centre).
std::vector<std::array<int, 8>> cube_rotations() {
  auto corner_of = [](int u, int v, int w) {
    for (int c = 0; c < 8; ++c)
      if (hex_ref::kCornerUvw[c][0] == u && hex_ref::kCornerUvw[c][1] == v && hex_ref::kCornerUvw[c][2] == w) return c;
    return -1;
  };
  std::vector<std::array<int, 8>> out;
  const int axes[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& ax : axes)
    for (int flips = 0; flips < 8; ++flips) {
      // Signed permutation matrix; keep those with determinant +1.
      int m[3][3] = {};
      for (int r = 0; r < 3; ++r) m[r][ax[r]] = (flips >> r & 1) ? -1 : 1;
      const int det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      if (det != 1) continue;
      std::array<int, 8> perm;
      for (int c = 0; c < 8; ++c) {
        int q[3];
        for (int r = 0; r < 3; ++r) {
          int s = 0;  // rotate the centred corner (entries -1 or 1), then shift back
          for (int k = 0; k < 3; ++k) s += m[r][k] * (2 * hex_ref::kCornerUvw[c][k] - 1);
          q[r] = (s + 1) / 2;
        }
        perm[c] = corner_of(q[0], q[1], q[2]);
      }
      out.push_back(perm);
    }
  return out;
}

TEST(EvaluateHexMetrics, InvariantUnderTranslationRotationAndRelabelling) {
  std::mt19937_64 rng(7);
  const std::vector<std::array<int, 8>> rotations = cube_rotations();
  ASSERT_EQ(rotations.size(), 24u);
  for (int trial = 0; trial < 40; ++trial) {
    const HexCorners hex = perturbed_cube(rng, trial < 20 ? 0.2 : 0.45);
    const double ref = 0.9;
    const HexMetricValues base = evaluate_hex_metrics(hex, ref);

    HexCorners moved = hex;
    for (auto& p : moved) p = {p[0] + 12.5, p[1] - 7.25, p[2] + 3.0};
    expect_same_metrics(evaluate_hex_metrics(moved, ref), base, 1.0, "translated");

    const double a = 0.7, b = -1.1;  // rotation about z by a, then about x by b
    HexCorners turned = hex;
    for (auto& p : turned) {
      const double x = std::cos(a) * p[0] - std::sin(a) * p[1], y = std::sin(a) * p[0] + std::cos(a) * p[1];
      p = {x, std::cos(b) * y - std::sin(b) * p[2], std::sin(b) * y + std::cos(b) * p[2]};
    }
    expect_same_metrics(evaluate_hex_metrics(turned, ref), base, 1.0, "rotated");

    for (const auto& perm : rotations) {
      HexCorners relabelled;
      for (int c = 0; c < 8; ++c) relabelled[c] = hex[static_cast<size_t>(perm[c])];
      expect_same_metrics(evaluate_hex_metrics(relabelled, ref), base, 1.0, "relabelled");
    }
  }
}

TEST(EvaluateHexMetrics, ScaleFreeMetricsIgnoreScaleAndDimensionalOnesScaleAsLengthPowers) {
  std::mt19937_64 rng(11);
  for (double scale : {1e-8, 1e-3, 17.0, 1e8}) {
    for (int trial = 0; trial < 10; ++trial) {
      const HexCorners hex = perturbed_cube(rng, 0.3);
      HexCorners scaled = hex;
      for (auto& p : scaled)
        for (double& x : p) x *= scale;
      const HexMetricValues base = evaluate_hex_metrics(hex, 1.0);
      const HexMetricValues got = evaluate_hex_metrics(scaled, scale * scale * scale);
      for (int m = 0; m < kN; ++m) {
        const M metric = static_cast<M>(m);
        const double factor = std::pow(scale, hex_metric_info(metric).length_dimension);
        const double want = base.value[static_cast<size_t>(m)] * factor;
        double tol = 1e-12 * std::fmax(std::fabs(want), factor);
        // Verdict's reference weight pow(v0, 0.33333333333)^3 is v0^(1 - 3e-11): the size
        // metrics drift by up to 2 * 3e-11 * |ln v0| relative under scaling.
        if (metric == M::RelativeSizeSquared || metric == M::ShapeAndSize || metric == M::ShearAndSize)
          tol += 6e-11 * std::fabs(std::log(scale * scale * scale)) * std::fabs(want);
        EXPECT_NEAR(got.value[static_cast<size_t>(m)], want, tol)
            << "scale " << scale << ": " << hex_metric_info(metric).name;
      }
    }
  }
}

TEST(EvaluateHexMetrics, EdgeRatioIsLongestOverShortestOfAllTwelveEdges) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const HexCorners hex = perturbed_cube(rng, 0.35);
    double lo = INFINITY, hi = 0;
    for (const auto& e : hex_ref::kEdgeCorners) {
      const auto& p = hex[static_cast<size_t>(e[0])];
      const auto& q = hex[static_cast<size_t>(e[1])];
      const double l =
          std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
      lo = std::fmin(lo, l);
      hi = std::fmax(hi, l);
    }
    const double want = hi / lo;
    EXPECT_NEAR(evaluate_hex_metrics(hex, 1.0).value[int(M::EdgeRatio)], want, 1e-14 * want);
  }
}

}  // namespace
}  // namespace hxs
