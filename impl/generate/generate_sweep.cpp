// SPDX-License-Identifier: BSD-3-Clause
#include "generate/generate_sweep.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/error.hpp"
#include "core/validate_mesh.hpp"
#include "generate/assemble_swept_mesh.hpp"
#include "generate/boundary_distance_relative.hpp"
#include "generate/cgal_lscm.hpp"
#include "generate/cgal_medial_axis_corners.hpp"
#include "generate/check_closed_surface.hpp"
#include "generate/check_self_intersections.hpp"
#include "generate/extract_level_set.hpp"
#include "generate/find_saddles.hpp"
#include "generate/harmonic_field.hpp"
#include "generate/improve_swept_mesh.hpp"
#include "generate/refine_surface.hpp"
#include "generate/select_extrema.hpp"
#include "generate/slice_corners.hpp"
#include "generate/slice_measures.hpp"
#include "generate/smooth_swept_mesh.hpp"
#include "generate/surface_tree.hpp"
#include "generate/sweep_corners.hpp"
#include "generate/sweep_graph.hpp"
#include "generate/sweep_resolution.hpp"
#include "generate/tetgen_tetrahedralize.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

using Clock = std::chrono::steady_clock;
// Padding "auto" keeps an unpadded mesh whose minimum scaled Jacobian reaches this (issue 12's
// goal); below it the mesh is padded.
constexpr double kUnpaddedMinScaledJacobian = 0.2;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string point_text(const std::array<double, 3>& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", p[0], p[1], p[2]);
  return buf;
}

std::string value_text(double u) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", u);
  return buf;
}

// The sweep's levels: every component of each uniform level set, the first and last levels
// being the Dirichlet regions. Refuses non-disk components with a message naming the level and
// the nearest saddle.
std::vector<std::vector<Slice>> sweep_levels(const TetMesh& tets, const std::vector<double>& u,
                                             const std::vector<uint8_t>& in_min, const std::vector<uint8_t>& in_max,
                                             const std::vector<int64_t>& vertex_tet, int64_t count,
                                             const std::vector<SweepSaddle>& saddles, SweepReport& report,
                                             const Progress& progress) {
  std::vector<std::vector<Slice>> levels;
  auto nearest_saddle = [&](double value) {
    std::string text;
    double best = 1e300;
    for (const auto& s : saddles)
      if (std::abs(s.value - value) < best) {
        best = std::abs(s.value - value);
        text = " (nearest saddle of u: " + point_text(s.position) + " at u=" + value_text(s.value) + ")";
      }
    return text;
  };
  for (int64_t i = 0; i < count; ++i) {
    progress.report(0.15 + 0.25 * double(i) / double(count), "slicing");
    const double value = double(i) / double(count - 1);
    std::vector<Slice> parts = i == 0 ? extract_end_cap(tets.boundary, in_min, true, 0.0, vertex_tet)
                              : i == count - 1 ? extract_end_cap(tets.boundary, in_max, false, 1.0, vertex_tet)
                                               : extract_level_set(tets, u, value);
    report.max_slice_components = std::max<int64_t>(report.max_slice_components, static_cast<int64_t>(parts.size()));
    const char* end = i == 0 ? "the minimum (u=0) region" : i == count - 1 ? "the maximum (u=1) region" : nullptr;
    if (parts.empty())
      throw Error(ErrorCode::InvalidArgument,
                  end ? std::string(end) + " covers no whole surface triangle: give a larger radius or more vertices"
                      : "level set u=" + value_text(value) + " is empty");
    for (const Slice& part : parts)
      if (!part.is_disk())
        throw Error(ErrorCode::InvalidArgument,
                    (end ? std::string(end) : "level set u=" + value_text(value)) + " has a part that is not a disk (" +
                        std::to_string(part.boundary_loops.size()) + " boundary loops, Euler characteristic " +
                        std::to_string(part.euler) + ")" + (end ? "" : nearest_saddle(value)) +
                        ": the sweep needs disk-shaped slices; choose other extrema (§4.1.1), e.g. cut a handle "
                        "with the minimum and maximum sets on either side of it");
    levels.push_back(std::move(parts));
  }
  return levels;
}

