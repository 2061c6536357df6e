// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

namespace hxs {

struct LbfgsOptions {
  int history = 10;             ///< correction pairs kept
  int max_iterations = 300;     ///< bound on iterations (each takes ≥ 1 evaluation)
  double gradient_tolerance = 1e-6;  ///< stop when max |g_i| falls below this
  double relative_decrease = 1e-10;  ///< stop when an iteration lowers f by less than this · |f|
  int max_line_search_steps = 40;    ///< halvings per line search
  /// Called after every iteration with (iteration, f); returning true stops early (the point
  /// reached is kept). Use it for time limits and cancellation.
  std::function<bool(int iteration, double value)> after_iteration;
};

struct LbfgsResult {
  double value = 0;
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;  ///< a tolerance was met (not the iteration bound or a stop request)
};

/// Limited-memory BFGS (Nocedal & Wright, Alg. 7.4 two-loop recursion) with a backtracking
/// Armijo line search that also rejects non-finite values, so barrier-like energies (which
/// blow up near inversion) are never stepped across. Pairs failing the curvature condition
/// s·y > 0 are skipped. `evaluate(x, gradient)` returns f(x) and fills the gradient (same size
/// as x). Deterministic: the same evaluations in the same order for the same input.
/// Written here rather than taken from Ceres so the core library carries no solver runtime and
/// cancellation reaches inside every line search.
LbfgsResult minimize_lbfgs(const std::function<double(const std::vector<double>& x, std::vector<double>& gradient)>& evaluate,
                           std::vector<double>& x, const LbfgsOptions& options);

}  // namespace hxs
