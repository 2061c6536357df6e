// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/optimize_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "core/validate_mesh.hpp"
#include "optimize/hex_foldover_free_energy.hpp"
#include "optimize/lbfgs.hpp"
#include "optimize/raise_min_scaled_jacobian.hpp"
#include "optimize/surface_coverage.hpp"
#include "core/parallel_chunks.hpp"
#include "core/unit_scale.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "quality/hex_metric.hpp"

namespace hxs {
namespace {

using Clock = std::chrono::steady_clock;

// Boundary vertices are held by a quadratic spring to their tangent plane (surface) or line
// (curve); weight per vertex in units of its local size squared. Large enough that the final
// exact snap moves vertices by a small fraction of their size, small enough to keep L-BFGS
// well conditioned.
constexpr double kBoundaryWeight = 100.0;
constexpr double kProximalWeight = 4.0;
constexpr double kTheta = 0.5;  // shape vs volume, as Garanzha et al.
constexpr int kInnerIterations = 100;
// A polishing round stops once its last kStallWindow iterations gained less than this share.
constexpr int kStallWindow = 20;
constexpr double kStallDecrease = 1e-5;
// Each of the three stiffening rounds before the snap: enough to follow the stiffer springs
// (rod remeshed to 50k hexes: min SJ 0.633 with 100, 0.660 with 30; the Livesu inputs alike).
constexpr int kTightenIterations = 30;
constexpr int kMaxRounds = 200;
constexpr double kMinSigma = 0.3;
// Coverage (SurfaceCoverage): a sample of the input surface farther than kCoverageTolerance
// local sizes from the boundary pulls it with weight kCoverageWeight per local size squared.
constexpr double kCoverageWeight = 1000.0;
constexpr double kCoverageTolerance = 0.05;
// A polish that would pass polish_max_distance is redone sliding a boundary vertex this many
// local edge lengths at most: free sliding took simplify's bone candidates from 0.4–0.9 % of
// the diagonal to 0.9–1.2 % by uncovering the surface.
constexpr double kPolishSlide = 0.1;
constexpr double kPolishOffSurface = 0.25;
// Surface vertices of hexes still below this scaled Jacobian may leave the surface by this
// share of their edge length (RaiseMinOptions::lift_below): Livesu's dragon 0 -> 0.020, the
// boundary distance unchanged to 4 digits (1.109 %), the other Livesu inputs unchanged.
constexpr double kPolishLiftBelow = 0.15;
constexpr double kPolishLiftShare = 0.1;
// Held vertices are projected by scanning the triangles near where they were (exact while they
// stay within this many local sizes; L-BFGS steps are mostly far shorter).
constexpr double kProjectionReach = 0.25;

struct SjStats {
  double min = 0, avg = 0;
  int64_t inverted = 0;
};

SjStats scaled_jacobian_stats(const HexMesh& mesh, int threads) {
  QualityOptions q;
  q.threads = threads;
  const std::vector<double> sj = evaluate_per_hex_metrics(mesh, {HexMetric::ScaledJacobian}, q);
  SjStats s;
  if (sj.empty()) return s;
  s.min = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (double raw : sj) {
    // Verdict gives 1e30 for a hex with a zero-length corner edge: degenerate, so it counts as
    // 0 (inverted) rather than lifting the mean to 1e26 and passing as untangled.
    const double v = raw > 1.5 ? 0.0 : raw;
    s.min = std::min(s.min, v);
    sum += v;
    s.inverted += v <= 0;
  }
  s.avg = sum / static_cast<double>(sj.size());
  return s;
}

void require_optimisable(const HexMesh& mesh) {
  if (mesh.num_hexes() == 0) throw Error(ErrorCode::InvalidMesh, "the mesh has no hexes");
  // Valid for structure (the one definition, core/validate_mesh.hpp): the optimiser needs the
  // same manifold, closed, consistently oriented mesh.
  const std::string problem = structure_problem(mesh, validate_mesh(mesh));
  if (!problem.empty()) throw Error(ErrorCode::InvalidMesh, problem);
}

// det[x_a − x_c, x_b − x_c, x_d − x_c] of corner c's right-handed tripod, for the hex whose 8
// vertex ids are hv, in coordinates xyz (3 per vertex).
double corner_det(const double* xyz, const int64_t* hv, int c) {
  const auto& tri = hex_ref::kCornerTripod[c];
  double e[3][3];
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 3; ++a) e[i][a] = xyz[3 * hv[tri[i]] + a] - xyz[3 * hv[c] + a];
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

class ConstrainedOptimiser {
 public:
  ConstrainedOptimiser(const HexMesh& mesh, const SurfaceModel& surface, const BoundaryConstraints& constraints,
                       const OptimizeOptions& options)
      : mesh_(mesh), surface_(surface), options_(options), start_(Clock::now()) {
    const int64_t nv = mesh.num_vertices();
    roles_ = constraints.roles;
    curves_ = constraints.curves;
    if (static_cast<int64_t>(roles_.size()) != nv || static_cast<int64_t>(curves_.size()) != nv)
      throw Error(ErrorCode::InvalidArgument, "boundary constraints must give one role and curve per vertex");
    if (options.boundary == BoundaryMode::Fixed)
      for (auto& r : roles_)
        if (r != SurfaceRole::Interior) r = SurfaceRole::Corner;
    if (options.boundary == BoundaryMode::Surface)
      for (auto& r : roles_)
        if (r == SurfaceRole::Curve || r == SurfaceRole::Corner) r = SurfaceRole::Surface;
    // Work in coordinates centred and scaled by the mean edge length, so that the energy,
    // tolerances and first steps are all O(1).
    const auto& xyz = mesh.coordinates();
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
    for (int64_t v = 0; v < nv; ++v)
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], xyz[3 * v + a]), hi[a] = std::max(hi[a], xyz[3 * v + a]);
    for (int a = 0; a < 3; ++a) centre_[a] = 0.5 * (lo[a] + hi[a]);
    double total = 0;
    const auto& hexes = mesh.hexes();
    const int64_t nh = mesh.num_hexes();
    std::vector<double> hex_size(static_cast<size_t>(nh));
    for (int64_t h = 0; h < nh; ++h) {
      double s = 0;
      for (const auto& e : hex_ref::kEdgeCorners) {
        const int64_t a = hexes[8 * h + e[0]], b = hexes[8 * h + e[1]];
        double d2 = 0;
        for (int k = 0; k < 3; ++k) d2 += (xyz[3 * a + k] - xyz[3 * b + k]) * (xyz[3 * a + k] - xyz[3 * b + k]);
        s += std::sqrt(d2);
      }
      hex_size[h] = s / 12.0;
      total += hex_size[h];
    }
    unit_ = total / static_cast<double>(nh);
    if (!(unit_ > 0) || !std::isfinite(unit_)) throw Error(ErrorCode::InvalidMesh, "every hex has zero size");
    x_.resize(xyz.size());
    for (int64_t v = 0; v < nv; ++v)
      for (int a = 0; a < 3; ++a) x_[3 * v + a] = (xyz[3 * v + a] - centre_[a]) / unit_;
    // Reference sizes: each hex's mean edge length, smoothed over vertex neighbourhoods so a
    // crushed or stretched hex is pulled towards its neighbours' size.
    for (double& s : hex_size) s = std::max(s / unit_, 1e-3);
    vertex_size_.assign(static_cast<size_t>(nv), 0.0);
    for (int round = 0; round < 3; ++round) {
      std::vector<double> count(static_cast<size_t>(nv), 0.0);
      std::fill(vertex_size_.begin(), vertex_size_.end(), 0.0);
      for (int64_t h = 0; h < nh; ++h)
        for (int c = 0; c < 8; ++c) vertex_size_[hexes[8 * h + c]] += hex_size[h], count[hexes[8 * h + c]] += 1;
      for (int64_t v = 0; v < nv; ++v) vertex_size_[v] = count[v] > 0 ? vertex_size_[v] / count[v] : 1.0;
      for (int64_t h = 0; h < nh; ++h) {
        double s = 0;
        for (int c = 0; c < 8; ++c) s += vertex_size_[hexes[8 * h + c]];
        hex_size[h] = s / 8.0;
      }
    }
    energy_ = std::make_unique<HexFoldoverFreeEnergy>(hexes, nv, std::move(hex_size), kTheta, options.threads);
    targets_.assign(static_cast<size_t>(3 * nv), 0.0);
    directions_.assign(static_cast<size_t>(3 * nv), 0.0);
    anchors_.assign(static_cast<size_t>(3 * nv), 0.0);
    // A feature corner or curve vertex in an inverted corner that cannot otherwise move (all its
    // vertices held): the input boundary folds there, so its "features" are artefacts of the
    // fold. Let those vertices slide on the surface.
    if (options.boundary != BoundaryMode::Fixed) {
      const auto& hv = mesh.hexes();
      for (int64_t h = 0; h < nh; ++h)
        for (int c = 0; c < 8; ++c) {
          const auto& tri = hex_ref::kCornerTripod[c];
          const int64_t q[4] = {hv[8 * h + c], hv[8 * h + tri[0]], hv[8 * h + tri[1]], hv[8 * h + tri[2]]};
          bool pinned = true;
          for (int64_t v : q) pinned = pinned && (roles_[v] == SurfaceRole::Corner || roles_[v] == SurfaceRole::Curve);
          if (!pinned) continue;
          const double det = corner_det(xyz.data(), &hv[8 * h], c);
          if (det > 0) continue;
          for (int64_t v : q) roles_[v] = SurfaceRole::Surface, curves_[v] = -1;
        }
    }
    for (int64_t v = 0; v < nv; ++v)
      if (roles_[v] == SurfaceRole::Surface || roles_[v] == SurfaceRole::Curve) held_.push_back(v);
    const bool untangled_input = energy_->evaluate(x_, 1.0, nullptr).min_det > 0;
    const bool cover = options.coverage == CoverageMode::Always ||
                       (options.coverage == CoverageMode::WhenUntangled && untangled_input);
    if (cover && !held_.empty()) {
      coverage_ = std::make_unique<SurfaceCoverage>(mesh, surface, centre_, unit_);
      coverage_tolerance_.resize(static_cast<size_t>(nv));
      coverage_weight_.resize(static_cast<size_t>(nv));
      for (int64_t v = 0; v < nv; ++v) {
        coverage_tolerance_[v] = kCoverageTolerance * vertex_size_[v];
        coverage_weight_[v] = kCoverageWeight / (vertex_size_[v] * vertex_size_[v]);
      }
    }
    // An untangled input starts in the barrier regime: no round is spent relaxing ε.
    if (untangled_input) eps_ = 1e-10;
  }

