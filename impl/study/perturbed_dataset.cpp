// SPDX-License-Identifier: BSD-3-Clause
#include "study/perturbed_dataset.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/unit_scale.hpp"
#include "core/parallel_chunks.hpp"
#include "quality/evaluate_hex_metrics.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/metric_scale.hpp"
#include "quality/quality_statistic.hpp"
#include "study/hex_statistics_tracker.hpp"

namespace hxs {
namespace {

using Statistics = std::array<double, kNumQualityStatistics>;

uint64_t mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// splitmix64: small, fast, and the same numbers on every platform.
class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}
  uint64_t next() { return mix(state_ += 0x9E3779B97F4A7C15ull); }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  int64_t below(int64_t n) { return static_cast<int64_t>(next() % static_cast<uint64_t>(n)); }
  // A uniform point of the ball of radius r (rejection from the cube; bounded).
  std::array<double, 3> in_ball(double r) {
    for (int attempt = 0; attempt < 64; ++attempt) {
      std::array<double, 3> p = {2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1};
      if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] <= 1.0) return {r * p[0], r * p[1], r * p[2]};
    }
    return {0.0, 0.0, 0.0};
  }

 private:
  uint64_t state_;
};

uint64_t target_seed(uint64_t seed, int level, int64_t parent, int statistic, int sub_range) {
  uint64_t h = mix(seed);
  for (uint64_t v : {static_cast<uint64_t>(level), static_cast<uint64_t>(parent), static_cast<uint64_t>(statistic),
                     static_cast<uint64_t>(sub_range)})
    h = mix(h ^ v);
  return h;
}

double lower_bound_of(int statistic) {
  return hex_metric_info(quality_statistic_info(statistic).metric).table_bounds.lower;
}

struct Candidate {
  std::vector<double> coordinates;
  Statistics statistics;
};

class Perturber {
 public:
  Perturber(const HexMesh& mesh, const DatasetOptions& options) : mesh_(mesh), options_(options), base_tracker_(mesh) {
    const HexTopology& topo = mesh.topology();
    radius_.assign(static_cast<size_t>(mesh.num_vertices()), std::numeric_limits<double>::infinity());
    double total = 0;
    for (int64_t e = 0; e < topo.num_edges(); ++e) {
      const auto ends = topo.edge_vertices(EdgeId(e));
      const auto a = mesh.point(ends[0]), b = mesh.point(ends[1]);
      const double len = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      total += len;
      for (VertexId v : ends) radius_[static_cast<size_t>(v.value())] = std::min(radius_[static_cast<size_t>(v.value())], 0.5 * len);
    }
    mean_edge_ = topo.num_edges() > 0 ? total / static_cast<double>(topo.num_edges()) : 0.0;
    if (!(mean_edge_ > 0.0)) throw Error(ErrorCode::InvalidArgument, "dataset: the mesh's mean edge length is 0");
    for (int64_t v = 0; v < mesh.num_vertices(); ++v)
      if (!topo.is_boundary_vertex(VertexId(v)) && topo.vertex_valence(VertexId(v)) > 0) interior_.push_back(v);
    base_tracker_.reset(mesh.coordinates());
    // A statistic inside its Table 3.1 bounds on H0 must stay inside.
    const Statistics& s0 = base_tracker_.statistics();
    for (int i = 0; i < kNumQualityStatistics; ++i) guarded_[static_cast<size_t>(i)] = within_bounds(i, s0[static_cast<size_t>(i)]);
  }

  double mean_edge() const { return mean_edge_; }

  /// The statistics of H0.
  const Statistics& base_statistics() const { return base_tracker_.statistics(); }

  bool admissible(const Statistics& s) const {
    for (int i = 0; i < kNumQualityStatistics; ++i)
      if (guarded_[static_cast<size_t>(i)] && !within_bounds(i, s[static_cast<size_t>(i)])) return false;
    return true;
  }