// True when the rim of an end region (its boundary edges on the surface) is a sharp feature:
// the median dihedral angle across the rim edges exceeds 30 degrees (a cylinder's flat cap),
// as opposed to a smooth dome (a sphere's pole), whose rim vertices may slide on the surface.
bool rim_is_sharp(const TriangleSurface& surface, const std::vector<uint8_t>& in_set) {
  std::map<std::pair<int64_t, int64_t>, std::vector<int64_t>> edge_triangles;
  for (int64_t t = 0; t < surface.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int64_t a = surface.triangles[3 * t + k], b = surface.triangles[3 * t + (k + 1) % 3];
      edge_triangles[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  auto inside = [&](int64_t t) {
    return in_set[surface.triangles[3 * t]] && in_set[surface.triangles[3 * t + 1]] && in_set[surface.triangles[3 * t + 2]];
  };
  auto normal = [&](int64_t t) {
    const Eigen::Vector3d p0 = Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * surface.triangles[3 * t]]);
    const Eigen::Vector3d p1 = Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * surface.triangles[3 * t + 1]]);
    const Eigen::Vector3d p2 = Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * surface.triangles[3 * t + 2]]);
    return Eigen::Vector3d((p1 - p0).cross(p2 - p0).normalized());
  };
  std::vector<double> angles;
  for (const auto& [edge, tris] : edge_triangles)
    if (tris.size() == 2 && inside(tris[0]) != inside(tris[1]))
      angles.push_back(std::acos(std::clamp(normal(tris[0]).dot(normal(tris[1])), -1.0, 1.0)));
  if (angles.empty()) return true;
  std::nth_element(angles.begin(), angles.begin() + angles.size() / 2, angles.end());
  return angles[angles.size() / 2] > M_PI / 6;
}

// Layer slices of one tube: nw + 1 positions at uniform arc length, both ends included, each
// slice used at most once.
std::vector<int64_t> choose_layers(const std::vector<double>& arc, int64_t nw) {
  const int64_t n = static_cast<int64_t>(arc.size());
  std::vector<int64_t> layer(static_cast<size_t>(nw + 1));
  for (int64_t k = 0; k <= nw; ++k) {
    const double target = arc.back() * double(k) / double(nw);
    int64_t best = static_cast<int64_t>(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin());
    if (best > 0 && (best >= n || target - arc[best - 1] < arc[best] - target)) --best;
    const int64_t low = k == 0 ? 0 : layer[k - 1] + 1, high = n - 1 - (nw - k);
    layer[k] = k == nw ? n - 1 : std::clamp(best, low, high);
  }
  return layer;
}

// Per tube: arc length along its slices, mean side lengths (sides 0/2, 1/3) and inner offset.
struct TubeSize {
  std::vector<double> arc;
  double side_u = 0, side_v = 0, offset = 0;
};

}  // namespace