  OptimizeResult run() {
    const SjStats before = scaled_jacobian_stats(mesh_, options_.threads);
    OptimizeResult result;
    result.report.min_scaled_jacobian_before = before.min;
    result.report.avg_scaled_jacobian_before = before.avg;
    result.report.inverted_before = before.inverted;

    // A. Untangle with the boundary where the input has it (on the surface by definition):
    //    Garanzha et al.'s setting, and it cannot drag the boundary off the surface.
    const std::vector<SurfaceRole> sliding = roles_;
    const std::vector<int64_t> sliding_held = held_;
    fix_boundary();
    // At most half the budget: when the laid boundary itself folds, no interior move can
    // untangle it, and sliding (B) must keep iterations to free it.
    phase_limit_ = options_.max_iterations / 2;
    if (!pinned_inversion()) untangle(false, 0.0, 0.4);
    phase_limit_ = -1;
    const bool untangled = energy_->evaluate(x_, eps_, nullptr).min_det > 0;
    // B. Let the boundary slide on the surface (from an untangled mesh the barrier keeps it
    //    untangled; from a tangled one — a folded input boundary — sliding may be what frees it).
    roles_ = sliding;
    held_ = sliding_held;
    if (!held_.empty() && !out_of_budget()) {
      restart_rounds();
      if (!untangled) eps_ = 1.0;
      untangle(true, 0.4, 0.75);
      tighten_boundary(0.75, 0.8);
      snap_boundary();
      // C. Polish with the boundary where the snap put it (it moved each vertex a little).
      fix_boundary();
      restart_rounds();
      if (energy_->evaluate(x_, eps_, nullptr).min_det <= 0) eps_ = 1.0;
      untangle(false, 0.8, 0.9);
    }
    roles_ = sliding;
    held_ = sliding_held;

    std::vector<double> out(x_.size());
    for (size_t i = 0; i < x_.size(); ++i) out[i] = centre_[i % 3] + unit_ * x_[i];
    if (options_.time_limit_seconds <= 0 || seconds() < options_.time_limit_seconds) {
      RaiseMinOptions ro;
      ro.progress = options_.progress.slice(0.9, 0.95);  // its own fractions, after the phases above
      // With a distance bound, hexes still inverted may have their surface vertices leave the
      // surface by a quarter of it.
      ro.max_off_surface = kPolishOffSurface * options_.polish_max_distance * surface_.diagonal();
      ro.lift_below = kPolishLiftBelow;
      ro.lift_share = kPolishLiftShare;
      std::vector<double> polished = out;
      raise_min_scaled_jacobian(polished, mesh_.hexes(), roles_, curves_, surface_, ro);
      if (options_.polish_max_distance > 0 &&
          relative_boundary_distance(HexMesh(polished, mesh_.hexes()), surface_, options_.threads) > options_.polish_max_distance) {
        ro.progress = options_.progress.slice(0.95, 1.0);
        ro.max_boundary_slide = kPolishSlide;
        raise_min_scaled_jacobian(out, mesh_.hexes(), roles_, curves_, surface_, ro);
      } else {
        out = std::move(polished);
      }
    }
    result.mesh = HexMesh(std::move(out), mesh_.hexes());
    const SjStats after = scaled_jacobian_stats(result.mesh, options_.threads);
    result.report.min_scaled_jacobian = after.min;
    result.report.avg_scaled_jacobian = after.avg;
    result.report.inverted = after.inverted;
    result.report.hausdorff_relative = relative_boundary_distance(result.mesh, surface_, options_.threads);
    result.report.iterations = iterations_;
    result.report.stopped_by_limit = stopped_;
    result.report.seconds = seconds();
    options_.progress.report(1.0, "optimising");
    return result;
  }