  // Level 1: the vertices of one random hex h_t, the same in every trial of the target. Only
  // the hexes around h_t change, so the statistics are updated per hex (HexStatisticsTracker:
  // the same bits as a full evaluation).
  std::optional<Candidate> aim_minimum(int statistic, double lo, double hi, Random& rng) const {
    std::vector<double> current = mesh_.coordinates();
    HexStatisticsTracker tracker = base_tracker_;
    double s = options_.noise * mean_edge_;
    const HexId h(rng.below(mesh_.num_hexes()));  // one element h_t per target, as Algorithm 4
    std::vector<int64_t> moved(8);
    for (int a = 0; a < 8; ++a) moved[static_cast<size_t>(a)] = mesh_.hex_vertex(h, a).value();
    for (int trial = 0; trial < options_.max_trials; ++trial) {
      std::vector<double> cand = current;
      for (int64_t v : moved) move(cand, v, s, rng);
      tracker.update(cand, moved);
      if (auto done = judge(statistic, lo, hi, std::move(cand), tracker, current, s)) return done;
    }
    return std::nullopt;
  }

  // Level 2: a random subset of the interior vertices; a move that would make one of the
  // vertex's hexes inverted is taken back at once. `start` is the parent's tracker.
  std::optional<Candidate> aim_average(const std::vector<double>& start, const HexStatisticsTracker& start_tracker,
                                       int statistic, double lo, double hi, Random& rng) const {
    std::vector<double> current = start;
    HexStatisticsTracker tracker = start_tracker;
    double s = options_.noise * mean_edge_;
    std::vector<int64_t> moved;
    for (int trial = 0; trial < options_.max_trials; ++trial) {
      std::vector<double> cand = current;
      moved.clear();
      // The checks below hand the tracker the values of the moved vertices' hexes, most of them.
      tracker.begin_update(true);
      for (int64_t v : interior_) {
        if (rng.uniform() >= options_.vertex_fraction) continue;
        const std::array<double, 3> before = {cand[3 * v], cand[3 * v + 1], cand[3 * v + 2]};
        move(cand, v, s, rng);
        if (!hexes_positive(cand, v, tracker))
          std::copy(before.begin(), before.end(), cand.begin() + 3 * v);
        else
          moved.push_back(v);
      }
      tracker.end_update(cand, moved);
      if (auto done = judge(statistic, lo, hi, std::move(cand), tracker, current, s)) return done;
    }
    return std::nullopt;
  }

  // The tracker of coordinates `xyz` of this mesh (a level-2 parent's).
  HexStatisticsTracker tracker_at(const std::vector<double>& xyz) const {
    HexStatisticsTracker t(mesh_);
    t.reset(xyz);
    return t;
  }

 private:
  static bool within_bounds(int statistic, double value) {
    const QualityStatisticInfo& info = quality_statistic_info(statistic);
    const MetricRange b = hex_metric_info(info.metric).table_bounds;
    if (std::isnan(value)) return false;
    // The Jacobian-type measures must stay strictly positive: 0 is a degenerate hex.
    const bool strict = info.metric == HexMetric::ScaledJacobian || info.metric == HexMetric::Jacobian ||
                        info.metric == HexMetric::Volume;
    return (strict ? value > b.lower : value >= b.lower) && value <= b.upper;
  }

  // The trial's verdict (Algorithm 4) on the statistics `tracker` holds for `cand`: inside the
  // sub-range → done; above → keep the mesh and double s; below or inadmissible → drop it
  // (the tracker back to `current`) and halve s.
  std::optional<Candidate> judge(int statistic, double lo, double hi, std::vector<double> cand,
                                 HexStatisticsTracker& tracker, std::vector<double>& current, double& s) const {
    const Statistics& st = tracker.statistics();
    if (!admissible(st)) {
      tracker.revert();
      s *= 0.5;
      return std::nullopt;
    }
    const double m = st[static_cast<size_t>(statistic)];
    if (m >= lo && m <= hi) return Candidate{std::move(cand), st};
    if (m > hi) {
      current = std::move(cand);
      s *= 2.0;
    } else {
      tracker.revert();
      s *= 0.5;
    }
    return std::nullopt;
  }

