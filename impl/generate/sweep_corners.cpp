// SPDX-License-Identifier: BSD-3-Clause
#include "generate/sweep_corners.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "generate/corner_chains.hpp"

namespace hxs {
namespace {

Eigen::Vector3d loop_point(const Slice& s, int64_t i) {
  const int64_t v = s.boundary()[static_cast<size_t>(i)];
  return Eigen::Vector3d(s.coordinates[3 * v], s.coordinates[3 * v + 1], s.coordinates[3 * v + 2]);
}

int64_t nearest_on_loop(const Slice& s, const Eigen::Vector3d& p) {
  int64_t best_i = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int64_t i = 0; i < static_cast<int64_t>(s.boundary().size()); ++i) {
    const double d = (loop_point(s, i) - p).squaredNorm();
    if (d < best) best = d, best_i = i;
  }
  return best_i;
}

// Distance from p to the nearest of (at most 256 of) a slice's boundary points.
double distance_to_loop(const Slice& s, const Eigen::Vector3d& p) {
  const size_t n = s.boundary().size(), stride = std::max<size_t>(1, n / 256);
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; i += stride) best = std::min(best, (loop_point(s, static_cast<int64_t>(i)) - p).squaredNorm());
  return std::sqrt(best);
}

// The side (0..3) of slice x, cut by `corners`, whose points lie nearest to slice y.
int facing_side(const Slice& x, const std::array<int64_t, 4>& corners, const Slice& y) {
  const int64_t m = static_cast<int64_t>(x.boundary().size());
  int best_side = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 4; ++j) {
    double sum = 0;
    int64_t count = 0;
    for (int64_t i = corners[j]; i != corners[(j + 1) % 4]; i = (i + 1) % m) sum += distance_to_loop(y, loop_point(x, i)), ++count;
    if (count > 0 && sum / double(count) < best) best = sum / double(count), best_side = j;
  }
  return best_side;
}

int mod4(int k) { return ((k % 4) + 4) % 4; }

}  // namespace

SliceRef junction_slice(const SweepGraph& graph, int64_t junction, int64_t tube) {
  const SweepTube& t = graph.tubes[tube];
  return t.end_junction == junction ? t.slices.back() : t.slices.front();
}