 private:
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  bool out_of_budget() {
    if (phase_limit_ >= 0 && iterations_ >= phase_limit_) return true;
    if (iterations_ >= options_.max_iterations ||
        (options_.time_limit_seconds > 0 && seconds() >= options_.time_limit_seconds))
      stopped_ = true;
    return stopped_;
  }

  Point3 original(int64_t v) const {
    return {centre_[0] + unit_ * x_[3 * v], centre_[1] + unit_ * x_[3 * v + 1], centre_[2] + unit_ * x_[3 * v + 2]};
  }

  // Whether some inverted corner has all four of its vertices fixed (untangling with the
  // boundary fixed cannot help it; the boundary must slide).
  bool pinned_inversion() const {
    const auto& hexes = mesh_.hexes();
    for (int64_t h = 0; h < mesh_.num_hexes(); ++h)
      for (int c = 0; c < 8; ++c) {
        const auto& tri = hex_ref::kCornerTripod[c];
        const int64_t* hv = &hexes[static_cast<size_t>(8 * h)];
        bool all_fixed = roles_[hv[c]] == SurfaceRole::Corner;
        for (int i = 0; i < 3; ++i) all_fixed = all_fixed && roles_[hv[tri[i]]] == SurfaceRole::Corner;
        if (!all_fixed) continue;
        const double det = corner_det(x_.data(), hv, c);
        if (!(det > 0)) return true;
      }
    return false;
  }