  void move(std::vector<double>& xyz, int64_t v, double s, Random& rng) const {
    const std::array<double, 3> d = rng.in_ball(s);
    const double* x0 = &mesh_.coordinates()[static_cast<size_t>(3 * v)];
    double off[3], len2 = 0;
    for (int c = 0; c < 3; ++c) off[c] = xyz[3 * v + c] + d[c] - x0[c], len2 += off[c] * off[c];
    const double r = radius_[static_cast<size_t>(v)], len = std::sqrt(len2);
    const double scale = len > r ? r / len : 1.0;  // back onto the bounding sphere
    for (int c = 0; c < 3; ++c) xyz[3 * v + c] = x0[c] + scale * off[c];
  }

  // Whether every hex of v has a scaled Jacobian in (0, 1.5] (Verdict's is in [-1, 1]; 1e30
  // marks a hex with a zero-length edge): evaluate_hex_metrics()'s values, but up to 8 hexes
  // per kernel call instead of one hex copied into all 8 lanes. If so, the kernel's values of
  // v's hexes go to `tracker` (until another of their vertices moves they are final).
  bool hexes_positive(const std::vector<double>& xyz, int64_t v, HexStatisticsTracker& tracker) const {
    const auto hexes = mesh_.topology().vertex_hexes(VertexId(v));
    if (hexes.size() > 64) return hexes_positive_one_by_one(xyz, v, tracker);
    const double detw = verdict_reference_determinant(1.0);
    auto positive = [](double sj) { return sj > 0.0 && sj <= 1.5; };
    HexValueBlock blocks[8];
    bool scaled[64];  // evaluated by evaluate_hex_metrics(), in its own scale
    const size_t n = hexes.size();
    for (size_t first = 0; first < n; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<size_t>(kHexBlockLanes, n - first));
      HexCornerBlock block;
      for (int l = 0; l < kHexBlockLanes; ++l) {  // unused lanes repeat lane 0
        const HexId h = hexes[first + static_cast<size_t>(l < count ? l : 0)];
        for (int c = 0; c < 8; ++c) {
          const double* p = &xyz[static_cast<size_t>(3 * mesh_.hex_vertex(h, c).value())];
          block.x[c][l] = p[0], block.y[c][l] = p[1], block.z[c][l] = p[2];
        }
      }
      for (int l = 0; l < count; ++l) {
        scaled[first + static_cast<size_t>(l)] = !surely_unscaled(block, l) && scaled_alone(block, l);
        if (scaled[first + static_cast<size_t>(l)] && !positive(scaled_jacobian_alone(block, l))) return false;
      }
      HexValueBlock& out = blocks[first / kHexBlockLanes];
      evaluate_hex_block(block, detw, out);
      for (int l = 0; l < count; ++l)
        if (!scaled[first + static_cast<size_t>(l)] && !positive(out.value[static_cast<int>(HexMetric::ScaledJacobian)][l]))
          return false;
    }
    for (size_t i = 0; i < n; ++i) {
      // Values of scaled corners are not the tracker's (it evaluates the whole mesh unscaled).
      if (scaled[i])
        tracker.forget_hex(hexes[i].value());
      else
        tracker.set_hex(hexes[i].value(), blocks[i / kHexBlockLanes], static_cast<int>(i % kHexBlockLanes));
    }
    return true;
  }

  // evaluate_hex_metrics() scales a hex whose extent is outside [2^-30, 2^64]
  // (metric_scale_exponent() of its corners). A cheap test with a margin first: inside
  // [2^-29, 2^63] per axis maximum, the exact test cannot disagree.
  static bool surely_unscaled(const HexCornerBlock& b, int l) {
    double extent = 0;
    for (const auto* axis : {&b.x, &b.y, &b.z}) {
      double lo = (*axis)[0][l], hi = lo;
      for (int c = 1; c < 8; ++c) lo = std::min(lo, (*axis)[c][l]), hi = std::max(hi, (*axis)[c][l]);
      extent = std::max(extent, hi - lo);
    }
    return extent >= std::ldexp(1.0, -29) && extent <= std::ldexp(1.0, 63);
  }
  static HexCorners corners_of(const HexCornerBlock& b, int l) {
    HexCorners corners;
    for (int c = 0; c < 8; ++c) corners[c] = {b.x[c][l], b.y[c][l], b.z[c][l]};
    return corners;
  }
  static bool scaled_alone(const HexCornerBlock& b, int l) {
    double xyz[24];
    for (int c = 0; c < 8; ++c) xyz[3 * c] = b.x[c][l], xyz[3 * c + 1] = b.y[c][l], xyz[3 * c + 2] = b.z[c][l];
    return metric_scale_exponent(xyz, 8) != 0;
  }
  static double scaled_jacobian_alone(const HexCornerBlock& b, int l) {
    return evaluate_hex_metrics(corners_of(b, l), 1.0).value[static_cast<size_t>(HexMetric::ScaledJacobian)];
  }

  // The same for a vertex of more than 64 hexes, without handing values to the tracker.
  bool hexes_positive_one_by_one(const std::vector<double>& xyz, int64_t v, HexStatisticsTracker& tracker) const {
    for (HexId h : mesh_.topology().vertex_hexes(VertexId(v))) {
      HexCorners corners;
      for (int a = 0; a < 8; ++a) {
        const int64_t w = mesh_.hex_vertex(h, a).value();
        corners[a] = {xyz[3 * w], xyz[3 * w + 1], xyz[3 * w + 2]};
      }
      const double sj = evaluate_hex_metrics(corners, 1.0).value[static_cast<size_t>(HexMetric::ScaledJacobian)];
      if (!(sj > 0.0 && sj <= 1.5)) return false;
    }
    for (HexId h : mesh_.topology().vertex_hexes(VertexId(v))) tracker.forget_hex(h.value());
    return true;
  }

  const HexMesh& mesh_;
  const DatasetOptions& options_;
  std::vector<double> radius_;
  std::vector<int64_t> interior_;
  double mean_edge_ = 0;
  std::array<bool, kNumQualityStatistics> guarded_{};
  HexStatisticsTracker base_tracker_;  // H0's per-hex values, the start of every level-1 target
};