SweepCorners sweep_corners(const std::vector<std::vector<Slice>>& levels,
                           const std::vector<std::vector<SliceCorners>>& own, const SweepGraph& graph, double epsilon,
                           int64_t svdsa_iterations) {
  SweepCorners out;
  out.corners.resize(levels.size());
  for (size_t i = 0; i < levels.size(); ++i) out.corners[i].resize(levels[i].size());
  out.frames.resize(graph.junctions.size());
  auto slice = [&](const SliceRef& r) -> const Slice& { return levels[r.first][r.second]; };
  auto corners_of = [&](const SliceRef& r) -> std::array<int64_t, 4>& { return out.corners[r.first][r.second]; };
  const int64_t nt = static_cast<int64_t>(graph.tubes.size());
  std::vector<uint8_t> labelled(static_cast<size_t>(nt), 0);
  // Chains along tube t from one end (its first slice unless from_end), that end's corners given.
  auto label = [&](int64_t t, bool from_end, const std::array<int64_t, 4>& first) {
    std::vector<SliceRef> order = graph.tubes[t].slices;
    if (from_end) std::reverse(order.begin(), order.end());
    std::vector<const Slice*> chain;
    std::vector<SliceCorners> start;
    for (const SliceRef& r : order) chain.push_back(&slice(r)), start.push_back(own[r.first][r.second]);
    start[0].loop_index = first;
    const auto result = match_corner_chains(chain, start, epsilon, svdsa_iterations);
    for (size_t k = 0; k < order.size(); ++k) corners_of(order[k]) = result[k];
    labelled[t] = 1;
  };
  std::vector<int> whole_at(static_cast<size_t>(nt), 0);
  for (const auto& j : graph.junctions) ++whole_at[j.whole];
  // 1. Tubes that are no junction's whole: their own corners, from an end region if they have one.
  for (int64_t t = 0; t < nt; ++t) {
    if (whole_at[t]) continue;
    const SweepTube& tube = graph.tubes[t];
    const bool from_end = tube.start_junction >= 0 && tube.end_junction < 0;
    const SliceRef& r = from_end ? tube.slices.back() : tube.slices.front();
    label(t, from_end, own[r.first][r.second].loop_index);
  }
  // 2. Wholes from their parts, as soon as both parts are known; the chain runs away from there.
  std::vector<uint8_t> done(graph.junctions.size(), 0);
  for (size_t round = 0; round <= graph.junctions.size(); ++round) {
    bool progress = false;
    for (size_t id = 0; id < graph.junctions.size(); ++id) {
      const SweepJunction& j = graph.junctions[id];
      if (done[id] || labelled[j.whole] || !labelled[j.parts[0]] || !labelled[j.parts[1]]) continue;
      const SliceRef wr = junction_slice(graph, static_cast<int64_t>(id), j.whole);
      const SliceRef ar = junction_slice(graph, static_cast<int64_t>(id), j.parts[0]);
      const SliceRef br = junction_slice(graph, static_cast<int64_t>(id), j.parts[1]);
      const Slice &w = slice(wr), &a = slice(ar), &b = slice(br);
      JunctionFrame& f = out.frames[id];
      f.part = j.parts;
      const int64_t m = static_cast<int64_t>(w.boundary().size());
      // The whole's corners and split points for given part rotations, if they come out in
      // order around the whole (cost: how far they are from the parts' points they copy).
      auto derive = [&](int ra, int rb, std::array<int64_t, 4>& wc, double& cost) {
        auto std_corner = [&](int p, int k) {
          const SliceRef& r = p == 0 ? ar : br;
          return loop_point(slice(r), corners_of(r)[mod4(k + (p == 0 ? ra : rb))]);
        };
        const Eigen::Vector3d src[6] = {std_corner(0, 0), 0.5 * (std_corner(0, 1) + std_corner(1, 0)), std_corner(1, 1),
                                        std_corner(1, 2), 0.5 * (std_corner(0, 2) + std_corner(1, 3)), std_corner(0, 3)};
        std::array<int64_t, 6> ring{};
        cost = 0;
        for (int k = 0; k < 6; ++k) ring[k] = nearest_on_loop(w, src[k]), cost += (loop_point(w, ring[k]) - src[k]).norm();
        int64_t previous = 0;
        for (int k = 1; k < 6; ++k) {
          const int64_t step = ((ring[k] - ring[0]) % m + m) % m;
          if (step <= previous) return false;
          previous = step;
        }
        wc = {{ring[0], ring[2], ring[3], ring[5]}};
        return true;
      };
      // The parts' sides facing each other first; failing that, the cheapest rotations that work.
      std::array<int64_t, 4> wc{};
      double cost = 0;
      f.part_rotation[0] = mod4(facing_side(a, corners_of(ar), b) - 1);
      f.part_rotation[1] = mod4(facing_side(b, corners_of(br), a) - 3);
      bool found = derive(f.part_rotation[0], f.part_rotation[1], wc, cost);
      if (!found) {
        double best = std::numeric_limits<double>::infinity();
        for (int ra = 0; ra < 4; ++ra)
          for (int rb = 0; rb < 4; ++rb) {
            std::array<int64_t, 4> trial{};
            if (derive(ra, rb, trial, cost) && cost < best)
              best = cost, wc = trial, f.part_rotation = {{ra, rb}}, found = true;
          }
      }
      if (!found)
        throw Error(ErrorCode::Unsupported,
                    std::string("at the ") + (j.split ? "split" : "merge") + " between levels " + std::to_string(j.level) +
                        " and " + std::to_string(j.level + 1) +
                        " the two branches' corners give no valid corners for the single tube; try other extrema or "
                        "more slices");
      f.whole_rotation = 0;
      label(j.whole, graph.tubes[j.whole].end_junction == static_cast<int64_t>(id), wc);
      done[id] = 1;
      progress = true;
    }
    if (!progress) break;
  }
  for (int64_t t = 0; t < nt; ++t)
    if (!labelled[t])
      throw Error(ErrorCode::Unsupported, "the sweep's junctions depend on each other in a cycle that this stage cannot "
                                          "label; try other extrema");
  // 3. Junctions whose whole was labelled at another junction: its corners must fall two and two
  //    on the parts' sides; the frame follows from where they fall.
  for (size_t id = 0; id < graph.junctions.size(); ++id) {
    if (done[id]) continue;
    const SweepJunction& j = graph.junctions[id];
    const SliceRef wr = junction_slice(graph, static_cast<int64_t>(id), j.whole);
    const Slice& w = slice(wr);
    const Slice& a = slice(junction_slice(graph, static_cast<int64_t>(id), j.parts[0]));
    const Slice& b = slice(junction_slice(graph, static_cast<int64_t>(id), j.parts[1]));
    const auto& wc = corners_of(wr);
    std::array<int, 4> side_of{};  // 0: nearer part 0, 1: nearer part 1
    for (int k = 0; k < 4; ++k) side_of[k] = distance_to_loop(a, loop_point(w, wc[k])) <= distance_to_loop(b, loop_point(w, wc[k])) ? 0 : 1;
    int first = -1;  // corner k with k and k+1 nearer part 0, k+2 and k+3 nearer part 1
    for (int k = 0; k < 4; ++k)
      if (side_of[k] == 0 && side_of[mod4(k + 1)] == 0 && side_of[mod4(k + 2)] == 1 && side_of[mod4(k + 3)] == 1) first = k;
    if (first < 0)
      throw Error(ErrorCode::Unsupported,
                  std::string("at the ") + (j.split ? "split" : "merge") + " between levels " + std::to_string(j.level) +
                      " and " + std::to_string(j.level + 1) +
                      " the single tube's corners (set at its other junction) do not fall two and two on the branches; "
                      "try other extrema");
    JunctionFrame& f = out.frames[id];
    f.part = j.parts;
    f.whole_rotation = mod4(first + 1);
    const SliceRef ar = junction_slice(graph, static_cast<int64_t>(id), j.parts[0]);
    const SliceRef br = junction_slice(graph, static_cast<int64_t>(id), j.parts[1]);
    f.part_rotation[0] = mod4(facing_side(a, corners_of(ar), b) - 1);
    f.part_rotation[1] = mod4(facing_side(b, corners_of(br), a) - 3);
  }
  return out;
}

}  // namespace hxs