  void fix_boundary() {
    for (auto& r : roles_)
      if (r != SurfaceRole::Interior) r = SurfaceRole::Corner;
    held_.clear();
  }
  void restart_rounds() { last_round_energy_ = 0; }

  // A few rounds with ever stiffer boundary springs, so the final snap moves little.
  void tighten_boundary(double p0, double p1) {
    for (int k = 0; k < 3 && !out_of_budget(); ++k) {
      boundary_weight_ *= 8.0;
      update_targets();
      restart_rounds();
      round_limit_ = kTightenIterations;
      untangle_round(true, p0 + (p1 - p0) * k / 3.0);
      round_limit_ = kInnerIterations;
    }
    boundary_weight_ = kBoundaryWeight;
  }

  // Tangent planes / lines at the current projections of the held vertices.
  void update_targets() {
    for (int64_t v : held_) {
      const Point3 p = original(v);
      const SurfaceModel::Projection proj = roles_[v] == SurfaceRole::Curve
                                                ? surface_.project_to_curve_with_tangent(curves_[v], p)
                                                : surface_.project_to_surface_with_normal(p);
      for (int a = 0; a < 3; ++a) {
        targets_[3 * v + a] = (proj.point[a] - centre_[a]) / unit_;
        directions_[3 * v + a] = proj.direction[a];
        anchors_[3 * v + a] = x_[3 * v + a];
      }
    }
    if (coverage_ && !held_.empty()) coverage_->update(x_, coverage_tolerance_, coverage_weight_, options_.threads);
  }