// The even division of [lower bound, value] into `count` sub-ranges of one statistic.
struct Division {
  double lower = 0, width = 0;
  int count = 0;
  bool usable() const { return count > 0 && width > 0 && std::isfinite(width); }
  double lo(int j) const { return lower + j * width; }
  double hi(int j) const { return lower + (j + 1) * width; }
  // The sub-range holding v; `count` for values above the top one.
  int index(double v) const {
    if (!usable()) return 0;
    const double k = std::floor((v - lower) / width);
    return static_cast<int>(std::clamp(k, 0.0, static_cast<double>(count)));
  }
};

std::vector<Division> divisions(const std::vector<int>& statistics, const Statistics& values, int count) {
  std::vector<Division> d;
  for (int s : statistics) {
    const double lb = lower_bound_of(s);
    d.push_back({lb, (values[static_cast<size_t>(s)] - lb) / count, count});
  }
  return d;
}

std::vector<int> sub_range_key(const std::vector<int>& statistics, const std::vector<Division>& d, const Statistics& v) {
  std::vector<int> key;
  for (size_t i = 0; i < statistics.size(); ++i) key.push_back(d[i].index(v[static_cast<size_t>(statistics[i])]));
  return key;
}

void check_options(const HexMesh& mesh, const DatasetOptions& o) {
  auto bad = [](const std::string& what) { throw Error(ErrorCode::InvalidArgument, "dataset: " + what); };
  if (mesh.num_hexes() == 0) bad("the mesh has no hexes");
  if (o.alpha < 1 || o.alpha > 1000) bad("alpha " + std::to_string(o.alpha) + " outside [1, 1000]");
  if (o.beta < 0 || o.beta > 1000) bad("beta " + std::to_string(o.beta) + " outside [0, 1000]");
  if (o.max_trials < 1 || o.max_trials > 100) bad("Imax " + std::to_string(o.max_trials) + " outside [1, 100]");
  if (!(o.noise > 0.0 && o.noise <= 1.0)) bad("noise " + std::to_string(o.noise) + " outside (0, 1]");
  if (!(o.vertex_fraction > 0.0 && o.vertex_fraction <= 1.0))
    bad("vertex fraction " + std::to_string(o.vertex_fraction) + " outside (0, 1]");
}

}  // namespace

