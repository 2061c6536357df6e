// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

namespace hxs {

/// The regularised elliptic energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray and
/// Sokolov, "Foldover-free maps in 50 lines of code" (SIGGRAPH 2021), on hexahedra: over the 8
/// corner tetrahedra of every hex (the corner and its three neighbours, right-handed, as the
/// scaled Jacobian takes them), with J the corner's edge matrix divided by the hex's
/// reference size h,
///   f(J) = (1-θ)·tr(JᵀJ)/χ(det J, ε)^(2/3) + θ·(det²J + 1)/χ(det J, ε),
///   χ(D, ε) = (D + sqrt(ε² + D²))/2.
/// For ε > 0 it is finite everywhere, so inverted corners can be untangled; as ε → 0 it becomes
/// a barrier against det J ≤ 0, and its minimum is the cube of edge h (f = 5/2 at θ = 1/2).
/// Evaluation is O(#hexes) and multi-threaded with a fixed chunking and ordered sums, so the
/// value and gradient are bit for bit the same for any thread count.
class HexFoldoverFreeEnergy {
 public:
  /// hexes: #hexes × 8 vertex ids (VTK order); hex_size: #hexes reference sizes (> 0).
  HexFoldoverFreeEnergy(const std::vector<int64_t>& hexes, int64_t num_vertices, std::vector<double> hex_size,
                        double theta, int threads);

  struct Value {
    double energy = 0;
    double min_det = 0;           ///< smallest corner det J
    int64_t inverted_corners = 0;  ///< corners with det J ≤ 0
  };
  /// Energy at x (3 per vertex) for regularisation eps; with `gradient`, also ∂E/∂x (3 per
  /// vertex). Not safe to call concurrently on one object (it reuses a scratch buffer).
  Value evaluate(const std::vector<double>& x, double eps, std::vector<double>* gradient) const;

  int64_t num_hexes() const { return static_cast<int64_t>(size_.size()); }

 private:
  const std::vector<int64_t>& hexes_;
  int64_t num_vertices_;
  std::vector<double> size_;
  double theta_;
  int threads_;
  std::vector<int64_t> incidence_offsets_;  ///< per vertex, into incidence_
  std::vector<int64_t> incidence_;          ///< 8·hex + corner, ascending per vertex
  mutable std::vector<double> hex_gradient_;  ///< 24 per hex
};

/// χ(D, ε), computed without cancellation for D < 0.
double regularised_determinant(double det, double eps);

/// x^(-1/3) for x > 0, within a few ulp of 1/std::cbrt(x): a bit-level first guess refined by
/// five division-free Newton steps. The energy needs χ^(-2/3) for every corner tetrahedron, and
/// glibc's cbrt (with its frexp/ldexp calls) cost as much as the rest of the evaluation.
/// Outside the normal range (0, subnormal, huge, inf, NaN) it falls back to 1/std::cbrt.
double inverse_cube_root(double x);

}  // namespace hxs