  // Moves every held vertex onto the surface (or its curve), backing off towards where it is
  // when the full move would invert a corner of a hex around it.
  void snap_boundary() {
    const HexTopology& t = mesh_.topology();
    const auto& hexes = mesh_.hexes();
    auto corners_positive = [&](int64_t v) {
      for (HexId h : t.vertex_hexes(VertexId(v))) {
        const int64_t* hv = &hexes[static_cast<size_t>(8 * h.value())];
        for (int c = 0; c < 8; ++c) {
          const double det = corner_det(x_.data(), hv, c);
          if (!(det > 0)) return false;
        }
      }
      return true;
    };
    for (int64_t v : held_) {
      const Point3 p = original(v);
      const Point3 q = roles_[v] == SurfaceRole::Curve ? surface_.project_to_curve(curves_[v], p) : surface_.project_to_surface(p);
      const double from[3] = {x_[3 * v], x_[3 * v + 1], x_[3 * v + 2]};
      const bool was_positive = corners_positive(v);
      for (double f = 1.0; f > 0.01; f *= 0.5) {
        for (int a = 0; a < 3; ++a) x_[3 * v + a] = from[a] + f * ((q[a] - centre_[a]) / unit_ - from[a]);
        if (!was_positive || corners_positive(v)) break;
        for (int a = 0; a < 3; ++a) x_[3 * v + a] = from[a];
      }
    }
  }

  // w·|x − P(x)|² per held vertex, P the closest point of its surface or curve, re-projected at
  // every evaluation (its gradient 2w(x − P(x)) is exact wherever P is unique), plus a weak
  // proximal spring to where the round started, so one round cannot slide a vertex far.
  // Projections run in parallel per vertex; sums are ordered, so thread-count independent.
  double penalty(const std::vector<double>& x, std::vector<double>& g) const {
    const int64_t n = static_cast<int64_t>(held_.size());
    if (nearby_.size() != held_.size()) nearby_.assign(held_.size(), {});  // the held set changed
    constexpr int64_t kChunk = 256;
    const int64_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<double> partial(static_cast<size_t>(chunks), 0.0);
    parallel_chunks(chunks, options_.threads, Progress(), "boundary", [&](int64_t c) {
      double e = 0;
      for (int64_t k = c * kChunk; k < std::min(n, (c + 1) * kChunk); ++k) {
        const int64_t v = held_[static_cast<size_t>(k)];
        const Point3 p = {centre_[0] + unit_ * x[3 * v], centre_[1] + unit_ * x[3 * v + 1], centre_[2] + unit_ * x[3 * v + 2]};
        const Point3 q = roles_[v] == SurfaceRole::Curve ? surface_.project_to_curve(curves_[v], p)
                                                         : surface_.project_to_surface(p, nearby_[static_cast<size_t>(k)],
                                                                                       kProjectionReach * unit_ * vertex_size_[v]);
        const double w = boundary_weight_ / (vertex_size_[v] * vertex_size_[v]);
        const double wp = kProximalWeight / (vertex_size_[v] * vertex_size_[v]);
        for (int a = 0; a < 3; ++a) {
          const double r = (p[a] - q[a]) / unit_;
          const double m = x[3 * v + a] - anchors_[3 * v + a];
          e += w * r * r + wp * m * m;
          g[3 * v + a] += 2.0 * w * r + 2.0 * wp * m;
        }
      }
      partial[static_cast<size_t>(c)] = e;
    });
    double e = 0;
    for (double x_c : partial) e += x_c;
    if (coverage_) e += coverage_->evaluate(x, g);
    return e;
  }

