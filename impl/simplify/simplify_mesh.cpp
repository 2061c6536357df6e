// SPDX-License-Identifier: BSD-3-Clause
#include "simplify/simplify_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "core/unit_scale.hpp"
#include "core/validate_mesh.hpp"
#include "param/carry_boundary_constraints.hpp"
#include "param/fit_boundary_to_surface.hpp"
#include "param/resample_base_complex.hpp"
#include "param/sheet_layer_counts.hpp"
#include "simplify/chord_diagonals.hpp"
#include "simplify/collapse_removal.hpp"
#include "simplify/removal_checks.hpp"
#include "simplify/removal_ranking.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct Context {
  const SimplifyOptions& options;
  const SurfaceModel& model;
  TopologyInvariants invariants;
  int64_t target_hexes = 0;
  RankingWeights weights;
};

bool has_degenerate_component(const Structure& s) {
  for (int64_t c = 0; c < s.base_complex.num_components(); ++c)
    if (s.base_complex.is_degenerate(ComponentId(c))) return true;
  return false;
}

// The layer count of every sheet as the mesh has it now.
std::vector<int64_t> current_layers(const Structure& s) {
  const BaseComplex& bc = s.base_complex;
  std::vector<int64_t> layers(s.sheets.sheets.size(), 1);
  for (int64_t c = 0; c < bc.num_components(); ++c) {
    if (bc.is_degenerate(ComponentId(c))) continue;
    for (int a = 0; a < 3; ++a) {
      const int32_t edge = block_edge(bc, static_cast<int32_t>(c), a, 0, 0);
      layers[static_cast<size_t>(s.sheets.edge_sheet[static_cast<size_t>(edge)])] = bc.component_dims[static_cast<size_t>(c)][static_cast<size_t>(a)];
    }
  }
  return layers;
}

MeshState resample(const MeshState& state, const Structure& s, const std::vector<int64_t>& layers, const SurfaceModel* project_on) {
  ResampledMesh r = resample_base_complex(state.mesh, s, layers);
  BoundaryConstraints c = carry_boundary_constraints(r, s, state.constraints);
  if (!project_on) return {std::move(r.mesh), std::move(c)};
  std::vector<double> xyz = project_onto_surface(r.mesh, c, *project_on);
  HexMesh projected(std::move(xyz), r.mesh.hexes());
  std::vector<double> fitted = fit_boundary_to_surface(projected, c, *project_on);
  return {HexMesh(std::move(fitted), r.mesh.hexes()), std::move(c)};
}

struct Step {
  std::string reason;  // empty: applied
  MeshState state;
  Structure structure;
};

