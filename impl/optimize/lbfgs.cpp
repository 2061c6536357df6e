// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/lbfgs.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace hxs {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double x : a) m = std::max(m, std::abs(x));
  return m;
}

}  // namespace

LbfgsResult minimize_lbfgs(const std::function<double(const std::vector<double>& x, std::vector<double>& gradient)>& evaluate,
                           std::vector<double>& x, const LbfgsOptions& options) {
  const size_t n = x.size();
  LbfgsResult result;
  std::vector<double> g(n), g_new(n), d(n), x_new(n);
  double f = evaluate(x, g);
  ++result.evaluations;
  result.value = f;
  if (!std::isfinite(f) || n == 0) return result;
  struct Pair {
    std::vector<double> s, y;
    double rho;
  };
  std::deque<Pair> pairs;
  std::vector<double> alpha(static_cast<size_t>(std::max(options.history, 1)));
  for (int iter = 0; iter < options.max_iterations; ++iter) {
    if (max_abs(g) < options.gradient_tolerance) {
      result.converged = true;
      break;
    }
    // Two-loop recursion: d = -H g.
    for (size_t i = 0; i < n; ++i) d[i] = -g[i];
    for (size_t k = pairs.size(); k-- > 0;) {
      alpha[k] = pairs[k].rho * dot(pairs[k].s, d);
      for (size_t i = 0; i < n; ++i) d[i] -= alpha[k] * pairs[k].y[i];
    }
    double gamma = 1.0;
    if (!pairs.empty()) gamma = dot(pairs.back().s, pairs.back().y) / dot(pairs.back().y, pairs.back().y);
    else gamma = 1.0 / std::max(max_abs(g), 1e-300);  // first step: move the largest component by about 1
    for (size_t i = 0; i < n; ++i) d[i] *= gamma;
    for (size_t k = 0; k < pairs.size(); ++k) {
      const double beta = pairs[k].rho * dot(pairs[k].y, d);
      for (size_t i = 0; i < n; ++i) d[i] += (alpha[k] - beta) * pairs[k].s[i];
    }
    double slope = dot(g, d);
    if (!(slope < 0)) {  // not a descent direction: restart from steepest descent
      pairs.clear();
      const double scale = 1.0 / std::max(max_abs(g), 1e-300);
      for (size_t i = 0; i < n; ++i) d[i] = -g[i] * scale;
      slope = dot(g, d);
      if (!(slope < 0)) break;
    }
    // Backtracking Armijo line search.
    double t = 1.0, f_new = f;
    bool accepted = false;
    for (int ls = 0; ls < options.max_line_search_steps; ++ls) {
      for (size_t i = 0; i < n; ++i) x_new[i] = x[i] + t * d[i];
      f_new = evaluate(x_new, g_new);
      ++result.evaluations;
      if (std::isfinite(f_new) && f_new <= f + 1e-4 * t * slope) {
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    ++result.iterations;
    if (!accepted) {
      if (pairs.empty()) break;  // even steepest descent cannot move: a (numerical) minimum
      pairs.clear();
      continue;
    }
    Pair p{std::vector<double>(n), std::vector<double>(n), 0.0};
    for (size_t i = 0; i < n; ++i) p.s[i] = x_new[i] - x[i], p.y[i] = g_new[i] - g[i];
    const double sy = dot(p.s, p.y);
    const double decrease = f - f_new;
    x.swap(x_new);
    g.swap(g_new);
    f = f_new;
    result.value = f;
    if (sy > 1e-16 * std::sqrt(dot(p.s, p.s) * dot(p.y, p.y))) {
      p.rho = 1.0 / sy;
      pairs.push_back(std::move(p));
      if (static_cast<int>(pairs.size()) > options.history) pairs.pop_front();
    }
    if (options.after_iteration && options.after_iteration(result.iterations, f)) break;
    if (decrease <= options.relative_decrease * std::abs(f)) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace hxs