  // One round: L-BFGS on the energy at the current ε (and boundary targets), then Garanzha
  // et al.'s ε update from the energy decrease and the smallest corner det. Returns whether
  // the round is a polishing one that has settled (see untangle()).
  struct RoundOutcome {
    bool barrier = false;  ///< ε was already at its floor (the mesh untangled before the round)
    double min_det = 0, e_prev = 0, e = 0;
  };
  RoundOutcome untangle_round(bool hold_boundary, double progress_at) {
    double& eps = eps_;
    auto evaluate = [&](const std::vector<double>& x, std::vector<double>& g) {
      const auto value = energy_->evaluate(x, eps, &g);
      const double e = value.energy + (hold_boundary ? penalty(x, g) : 0.0);
      for (size_t v = 0; v < roles_.size(); ++v)
        if (roles_[v] == SurfaceRole::Corner) g[3 * v] = g[3 * v + 1] = g[3 * v + 2] = 0;
      return e;
    };
    std::vector<double> scratch;
    RoundOutcome out;
    out.e_prev = evaluate(x_, scratch);
    LbfgsOptions lb;
    lb.max_iterations = std::min(round_limit_, std::max(1, options_.max_iterations - static_cast<int>(iterations_)));
    lb.gradient_tolerance = 1e-3;
    lb.relative_decrease = eps < 1e-9 ? 1e-9 : 1e-12;  // untangling rounds run to their bound
    // A polishing round (ε at its floor) also ends once its last kStallWindow iterations
    // lowered the energy by less than kStallDecrease of it: at that rate the round could not
    // reach the settle test's per-round 1e-4 anyway, and the next round (fresh targets) or the
    // local min-SJ pass does more.
    std::vector<double> history;
    const bool polishing = eps < 1e-9;
    lb.after_iteration = [&](int it, double f) {
      ++iterations_;
      if (it % 16 == 0) options_.progress.report(progress_at, "optimising");
      if (polishing) {
        history.push_back(f);
        const size_t k = history.size();
        if (k > static_cast<size_t>(kStallWindow) && history[k - 1 - kStallWindow] - f < kStallDecrease * std::abs(f)) return true;
      }
      return out_of_budget();
    };
    minimize_lbfgs(evaluate, x_, lb);
    const auto value = energy_->evaluate(x_, eps, nullptr);
    out.barrier = eps < 1e-9;
    out.e = evaluate(x_, scratch);
    out.min_det = value.min_det;
    const double sigma = std::max(1.0 - out.e / out.e_prev, kMinSigma);
    const double mu = (1.0 - sigma) * regularised_determinant(value.min_det, eps);
    eps = value.min_det < mu ? 2.0 * std::sqrt(mu * (mu - value.min_det)) : 1e-10;
    return out;
  }

  // Rounds until no corner is inverted and the energy settles, or the budget ends. Once
  // untangled, rounds only polish: with a fixed boundary the energy settles; with a sliding one
  // re-projection between rounds keeps it moving a little, so it stops when a round improves
  // on the last one's result by less than 0.1 %. Progress runs over [p0, p1].
  void untangle(bool hold_boundary, double p0, double p1) {
    for (int round = 0; round < kMaxRounds && !out_of_budget(); ++round) {
      const double at = p0 + (p1 - p0) * round / kMaxRounds;
      options_.progress.report(at, "optimising");
      if (hold_boundary) update_targets();
      const RoundOutcome r = untangle_round(hold_boundary, at);
      if (!r.barrier || r.min_det <= 0) continue;
      if (!hold_boundary && std::abs(r.e_prev - r.e) / r.e < 1e-4) break;
      if (hold_boundary && last_round_energy_ > 0 && (last_round_energy_ - r.e) / r.e < 1e-3) break;
      last_round_energy_ = r.e;
    }
  }

