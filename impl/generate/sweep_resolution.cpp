// SPDX-License-Identifier: BSD-3-Clause
#include "generate/sweep_resolution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

int64_t find_root(std::vector<int64_t>& parent, int64_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::vector<std::array<int64_t, 2>> solve_sweep_resolution(const SweepGraph& graph,
                                                          const std::vector<JunctionFrame>& frames,
                                                          const std::vector<std::array<double, 2>>& desired) {
  const int64_t nt = static_cast<int64_t>(graph.tubes.size());
  // Variable 2t + a: tube t's count along its own sides a (0: sides 0/2, 1: sides 1/3).
  auto var = [](int64_t tube, int rotation, int frame_axis) { return 2 * tube + ((frame_axis + rotation) % 2); };
  std::vector<int64_t> parent(static_cast<size_t>(2 * nt));
  std::iota(parent.begin(), parent.end(), 0);
  struct Sum {
    int64_t whole, a, b;
  };
  std::vector<Sum> sums;
  for (size_t id = 0; id < graph.junctions.size(); ++id) {
    const JunctionFrame& f = frames[id];
    const int64_t w = graph.junctions[id].whole;
    const int64_t across[3] = {var(w, f.whole_rotation, 1), var(f.part[0], f.part_rotation[0], 1),
                               var(f.part[1], f.part_rotation[1], 1)};
    for (int k = 1; k < 3; ++k) {
      const int64_t x = find_root(parent, across[0]), y = find_root(parent, across[k]);
      if (x != y) parent[std::max(x, y)] = std::min(x, y);
    }
    sums.push_back({var(w, f.whole_rotation, 0), var(f.part[0], f.part_rotation[0], 0), var(f.part[1], f.part_rotation[1], 0)});
  }
  const int64_t nvar = 2 * nt;
  std::vector<double> want(static_cast<size_t>(nvar), 0.0), weight(static_cast<size_t>(nvar), 0.0);
  for (int64_t v = 0; v < nvar; ++v) {
    const int64_t r = find_root(parent, v);
    want[r] += desired[v / 2][v % 2], weight[r] += 1;
  }
  for (Sum& s : sums) {
    s.whole = find_root(parent, s.whole), s.a = find_root(parent, s.a), s.b = find_root(parent, s.b);
    if (s.whole == s.a || s.whole == s.b)
      throw Error(ErrorCode::Unsupported, "the sweep's junctions ask a tube to be as wide as a part of itself; try other extrema");
  }
  std::vector<uint8_t> is_whole(static_cast<size_t>(nvar), 0);
  for (const Sum& s : sums) is_whole[s.whole] = 1;
  std::vector<int64_t> value(static_cast<size_t>(nvar), 0);  // 0 = not yet fixed
  auto fix = [&](int64_t r) { value[r] = std::max<int64_t>(1, std::llround(want[r] / weight[r])); };
  const auto contradiction = [] {
    return Error(ErrorCode::Unsupported, "the sweep's junctions need contradictory cell counts; try other extrema");
  };
  // Each step fixes at least one class, so 2 · #variables steps suffice.
  for (int64_t step = 0; step <= 2 * nvar; ++step) {
    bool changed = false;
    for (const Sum& s : sums) {
      int64_t &w = value[s.whole], &a = value[s.a], &b = value[s.b];
      if (a && b && !w) w = a + b, changed = true;
      else if (w && a && !b) {
        if (w - a < 1) throw contradiction();
        b = w - a, changed = true;
      } else if (w && b && !a) {
        if (w - b < 1) throw contradiction();
        a = w - b, changed = true;
      }
    }
    if (changed) continue;
    int64_t pick = -1;
    for (int64_t r = 0; r < nvar && pick < 0; ++r)
      if (find_root(parent, r) == r && !value[r] && !is_whole[r]) pick = r;
    for (int64_t r = 0; r < nvar && pick < 0; ++r)
      if (find_root(parent, r) == r && !value[r]) pick = r;
    if (pick < 0) break;
    fix(pick);
  }
  for (const Sum& s : sums)
    if (value[s.whole] != value[s.a] + value[s.b]) throw contradiction();
  std::vector<std::array<int64_t, 2>> counts(static_cast<size_t>(nt));
  for (int64_t t = 0; t < nt; ++t)
    for (int a = 0; a < 2; ++a) counts[t][a] = value[find_root(parent, 2 * t + a)];
  return counts;
}

}  // namespace hxs