// A chord whose cross-section is not square: give its two crossing sheets the larger layer
// count, then find the chord again in the re-sampled mesh through one of its middle patches.
std::string equalize_chord(const MeshState& state, const Structure& s, int32_t chord, MeshState* out, Structure* out_s,
                           int32_t* out_chord) {
  const BaseComplex& bc = s.base_complex;
  const BaseComplexSubset& ch = s.chords.chords[static_cast<size_t>(chord)];
  const int32_t c0 = ch.components[0];
  const int a = member_axis(ch, 0);
  if (a < 0) return "the chord crosses a component twice";
  const int32_t su = s.sheets.edge_sheet[static_cast<size_t>(block_edge(bc, c0, (a + 1) % 3, 0, 0))];
  const int32_t sv = s.sheets.edge_sheet[static_cast<size_t>(block_edge(bc, c0, (a + 2) % 3, 0, 0))];
  std::vector<int64_t> layers = current_layers(s);
  const int64_t n = std::max(layers[static_cast<size_t>(su)], layers[static_cast<size_t>(sv)]);
  layers[static_cast<size_t>(su)] = layers[static_cast<size_t>(sv)] = n;
  ResampledMesh r = resample_base_complex(state.mesh, s, layers);
  const int32_t patch = ch.middle[0];
  int64_t probe = -1;
  for (size_t v = 0; v < r.vertex_entity.size() && probe < 0; ++v)
    if (r.vertex_entity[v] == BaseComplexEntity::Patch && r.vertex_entity_id[v] == patch) probe = static_cast<int64_t>(v);
  if (probe < 0) return "the chord's middle patch has no inner vertex after re-sampling";
  out->constraints = carry_boundary_constraints(r, s, state.constraints);
  out->mesh = std::move(r.mesh);
  *out_s = extract_structure(out->mesh);
  const BaseComplex& nbc = out_s->base_complex;
  std::vector<int32_t> quad_patch(static_cast<size_t>(out->mesh.topology().num_quads()), -1);
  for (int64_t p = 0; p < nbc.num_patches(); ++p)
    for (QuadId q : nbc.patch_quad_list(PatchId(p))) quad_patch[static_cast<size_t>(q.value())] = static_cast<int32_t>(p);
  const HexTopology& t = out->mesh.topology();
  for (HexId h : t.vertex_hexes(VertexId(probe)))
    for (int f = 0; f < hex_ref::kFaces; ++f) {
      const QuadId q = t.hex_quad(h, f);
      const auto qv = t.quad_vertices(q);
      if (quad_patch[static_cast<size_t>(q.value())] < 0 || std::find(qv.begin(), qv.end(), VertexId(probe)) == qv.end()) continue;
      *out_chord = out_s->chords.patch_chord[static_cast<size_t>(quad_patch[static_cast<size_t>(q.value())])];
      return {};
    }
  return "the chord was not found again after re-sampling";
}

bool square_cross_section(const Structure& s, int32_t chord) {
  const BaseComplexSubset& ch = s.chords.chords[static_cast<size_t>(chord)];
  for (size_t k = 0; k < ch.components.size(); ++k) {
    const int a = member_axis(ch, k);
    if (a < 0) return false;
    const auto& d = s.base_complex.component_dims[static_cast<size_t>(ch.components[k])];
    if (d[static_cast<size_t>((a + 1) % 3)] != d[static_cast<size_t>((a + 2) % 3)]) return false;
  }
  return true;
}

// Applies one removal to a state: collapse, the hard constraints, the structure of the result
// and the re-parameterisation. Deterministic, so replaying a recorded removal rebuilds a state.
Step apply_removal(const MeshState& state, const Structure& s, const Removal& removal, const Context& ctx) {
  Step step;
  try {
    const MeshState* base = &state;
    const Structure* base_s = &s;
    Removal r = removal;
    MeshState equalized;
    Structure equalized_s;
    if (r.kind == RemovalKind::Chord && !square_cross_section(s, r.id)) {
      step.reason = equalize_chord(state, s, r.id, &equalized, &equalized_s, &r.id);
      if (!step.reason.empty()) return step;
      if (!square_cross_section(equalized_s, r.id)) return step.reason = "the chord's cross-section cannot be made square", step;
      base = &equalized;
      base_s = &equalized_s;
      // The recorded diagonal refers to the re-sampled chord's first component.
    }
    CollapseOutcome collapsed = collapse_removal(*base, *base_s, r, ctx.options.strict_features);
    if (!collapsed.applied) return step.reason = collapsed.reason, step;
    step.reason = check_removal_result(collapsed.state.mesh, ctx.invariants);
    if (!step.reason.empty()) return step;
    const Structure collapsed_s = extract_structure(collapsed.state.mesh);
    if (has_degenerate_component(collapsed_s)) return step.reason = "a component of the result would not be a cuboid", step;
    if (collapsed_s.base_complex.num_components() >= s.base_complex.num_components())
      return step.reason = "the removal would not reduce the base-complex", step;
    const std::vector<int64_t> layers = sheet_layer_counts(collapsed.state.mesh, collapsed_s, ctx.target_hexes);
    step.state = resample(collapsed.state, collapsed_s, layers, &ctx.model);
    step.structure = extract_structure(step.state.mesh);
    if (step.structure.base_complex.num_components() != collapsed_s.base_complex.num_components() || has_degenerate_component(step.structure))
      return step.reason = "re-parameterisation changed the base-complex", step;
  } catch (const Error& e) {
    if (e.code() == ErrorCode::Cancelled) throw;
    step.reason = e.what();
  }
  return step;
}