const std::vector<int>& controlled_minimum_statistics() {
  static const std::vector<int> kStats = [] {
    std::vector<int> s;
    for (int i = 0; i < kNumQualityStatistics; ++i) {
      const QualityStatisticInfo& info = quality_statistic_info(i);
      if (info.kind == StatisticKind::Minimum && info.trend > 0 && std::isfinite(lower_bound_of(i))) s.push_back(i);
    }
    return s;
  }();
  return kStats;
}

const std::vector<int>& controlled_average_statistics() {
  static const std::vector<int> kStats = [] {
    std::vector<int> s;
    for (int i = 0; i < kNumQualityStatistics; ++i) {
      const QualityStatisticInfo& info = quality_statistic_info(i);
      if (info.kind == StatisticKind::Average && info.trend > 0 && std::isfinite(lower_bound_of(i)) &&
          info.metric != HexMetric::Dimension)
        s.push_back(i);
    }
    return s;
  }();
  return kStats;
}

const double* PerturbedDataset::sample_coordinates(int64_t sample) const {
  if (sample < 0 || sample >= num_samples())
    throw Error(ErrorCode::OutOfRange, "sample " + std::to_string(sample) + " of " + std::to_string(num_samples()));
  return coordinates.data() + 3 * num_vertices * sample;
}

HexMesh PerturbedDataset::sample_mesh(int64_t sample) const {
  const double* p = sample_coordinates(sample);
  return HexMesh(std::vector<double>(p, p + 3 * num_vertices), hexes);
}

HexMesh PerturbedDataset::reference_mesh() const {
  if (base_coordinates.empty()) return sample_mesh(0);
  return HexMesh(base_coordinates, hexes);
}

std::vector<int64_t> PerturbedDataset::average_samples() const {
  std::vector<int64_t> out;
  for (int64_t i = 0; i < num_samples(); ++i)
    if (samples[static_cast<size_t>(i)].level == SampleLevel::Average) out.push_back(i);
  return out;
}