SweepResult generate_sweep(const TriangleSurface& input, const SweepOptions& options, const Progress& progress) {
  const auto start = Clock::now();
  SweepResult result;
  SweepReport& report = result.report;
  if (options.slices < 3 || options.slices > 100000)
    throw Error(ErrorCode::InvalidArgument, "slices must be in [3, 100000]");
  for (int64_t r : options.resolution)
    if (r < 0 || r > 100000) throw Error(ErrorCode::InvalidArgument, "resolution entries must be in [0, 100000]");
  const bool explicit_resolution = options.resolution[0] > 0 || options.resolution[1] > 0 || options.resolution[2] > 0;
  if (explicit_resolution && (options.resolution[0] < 1 || options.resolution[1] < 1 || options.resolution[2] < 1))
    throw Error(ErrorCode::InvalidArgument, "resolution needs nU, nV, nW >= 1 (or all 0 for target_hexes)");
  if (!explicit_resolution && (options.target_hexes < 10 || options.target_hexes > 100000000))
    throw Error(ErrorCode::InvalidArgument, "target_hexes must be in [10, 1e8]");
  if (!(options.edge_fraction >= 1e-4 && options.edge_fraction <= 0.2))
    throw Error(ErrorCode::InvalidArgument, "edge_fraction must be in [1e-4, 0.2]");
  if (!(options.interior_edge_fraction >= 0 && options.interior_edge_fraction <= 0.2))
    throw Error(ErrorCode::InvalidArgument, "interior_edge_fraction must be in [0, 0.2]");
  if (!(options.optimize_seconds >= 0 && options.optimize_seconds <= 1e6))
    throw Error(ErrorCode::InvalidArgument, "optimize_seconds must be in [0, 1e6]");
  if (options.optimize_iterations < 0 || options.optimize_iterations > 1000000)
    throw Error(ErrorCode::InvalidArgument, "optimize_iterations must be in [0, 1e6]");
  if (!(options.max_hausdorff_relative >= 0)) throw Error(ErrorCode::InvalidArgument, "max_hausdorff_relative must be >= 0");
  if (!(options.corner_ratio_epsilon >= 1) || options.svdsa_iterations < 0 || options.svdsa_iterations > 10000 ||
      options.smoothing_iterations < 0 || options.smoothing_iterations > 10000)
    throw Error(ErrorCode::InvalidArgument, "corner_ratio_epsilon must be >= 1 and iteration counts in [0, 10000]");
  if (options.padding < -1 || options.padding > 1) throw Error(ErrorCode::InvalidArgument, "padding must be -1, 0 or 1");

  // 1. Surface checks; unreferenced vertices dropped (TetGen would treat them as interior points).
  check_closed_surface(input);
  check_self_intersections(input);
  const ExtremaSets extrema_input = select_extrema(input, options);
  std::vector<int64_t> compact(static_cast<size_t>(input.num_vertices()), -1);
  TriangleSurface surface;
  for (int64_t id : input.triangles)
    if (compact[id] < 0) {
      compact[id] = surface.num_vertices();
      for (int d = 0; d < 3; ++d) surface.coordinates.push_back(input.coordinates[3 * id + d]);
    }
  for (int64_t id : input.triangles) surface.triangles.push_back(compact[id]);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int64_t v = 0; v < surface.num_vertices(); ++v) {
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * v]);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0)) throw Error(ErrorCode::InvalidMesh, "surface has zero extent");

  // 2. Tet mesh.
  progress.report(0.0, "tetrahedralize");
  auto t0 = Clock::now();
  const double boundary_edge = options.edge_fraction * diagonal;
  const RefinedSurface refined = refine_surface(surface, boundary_edge);
  TetMesh tets = tetgen_tetrahedralize(refined.surface, std::max(boundary_edge, options.interior_edge_fraction * diagonal));
  tets.boundary_source = refined.source;
  report.num_tets = tets.num_tets();
  double volume = 0;
  for (int64_t t = 0; t < tets.num_tets(); ++t) {
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k)
      e.col(k) = Eigen::Map<const Eigen::Vector3d>(&tets.coordinates[3 * tets.tets[4 * t + k + 1]]) -
                 Eigen::Map<const Eigen::Vector3d>(&tets.coordinates[3 * tets.tets[4 * t]]);
    volume += std::abs(e.determinant()) / 6.0;
  }
  report.num_tet_vertices = tets.num_vertices();
  report.seconds_tetrahedralize = seconds_since(t0);

  // 3. Harmonic field and saddles.
  progress.report(0.1, "harmonic field");
  t0 = Clock::now();
  // The Dirichlet sets on the refined boundary: the chosen input vertices and every point TetGen
  // added on an input triangle whose three corners are chosen.
  const TriangleSurface& boundary = tets.boundary;
  const int64_t nb = boundary.num_vertices();
  std::vector<uint8_t> in_min(static_cast<size_t>(nb), 0), in_max = in_min,
                       fixed(static_cast<size_t>(tets.num_vertices()), 0);
  std::vector<uint8_t> input_min(static_cast<size_t>(surface.num_vertices()), 0), input_max = input_min;
  for (int64_t v : extrema_input.minimum)
    if (compact[v] >= 0) input_min[compact[v]] = in_min[compact[v]] = 1;
  for (int64_t v : extrema_input.maximum)
    if (compact[v] >= 0) input_max[compact[v]] = in_max[compact[v]] = 1;
  for (int64_t f = 0; f < boundary.num_triangles(); ++f) {
    const int64_t* source = &surface.triangles[3 * tets.boundary_source[f]];
    const bool whole_min = input_min[source[0]] && input_min[source[1]] && input_min[source[2]];
    const bool whole_max = input_max[source[0]] && input_max[source[1]] && input_max[source[2]];
    for (int k = 0; k < 3; ++k) {
      if (whole_min) in_min[boundary.triangles[3 * f + k]] = 1;
      if (whole_max) in_max[boundary.triangles[3 * f + k]] = 1;
    }
  }
  std::vector<int64_t> zero_set, one_set;
  for (int64_t v = 0; v < nb; ++v) {
    if (in_min[v]) zero_set.push_back(v), fixed[v] = 1;
    if (in_max[v]) one_set.push_back(v), fixed[v] = 1;
  }
  if (zero_set.empty() || one_set.empty())
    throw Error(ErrorCode::InvalidArgument, "an extremum set has only vertices that no triangle uses");
  const std::vector<double> u = harmonic_field(tets, zero_set, one_set);
  report.saddles = find_saddles(tets, boundary, u, fixed);

  report.seconds_harmonic = seconds_since(t0);

  // 4. Levels, the sweep graph, corners and resolution; sliced again (once) when a tube needs
  //    more layers than it has slices.
  std::vector<int64_t> vertex_tet(static_cast<size_t>(nb), -1);
  for (int64_t t = 0; t < tets.num_tets(); ++t)
    for (int k = 0; k < 4; ++k)
      if (tets.tets[4 * t + k] < nb && vertex_tet[tets.tets[4 * t + k]] < 0) vertex_tet[tets.tets[4 * t + k]] = t;
  int64_t slice_count = options.slices;
  std::vector<std::vector<Slice>> levels;
  std::vector<std::vector<std::vector<double>>> flats;
  SweepGraph graph;
  SweepCorners corners;
  SweepLayout layout;
  for (int attempt = 0; attempt < 2; ++attempt) {
    t0 = Clock::now();
    levels = sweep_levels(tets, u, in_min, in_max, vertex_tet, slice_count, report.saddles, report, progress);
    std::vector<double> values(static_cast<size_t>(slice_count));
    for (int64_t i = 0; i < slice_count; ++i) values[i] = double(i) / double(slice_count - 1);
    graph = build_sweep_graph(tets, u, levels, values);
    report.seconds_slicing += seconds_since(t0);
    auto slice = [&](const SliceRef& r) -> const Slice& { return levels[r.first][r.second]; };
    // The whole's layers stop short of a junction by about the inner-quad offset: the wall
    // between the branches then has about the height of the side patches it carries.
    for (size_t id = 0; id < graph.junctions.size(); ++id) {
      SweepTube& whole = graph.tubes[graph.junctions[id].whole];
      const bool at_end = whole.end_junction == static_cast<int64_t>(id);
      const Slice& edge = slice(at_end ? whole.slices.back() : whole.slices.front());
      const std::array<int64_t, 4> quarters = quarter_corners(edge, 0);
      const auto sides = slice_side_lengths(edge, quarters);
      const double gap = slice_area(edge) / (2.0 * (sides[0] + sides[1] + sides[2] + sides[3]));
      double moved = 0;
      while (whole.slices.size() > 2 && moved < gap) {
        const size_t n = whole.slices.size();
        moved += at_end ? sweep_step(slice(whole.slices[n - 2]), slice(whole.slices[n - 1]))
                        : sweep_step(slice(whole.slices[0]), slice(whole.slices[1]));
        if (at_end) whole.slices.pop_back();
        else whole.slices.erase(whole.slices.begin());
      }
    }
    t0 = Clock::now();
    flats.assign(levels.size(), {});
    std::vector<std::vector<SliceCorners>> own(levels.size());
    int64_t medial_slices = 0, done = 0, total = 0;
    for (const auto& tube : graph.tubes) total += static_cast<int64_t>(tube.slices.size());
    for (size_t i = 0; i < levels.size(); ++i) flats[i].resize(levels[i].size()), own[i].resize(levels[i].size());
    for (const auto& tube : graph.tubes)
      for (const SliceRef& r : tube.slices) {
        progress.report(0.4 + 0.15 * double(done++) / double(total), "corners");
        const Slice& s = slice(r);
        auto& flat = flats[r.first][r.second] = cgal_lscm(s);
        // The two-endpoint medial-axis rule where it applies, else the PCA box (§4.2.1); the
        // eigenvalue ratio for Algorithm 2's ε test comes from the area moments either way.
        SliceCorners& c = own[r.first][r.second] = pca_box_corners(s, flat);
        const MedialCorners medial = medial_axis_corners(s, flat);
        if (medial.found) c.loop_index = medial.loop_index, ++medial_slices;
      }
    report.medial_axis_slices = medial_slices;
    corners = sweep_corners(levels, own, graph, options.corner_ratio_epsilon, options.svdsa_iterations);
    report.seconds_corners += seconds_since(t0);

    const int64_t nt = static_cast<int64_t>(graph.tubes.size());
    std::vector<TubeSize> sizes(static_cast<size_t>(nt));
    double offset_sum = 0, arc_sum = 0;
    for (int64_t t = 0; t < nt; ++t) {
      const auto& refs = graph.tubes[t].slices;
      TubeSize& z = sizes[t];
      z.arc.assign(refs.size(), 0.0);
      for (size_t i = 0; i < refs.size(); ++i) {
        if (i > 0) z.arc[i] = z.arc[i - 1] + sweep_step(slice(refs[i - 1]), slice(refs[i]));
        const auto sides = slice_side_lengths(slice(refs[i]), corners.corners[refs[i].first][refs[i].second]);
        const double weight = 1.0 / static_cast<double>(refs.size());
        z.side_u += weight * 0.5 * (sides[0] + sides[2]), z.side_v += weight * 0.5 * (sides[1] + sides[3]);
        // d_max / 3 is R/3 for a disk and W/6 for a strip; area / (2 · perimeter) lies between.
        z.offset += weight * slice_area(slice(refs[i])) / (2.0 * (sides[0] + sides[1] + sides[2] + sides[3]));
      }
      offset_sum += z.offset * std::max(z.arc.back(), 1e-12), arc_sum += std::max(z.arc.back(), 1e-12);
    }
    const double offset = offset_sum / arc_sum;
    layout.counts.assign(static_cast<size_t>(nt), {{1, 1}});
    std::vector<int64_t> nw(static_cast<size_t>(nt), 1);
    if (explicit_resolution) {
      if (nt != 1)
        throw Error(ErrorCode::InvalidArgument, "resolution (nU, nV, nW) needs a sweep without junctions; this one has " +
                                                    std::to_string(graph.junctions.size()) + ": give target_hexes instead");
      layout.counts[0] = {{options.resolution[0], options.resolution[1]}};
      nw[0] = options.resolution[2];
      layout.nr = std::max<int64_t>(1, std::llround((options.resolution[0] + options.resolution[1]) / 8.0));
    } else {
      // Cells of about one size h: Q's sides are about a side minus 2d, the side patches d thick.
      // Hexes = Σ nW · (nU·nV + 2·nR·(nU + nV)), decreasing in h: a few scaling steps hit the target.
      double h = std::cbrt(volume / static_cast<double>(options.target_hexes));
      for (int step = 0; step < 12; ++step) {
        std::vector<std::array<double, 2>> desired(static_cast<size_t>(nt));
        for (int64_t t = 0; t < nt; ++t)
          desired[t] = {{std::max(2.0, std::max(sizes[t].side_u - offset, 0.5 * sizes[t].side_u) / h),
                         std::max(2.0, std::max(sizes[t].side_v - offset, 0.5 * sizes[t].side_v) / h)}};
        layout.counts = solve_sweep_resolution(graph, corners.frames, desired);
        layout.nr = std::max<int64_t>(1, std::llround(offset / h));
        double count = 0;
        for (int64_t t = 0; t < nt; ++t) {
          const auto& c = layout.counts[t];
          nw[t] = std::max<int64_t>(1, std::llround(sizes[t].arc.back() / h));
          count += double(nw[t]) * double(c[0] * c[1] + 2 * layout.nr * (c[0] + c[1]));
        }
        h *= std::cbrt(count / static_cast<double>(options.target_hexes));
      }
    }
    double need = 1.0;  // how many times more slices the most demanding tube needs
    for (int64_t t = 0; t < nt; ++t)
      need = std::max(need, double(nw[t] + 1) / double(graph.tubes[t].slices.size()));
    if (need <= 1.0) {
      layout.layers.assign(static_cast<size_t>(nt), {});
      for (int64_t t = 0; t < nt; ++t)
        for (int64_t k : choose_layers(sizes[t].arc, nw[t])) layout.layers[t].push_back(graph.tubes[t].slices[k]);
      report.resolution = {{layout.counts[0][0], layout.counts[0][1], nw[0]}};
      break;
    }
    const int64_t more = static_cast<int64_t>(std::ceil(need * 1.25 * double(slice_count)));
    if (attempt == 1 || more > 100000)
      throw Error(ErrorCode::InvalidArgument, "the layers need " + std::to_string(more) + " slices, more than allowed");
    slice_count = more;
  }
  report.num_slices = slice_count;
  report.junctions = static_cast<int64_t>(graph.junctions.size());
  report.tubes = static_cast<int64_t>(graph.tubes.size());

  // 5. The hexes: five-patch grids on the layer slices, junction walls between branches.
  progress.report(0.55, "parameterize");
  t0 = Clock::now();
  const SurfaceTree tree(surface.coordinates, surface.triangles);
  layout.levels = &levels, layout.flats = &flats, layout.graph = &graph, layout.corners = &corners;
  layout.sharp_rim = {{rim_is_sharp(surface, input_min), rim_is_sharp(surface, input_max)}};
  SweptMesh swept = assemble_swept_mesh(layout, tree, progress);
  report.distance_field_layers = swept.distance_field_layers;
  std::vector<double>& coordinates = swept.coordinates;
  std::vector<int64_t>& hexes = swept.hexes;
  // Quads turn counter-clockwise about grad u and layers rise with u, so hexes are positive;
  // a majority vote guards the convention.
  int64_t negative = 0;
  for (size_t h = 0; h < hexes.size() / 8; ++h)
    if (min_corner_scaled_jacobian(coordinates, &hexes[8 * h]) < 0) ++negative;
  if (2 * negative > static_cast<int64_t>(hexes.size() / 8))
    for (size_t h = 0; h < hexes.size() / 8; ++h)
      for (int c = 0; c < 4; ++c) std::swap(hexes[8 * h + c], hexes[8 * h + 4 + c]);
  report.seconds_parameterize = seconds_since(t0);

  // 6. Smoothing (sharp rims fixed, boundary on the surface), padding, optimisation.
  progress.report(0.7, "smoothing");
  t0 = Clock::now();
  // Padding where some end is smooth: a non-sharp Dirichlet rim or a born / vanishing branch tip.
  bool smooth_end = !(layout.sharp_rim[0] && layout.sharp_rim[1]);
  for (const SweepTube& tube : graph.tubes)
    smooth_end = smooth_end || (tube.start_junction < 0 && tube.slices.front().first != 0) ||
                 (tube.end_junction < 0 && tube.slices.back().first + 1 != static_cast<int64_t>(levels.size()));
  bool pad = options.padding == 1, done = false;
  if (options.padding < 0 && smooth_end) {
    // Padding puts a layer of components over every boundary patch of the base complex (the
    // Y tube's 18 components become 50) and §4.4 pads only "if needed": first without it,
    // kept when its minimum scaled Jacobian (the checks' measure) reaches the goal's 0.2.
    std::vector<double> plain = coordinates;
    std::vector<int64_t> plain_hexes = hexes;
    std::vector<SmoothKind> plain_kinds = swept.kinds;
    RimCurves plain_rims = swept.rims;
    improve_swept_mesh(plain, plain_hexes, plain_kinds, plain_rims, surface, diagonal, false, options);
    QualityOptions qo;
    qo.threads = options.threads;
    const double plain_min =
        evaluate_mesh_quality(HexMesh(plain, plain_hexes), qo).summary(HexMetric::ScaledJacobian).min;
    if (plain_min >= kUnpaddedMinScaledJacobian) coordinates = std::move(plain), hexes = std::move(plain_hexes), done = true;
    else pad = true;
  }
  if (!done) report.padded = improve_swept_mesh(coordinates, hexes, swept.kinds, swept.rims, surface, diagonal, pad, options);
  report.seconds_smoothing = seconds_since(t0);

  // 7. Checks: valid manifold mesh, quality, structure, boundary distance.
  progress.report(0.85, "checks");
  t0 = Clock::now();
  HexMesh mesh(std::move(coordinates), std::move(hexes));
  const ValidationReport validation = validate_mesh(mesh);
  QualityOptions quality_options;
  quality_options.threads = options.threads;
  const QualityReport quality = evaluate_mesh_quality(mesh, quality_options);
  const MetricSummary& sj = quality.summary(HexMetric::ScaledJacobian);
  report.hexes = mesh.num_hexes();
  report.min_scaled_jacobian = sj.min;
  report.avg_scaled_jacobian = sj.mean;
  if (!validation.valid() || validation.boundary_components != 1 || !(sj.min > 0))
    throw Error(ErrorCode::NotConverged,
                "the swept mesh is not valid (" + std::to_string(validation.inverted_hexes.size()) + " inverted, " +
                    std::to_string(validation.degenerate_hexes.size()) + " degenerate hexes, " +
                    std::to_string(validation.non_manifold_vertices.size()) + " non-manifold vertices, min scaled "
                    "Jacobian " + std::to_string(sj.min) + "); try more slices, another resolution or other extrema");
  report.components = extract_structure(mesh).base_complex.num_components();
  report.hausdorff_relative = boundary_distance_relative(mesh, surface, tree, diagonal);
  if (options.max_hausdorff_relative > 0 && report.hausdorff_relative > options.max_hausdorff_relative)
    throw Error(ErrorCode::NotConverged,
                "the swept mesh's boundary is " + std::to_string(100 * report.hausdorff_relative) +
                    " % of the diagonal away from the surface (limit " + std::to_string(100 * options.max_hausdorff_relative) +
                    " %): the sweep misses parts of the shape; try other extrema or a finer resolution");
  report.seconds_checks = seconds_since(t0);
  report.seconds_total = seconds_since(start);
  progress.report(1.0, "done");
  result.mesh = std::move(mesh);
  return result;
}

}  // namespace hxs