uint64_t tie_break(uint64_t seed, uint64_t id) {
  if (seed == 0) return id;
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (id + 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

struct Ranked {
  double weight;
  uint64_t tie;
  Removal removal;
  bool operator<(const Ranked& o) const { return std::tie(weight, tie) < std::tie(o.weight, o.tie); }
};

void add_chord(const Structure& s, const RankingGeometry& g, int32_t chord, const Context& ctx, std::vector<Ranked>* out) {
  if (!square_cross_section(s, chord)) {  // the diagonal is chosen after equalising; rank by the better one
    const double w = std::min(rank_chord(s, g, chord, 0, ctx.weights), rank_chord(s, g, chord, 1, ctx.weights));
    if (std::isfinite(w)) out->push_back({w, tie_break(ctx.options.seed, 2 * static_cast<uint64_t>(chord)), {RemovalKind::Chord, chord, 0}});
    return;
  }
  for (int d = 0; d < 2; ++d) {
    const double w = rank_chord(s, g, chord, d, ctx.weights);
    if (std::isfinite(w)) out->push_back({w, tie_break(ctx.options.seed, 2 * static_cast<uint64_t>(chord) + d), {RemovalKind::Chord, chord, d}});
  }
}

// The chords at a sheet's tangled and tangent regions (Fig. 6.7, Fig. 6.11).
std::vector<int32_t> region_chords(const Structure& s, const BaseComplexSubset& sheet) {
  const BaseComplex& bc = s.base_complex;
  std::vector<int32_t> patches;
  for (int32_t c : sheet.tangled_components)
    for (int32_t p : bc.component_sides[static_cast<size_t>(c)]) patches.push_back(p);
  for (int32_t e : sheet.tangent_edges)
    for (PatchId p : bc.edge_patch_list(BaseEdgeId(e))) patches.push_back(p.value());
  patches.insert(patches.end(), sheet.tangent_patches.begin(), sheet.tangent_patches.end());
  if (!sheet.tangent_nodes.empty())
    for (int64_t p = 0; p < bc.num_patches(); ++p)
      for (int k = 0; k < 4; ++k)
        if (std::binary_search(sheet.tangent_nodes.begin(), sheet.tangent_nodes.end(), bc.patch_nodes[static_cast<size_t>(4 * p + k)])) {
          patches.push_back(static_cast<int32_t>(p));
          break;
        }
  std::vector<int32_t> chords;
  for (int32_t p : patches) chords.push_back(s.chords.patch_chord[static_cast<size_t>(p)]);
  std::sort(chords.begin(), chords.end());
  chords.erase(std::unique(chords.begin(), chords.end()), chords.end());
  return chords;
}

// The removal sequence: states kept within the memory budget, the others rebuilt on demand.
class Sequence {
 public:
  Sequence(MeshState first, int64_t budget) : budget_(budget) {
    bytes_ = first.memory_bytes();
    states_.push_back(std::move(first));
  }
  size_t size() const { return states_.size(); }
  const std::vector<Removal>& removals() const { return removals_; }

  void push(const Removal& r, MeshState s) {
    removals_.push_back(r);
    bytes_ += s.memory_bytes();
    states_.push_back(std::move(s));
    // Over budget: keep every 2nd, then 4th ... state (the first and last always).
    while (bytes_ > budget_ && stride_ < static_cast<int64_t>(states_.size())) {
      stride_ *= 2;
      for (size_t i = 1; i + 1 < states_.size(); ++i)
        if (states_[i] && static_cast<int64_t>(i) % stride_ != 0) {
          bytes_ -= states_[i]->memory_bytes();
          states_[i].reset();
        }
    }
  }

  MeshState get(size_t i, const Context& ctx) const {
    if (states_[i]) return *states_[i];
    size_t j = i;
    while (!states_[j]) --j;
    MeshState state = *states_[j];
    Structure s = extract_structure(state.mesh);
    for (; j < i; ++j) {
      Step step = apply_removal(state, s, removals_[j], ctx);
      if (!step.reason.empty()) throw Error(ErrorCode::Internal, "replaying removal " + std::to_string(j) + " failed: " + step.reason);
      state = std::move(step.state);
      s = std::move(step.structure);
    }
    return state;
  }

 private:
  int64_t budget_;
  int64_t bytes_ = 0;
  int64_t stride_ = 1;
  std::vector<std::optional<MeshState>> states_;
  std::vector<Removal> removals_;
};

}  // namespace

SimplifyResult simplify_mesh(const HexMesh& mesh, const SimplifyOptions& options) {
  // Far from unit size: in exactly rescaled coordinates (core/unit_scale.hpp), then back; every
  // reported length is relative.
  if (const int e = unit_scale_exponent(mesh); e != 0)
    return with_mesh_scaled_back(simplify_mesh(scale_by_power_of_two(mesh, e), options), e);
  const Clock::time_point start = Clock::now();
  if (!(options.min_scaled_jacobian >= -1 && options.min_scaled_jacobian < 1))
    throw Error(ErrorCode::InvalidArgument, "the minimum scaled Jacobian must lie in [-1, 1)");
  if (!(options.max_boundary_distance > 0)) throw Error(ErrorCode::InvalidArgument, "the maximum boundary distance must be positive");
  if (options.target_components < 0 || options.target_hexes < 0 || options.max_valence < 0 || options.max_removals < 0 ||
      options.memory_budget_bytes < 0)
    throw Error(ErrorCode::InvalidArgument, "targets, limits and budgets must not be negative");
  if (!(options.target_ratio >= 0 && options.target_ratio < 1)) throw Error(ErrorCode::InvalidArgument, "the target ratio must lie in [0, 1)");
  if (options.max_candidates_per_step < 1 || options.optimize_iterations < 1)
    throw Error(ErrorCode::InvalidArgument, "candidates per step and optimiser iterations must be at least 1");
  if (!(options.time_limit_seconds >= 0) || !(options.optimize_time_limit_seconds >= 0))
    throw Error(ErrorCode::InvalidArgument, "time limits must not be negative");

  const Progress& progress = options.progress;
  progress.report(0.0, "checking the input");
  SurfaceModelOptions so;
  so.feature_angle_degrees = options.feature_angle_degrees;
  so.detect_features = options.features;
  const TopologyInvariants invariants = measure_invariants(mesh, options.max_valence);
  const SurfaceModel model = SurfaceModel::from_hex_boundary(mesh, so);
  const Context context{options, model, invariants, options.target_hexes > 0 ? options.target_hexes : mesh.num_hexes(), {}};

  SimplifyResult result;
  SimplifyReport& report = result.report;
  report.hexes_before = mesh.num_hexes();
  const OptimizeReport before = measure_mesh(mesh, model, options.threads);
  report.min_scaled_jacobian_before = before.min_scaled_jacobian;
  report.avg_scaled_jacobian_before = before.avg_scaled_jacobian;

  Structure structure = extract_structure(mesh, progress.slice(0.0, 0.02));
  report.components_before = structure.base_complex.num_components();
  int64_t target = options.target_components;
  if (options.target_ratio > 0)
    target = std::max<int64_t>(target, static_cast<int64_t>(std::ceil(static_cast<double>(report.components_before) * (1 - options.target_ratio))));
  const int64_t max_removals = options.max_removals > 0 ? options.max_removals : report.components_before;
  const int64_t budget = options.memory_budget_bytes > 0 ? options.memory_budget_bytes : (int64_t(1) << 30);

  // --- the removal sequence (Fig. 6.7)
  MeshState current{mesh, source_constraints(model, mesh.num_vertices())};
  Sequence sequence(current, budget);
  while (static_cast<int64_t>(sequence.removals().size()) < max_removals) {
    const int64_t components = structure.base_complex.num_components();
    if (components <= std::max<int64_t>(target, 1)) break;
    if (options.time_limit_seconds > 0 && seconds_since(start) > options.time_limit_seconds) {
      report.stopped_by_limit = true;
      break;
    }
    progress.report(0.02 + 0.58 * static_cast<double>(report.components_before - components) / static_cast<double>(report.components_before),
                    "removing sheets and chords");
    const RankingGeometry geometry = ranking_geometry(current.mesh, structure);
    std::vector<Ranked> sheets;
    for (size_t id = 0; id < structure.sheets.sheets.size(); ++id) {
      const double w = rank_sheet(structure, geometry, static_cast<int32_t>(id), context.weights);
      if (std::isfinite(w)) sheets.push_back({w, tie_break(options.seed, id), {RemovalKind::Sheet, static_cast<int32_t>(id), 0}});
    }
    std::sort(sheets.begin(), sheets.end());
    int tries = 0;
    std::optional<Step> accepted;
    Removal accepted_removal;
    auto attempt = [&](const Removal& r) {
      ++tries;
      Step step = apply_removal(current, structure, r, context);
      if (!step.reason.empty()) {
        ++report.rejected_removals;
        return false;
      }
      accepted = std::move(step);
      accepted_removal = r;
      return true;
    };
    for (const Ranked& candidate : sheets) {
      if (accepted || tries >= options.max_candidates_per_step) break;
      const BaseComplexSubset& sheet = structure.sheets.sheets[static_cast<size_t>(candidate.removal.id)];
      if (sheet.regular()) {
        attempt(candidate.removal);
        continue;
      }
      std::vector<Ranked> chords;
      for (int32_t chord : region_chords(structure, sheet)) add_chord(structure, geometry, chord, context, &chords);
      std::sort(chords.begin(), chords.end());
      for (const Ranked& c : chords)
        if (tries >= options.max_candidates_per_step || attempt(c.removal)) break;
    }
    if (!accepted) {  // no sheet could go: any chord
      std::vector<Ranked> chords;
      for (size_t id = 0; id < structure.chords.chords.size(); ++id) add_chord(structure, geometry, static_cast<int32_t>(id), context, &chords);
      std::sort(chords.begin(), chords.end());
      tries = 0;
      for (const Ranked& c : chords)
        if (tries >= options.max_candidates_per_step || attempt(c.removal)) break;
    }
    if (!accepted) break;
    (accepted_removal.kind == RemovalKind::Sheet ? report.sheet_removals : report.chord_removals)++;
    report.sequence_components.push_back(accepted->structure.base_complex.num_components());
    current = accepted->state;
    structure = std::move(accepted->structure);
    sequence.push(accepted_removal, std::move(accepted->state));
  }
  report.removals = static_cast<int64_t>(sequence.removals().size());

  // --- binary search for the simplest state that passes the test after optimisation
  OptimizeOptions oo;
  oo.boundary = options.features ? BoundaryMode::SurfaceFeatures : BoundaryMode::Surface;
  oo.feature_angle_degrees = options.feature_angle_degrees;
  oo.max_iterations = options.optimize_iterations;
  oo.time_limit_seconds = options.optimize_time_limit_seconds;
  oo.threads = options.threads;
  oo.coverage = CoverageMode::Always;  // a collapsed, re-laid boundary must not slide off parts of the input
  oo.polish_max_distance = options.max_boundary_distance;
  const int64_t n = report.removals;
  const int expected_tests = 2 + static_cast<int>(std::ceil(std::log2(static_cast<double>(n) + 1)));
  std::optional<OptimizeResult> best;
  auto evaluate = [&](int64_t index) {
    const double f0 = 0.6 + 0.38 * static_cast<double>(report.candidates.size()) / expected_tests;
    oo.progress = progress.slice(std::min(f0, 0.97), std::min(f0 + 0.38 / expected_tests, 0.98));
    oo.progress.report(0.0, "optimising a candidate");
    const MeshState state = sequence.get(static_cast<size_t>(index), context);
    // The input is taken as it is when it passes; other states are optimised, but kept as laid
    // when only that passes (the optimiser may move a coarse boundary).
    auto passes = [&](const OptimizeResult& r) {
      return r.report.inverted == 0 && r.report.min_scaled_jacobian > options.min_scaled_jacobian &&
             r.report.hausdorff_relative <= options.max_boundary_distance && validate_mesh(r.mesh).valid();
    };
    OptimizeResult optimised{state.mesh, measure_mesh(state.mesh, model, options.threads)};
    const OptimizeReport laid = optimised.report;
    if (index > 0 || !passes(optimised)) {
      OptimizeResult improved = optimize_mesh(state.mesh, model, state.constraints, oo);
      if (passes(improved) || !passes(optimised)) optimised = std::move(improved);
    }
    SimplifyCandidate c;
    c.index = index;
    c.components = index == 0 ? report.components_before : report.sequence_components[static_cast<size_t>(index - 1)];
    c.min_scaled_jacobian = optimised.report.min_scaled_jacobian;
    c.avg_scaled_jacobian = optimised.report.avg_scaled_jacobian;
    c.hausdorff_relative = optimised.report.hausdorff_relative;
    c.inverted = optimised.report.inverted;
    c.laid_min_scaled_jacobian = laid.min_scaled_jacobian;
    c.laid_hausdorff_relative = laid.hausdorff_relative;
    if (c.inverted > 0) c.reason = std::to_string(c.inverted) + " hexes stay inverted";
    else if (!(c.min_scaled_jacobian > options.min_scaled_jacobian)) c.reason = "min scaled Jacobian " + std::to_string(c.min_scaled_jacobian) + " is not above the threshold";
    else if (!(c.hausdorff_relative <= options.max_boundary_distance)) c.reason = "boundary distance " + std::to_string(c.hausdorff_relative) + " exceeds the maximum";
    else if (!validate_mesh(optimised.mesh).valid()) c.reason = "the optimised mesh has degenerate hexes";
    c.passed = c.reason.empty();
    report.candidates.push_back(c);
    if (c.passed && (!best || index > report.chosen_index)) {
      best = std::move(optimised);
      report.chosen_index = index;
    }
    return c.passed;
  };
  if (!evaluate(n)) {
    int64_t lo = 0, hi = n;  // hi fails; lo is not known yet
    while (hi - lo > 1) {
      const int64_t mid = lo + (hi - lo) / 2;
      if (evaluate(mid)) lo = mid;
      else hi = mid;
    }
    if (report.chosen_index < 0 && lo == 0 && n > 0) evaluate(0);
  }
  if (best) {
    result.mesh = std::move(best->mesh);
    report.passed = true;
    report.min_scaled_jacobian = best->report.min_scaled_jacobian;
    report.avg_scaled_jacobian = best->report.avg_scaled_jacobian;
    report.hausdorff_relative = best->report.hausdorff_relative;
    report.hexes = result.mesh.num_hexes();
    report.components_after = report.chosen_index == 0 ? report.components_before
                                                       : report.sequence_components[static_cast<size_t>(report.chosen_index - 1)];
  }
  report.seconds = seconds_since(start);
  progress.report(1.0, "simplifying");
  return result;
}

}  // namespace hxs