  const HexMesh& mesh_;
  const SurfaceModel& surface_;
  const OptimizeOptions& options_;
  Clock::time_point start_;
  std::vector<SurfaceRole> roles_;
  std::vector<int32_t> curves_;
  Point3 centre_{};
  double unit_ = 1;
  std::vector<double> x_, vertex_size_, targets_, directions_, anchors_;
  std::vector<int64_t> held_;
  mutable std::vector<SurfaceModel::NearbyTriangles> nearby_;  // per held vertex: triangles near it
  std::unique_ptr<HexFoldoverFreeEnergy> energy_;
  std::unique_ptr<SurfaceCoverage> coverage_;  // null when no boundary vertex slides
  std::vector<double> coverage_tolerance_, coverage_weight_;
  int64_t iterations_ = 0;
  int64_t phase_limit_ = -1;  // ≥ 0: the current phase ends at this iteration count
  bool stopped_ = false;
  double eps_ = 1.0;
  double boundary_weight_ = kBoundaryWeight;
  double last_round_energy_ = 0;
  int round_limit_ = kInnerIterations;  // L-BFGS iterations per round
};

void check_options(const OptimizeOptions& options) {
  if (options.max_iterations < 1)
    throw Error(ErrorCode::InvalidArgument, "max_iterations must be at least 1, not " + std::to_string(options.max_iterations));
  if (!(options.time_limit_seconds >= 0))
    throw Error(ErrorCode::InvalidArgument, "time_limit_seconds must be ≥ 0");
  if (static_cast<int>(options.boundary) < 0 || static_cast<int>(options.boundary) > 2)
    throw Error(ErrorCode::OutOfRange, "unknown boundary mode " + std::to_string(static_cast<int>(options.boundary)));
}

}  // namespace

OptimizeReport measure_mesh(const HexMesh& mesh, const SurfaceModel& surface, int threads) {
  const SjStats s = scaled_jacobian_stats(mesh, threads);
  OptimizeReport r;
  r.min_scaled_jacobian_before = r.min_scaled_jacobian = s.min;
  r.avg_scaled_jacobian_before = r.avg_scaled_jacobian = s.avg;
  r.inverted_before = r.inverted = s.inverted;
  r.hausdorff_relative = relative_boundary_distance(mesh, surface, threads);
  return r;
}

OptimizeResult optimize_mesh(const HexMesh& mesh, const OptimizeOptions& options) {
  // A mesh far from unit size (1e300, 1e-160) is optimised in exactly rescaled coordinates
  // (core/unit_scale.hpp): every reported quantity is relative, and the result scales back.
  if (const int e = unit_scale_exponent(mesh); e != 0)
    return with_mesh_scaled_back(optimize_mesh(scale_by_power_of_two(mesh, e), options), e);
  check_options(options);
  require_optimisable(mesh);
  SurfaceModelOptions so;
  so.feature_angle_degrees = options.feature_angle_degrees;
  so.detect_features = options.boundary == BoundaryMode::SurfaceFeatures;
  const SurfaceModel surface = SurfaceModel::from_hex_boundary(mesh, so);
  BoundaryConstraints constraints{surface.source_roles(), surface.source_curves()};
  return ConstrainedOptimiser(mesh, surface, constraints, options).run();
}

OptimizeResult optimize_mesh(const HexMesh& mesh, const SurfaceModel& surface, const BoundaryConstraints& constraints,
                             const OptimizeOptions& options) {
  check_options(options);
  require_optimisable(mesh);
  return ConstrainedOptimiser(mesh, surface, constraints, options).run();
}

}  // namespace hxs