PerturbedDataset generate_perturbed_dataset(const HexMesh& mesh, const DatasetOptions& options) {
  // Far from unit size: perturbed in exactly rescaled coordinates (core/unit_scale.hpp), the
  // samples scaled back.
  if (const int e = unit_scale_exponent(mesh); e != 0) {
    PerturbedDataset d = generate_perturbed_dataset(scale_by_power_of_two(mesh, e), options);
    d.coordinates = scale_by_power_of_two(std::move(d.coordinates), -e);
    d.base_coordinates = mesh.coordinates();
    return d;
  }
  check_options(mesh, options);
  const Perturber perturber(mesh, options);
  PerturbedDataset out;
  out.hexes = mesh.hexes();
  out.num_vertices = mesh.num_vertices();
  out.base_coordinates = mesh.coordinates();
  const std::vector<int>& mins = controlled_minimum_statistics();
  const std::vector<int>& avgs = controlled_average_statistics();

  // Level 1.
  const Statistics& s0 = perturber.base_statistics();
  const std::vector<Division> d1 = divisions(mins, s0, options.alpha);
  const int64_t tasks1 = static_cast<int64_t>(mins.size()) * options.alpha;
  std::vector<std::optional<Candidate>> level1(static_cast<size_t>(tasks1));
  const double level1_share = options.beta > 0 ? 0.1 : 1.0;
  parallel_chunks(tasks1, options.threads, options.progress.slice(0.0, level1_share), "dataset: minimum metrics",
                  [&](int64_t t) {
                    const size_t i = static_cast<size_t>(t / options.alpha);
                    const int j = static_cast<int>(t % options.alpha);
                    if (!d1[i].usable()) return;
                    Random rng(target_seed(options.seed, 1, -1, mins[i], j));
                    level1[static_cast<size_t>(t)] = perturber.aim_minimum(mins[i], d1[i].lo(j), d1[i].hi(j), rng);
                  });
  std::set<std::vector<int>> seen;
  std::vector<Statistics> parent_stats;
  for (int64_t t = 0; t < tasks1; ++t) {
    std::optional<Candidate>& c = level1[static_cast<size_t>(t)];
    if (!c || !seen.insert(sub_range_key(mins, d1, c->statistics)).second) continue;
    out.coordinates.insert(out.coordinates.end(), c->coordinates.begin(), c->coordinates.end());
    out.samples.push_back({SampleLevel::Minimum, mins[static_cast<size_t>(t / options.alpha)],
                           static_cast<int>(t % options.alpha), -1});
    parent_stats.push_back(c->statistics);
    c.reset();
  }

  // Level 2, parent by parent (bounded memory: one parent's candidates at a time).
  const int64_t parents = out.num_samples();
  const int64_t tasks2 = static_cast<int64_t>(avgs.size()) * options.beta;
  for (int64_t p = 0; p < parents && tasks2 > 0; ++p) {
    const std::vector<Division> d2 = divisions(avgs, parent_stats[static_cast<size_t>(p)], options.beta);
    const std::vector<double> start(out.sample_coordinates(p), out.sample_coordinates(p) + 3 * out.num_vertices);
    const HexStatisticsTracker start_tracker = perturber.tracker_at(start);
    std::vector<std::optional<Candidate>> level2(static_cast<size_t>(tasks2));
    const double begin = level1_share + (1.0 - level1_share) * static_cast<double>(p) / static_cast<double>(parents);
    const double end = level1_share + (1.0 - level1_share) * static_cast<double>(p + 1) / static_cast<double>(parents);
    parallel_chunks(tasks2, options.threads, options.progress.slice(begin, end), "dataset: average metrics",
                    [&](int64_t t) {
                      const size_t k = static_cast<size_t>(t / options.beta);
                      const int j = static_cast<int>(t % options.beta);
                      if (!d2[k].usable()) return;
                      Random rng(target_seed(options.seed, 2, p, avgs[k], j));
                      level2[static_cast<size_t>(t)] = perturber.aim_average(start, start_tracker, avgs[k], d2[k].lo(j), d2[k].hi(j), rng);
                    });
    std::set<std::vector<int>> seen2;
    for (int64_t t = 0; t < tasks2; ++t) {
      const std::optional<Candidate>& c = level2[static_cast<size_t>(t)];
      if (!c || !seen2.insert(sub_range_key(avgs, d2, c->statistics)).second) continue;
      out.coordinates.insert(out.coordinates.end(), c->coordinates.begin(), c->coordinates.end());
      out.samples.push_back({SampleLevel::Average, avgs[static_cast<size_t>(t / options.beta)],
                             static_cast<int>(t % options.beta), p});
    }
  }
  return out;
}

}  // namespace hxs
