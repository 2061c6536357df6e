// SPDX-License-Identifier: BSD-3-Clause
#include "generate/generate_sweep.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/validate_mesh.hpp"
#include "generate/cgal_lscm.hpp"
#include "generate/cgal_medial_axis_corners.hpp"
#include "generate/check_closed_surface.hpp"
#include "generate/check_self_intersections.hpp"
#include "generate/corner_chains.hpp"
#include "generate/extract_level_set.hpp"
#include "generate/find_saddles.hpp"
#include "generate/five_patch_grid.hpp"
#include "generate/harmonic_field.hpp"
#include "generate/improve_swept_mesh.hpp"
#include "generate/inner_quad_layout.hpp"
#include "generate/select_extrema.hpp"
#include "generate/slice_corners.hpp"
#include "generate/smooth_swept_mesh.hpp"
#include "generate/square_map.hpp"
#include "generate/surface_tree.hpp"
#include "generate/tetgen_tetrahedralize.hpp"
#include "optimize/optimize_mesh.hpp"
#include "optimize/surface_model.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

using Clock = std::chrono::steady_clock;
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

Eigen::Vector3d centroid(const Slice& s) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0;
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = Eigen::Map<const Eigen::Vector3d>(&s.coordinates[3 * s.triangles[3 * t + k]]);
    const double a = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    c += a * (p[0] + p[1] + p[2]) / 3.0;
    area += a;
  }
  return area > 0 ? Eigen::Vector3d(c / area) : Eigen::Vector3d::Zero();
}

double area(const Slice& s) {
  double total = 0;
  for (int64_t t = 0; t < s.num_triangles(); ++t) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = Eigen::Map<const Eigen::Vector3d>(&s.coordinates[3 * s.triangles[3 * t + k]]);
    total += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
  }
  return total;
}

// How far the sweep moves from slice a to slice b: the smaller of the centroids' distance and
// the mean distance of b's boundary points to a's boundary. Near a small end region the level
// sets are nested domes sharing almost one rim; measuring by the centroid alone would put
// layers there that pinch to nothing at the rim.
double sweep_step(const Slice& a, const Slice& b) {
  const auto& la = a.boundary();
  const auto& lb = b.boundary();
  const size_t stride_a = std::max<size_t>(1, la.size() / 128), stride_b = std::max<size_t>(1, lb.size() / 128);
  double rim = 0;
  int64_t count = 0;
  for (size_t i = 0; i < lb.size(); i += stride_b) {
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(&b.coordinates[3 * lb[i]]);
    double best = 1e300;
    for (size_t j = 0; j < la.size(); j += stride_a)
      best = std::min(best, (Eigen::Map<const Eigen::Vector3d>(&a.coordinates[3 * la[j]]) - p).squaredNorm());
    rim += std::sqrt(best), ++count;
  }
  return std::min((centroid(a) - centroid(b)).norm(), count > 0 ? rim / double(count) : 0.0);
}

// Lengths of the four boundary sides between consecutive corners.
std::array<double, 4> side_lengths(const Slice& s, const std::array<int64_t, 4>& corners) {
  const auto& loop = s.boundary();
  const int64_t m = static_cast<int64_t>(loop.size());
  std::array<double, 4> out{};
  for (int j = 0; j < 4; ++j)
    for (int64_t i = corners[j]; i != corners[(j + 1) % 4]; i = (i + 1) % m)
      out[j] += (Eigen::Map<const Eigen::Vector3d>(&s.coordinates[3 * loop[i]]) -
                 Eigen::Map<const Eigen::Vector3d>(&s.coordinates[3 * loop[(i + 1) % m]])).norm();
  return out;
}

// The sweep's slices: one disk per level, ends = the Dirichlet caps. Refuses branching and
// non-disk levels with a message naming the level and the nearest saddle.
std::vector<Slice> sweep_slices(const TetMesh& tets, const TriangleSurface& surface, const std::vector<double>& u,
                                const std::vector<uint8_t>& in_min, const std::vector<uint8_t>& in_max, int64_t count,
                                const std::vector<SweepSaddle>& saddles, SweepReport& report, const Progress& progress) {
  std::vector<Slice> slices;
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
    progress.report(0.15 + 0.25 * double(i) / count, "slicing");
    const double value = double(i) / double(count - 1);
    std::vector<Slice> parts = i == 0 ? extract_end_cap(surface, in_min, true, 0.0)
                              : i == count - 1 ? extract_end_cap(surface, in_max, false, 1.0)
                                               : extract_level_set(tets, u, value);
    report.max_slice_components = std::max<int64_t>(report.max_slice_components, static_cast<int64_t>(parts.size()));
    const char* end = i == 0 ? "the minimum (u=0) region" : i == count - 1 ? "the maximum (u=1) region" : nullptr;
    if (parts.empty())
      throw Error(ErrorCode::InvalidArgument,
                  end ? std::string(end) + " covers no whole surface triangle: give a larger radius or more vertices"
                      : "level set u=" + value_text(value) + " is empty");
    if (parts.size() > 1)
      throw Error(end ? ErrorCode::InvalidArgument : ErrorCode::Unsupported,
                  end ? std::string(end) + " has " + std::to_string(parts.size()) +
                            " separate parts; choose one connected region per extremum"
                      : "level set u=" + value_text(value) + " has " + std::to_string(parts.size()) +
                            " components: the sweep branches" + nearest_saddle(value) +
                            "; bifurcations (saddle patches, §4.3.1) are not implemented yet, choose extrema "
                            "so that the shape sweeps without splitting");
    if (!parts[0].is_disk())
      throw Error(ErrorCode::InvalidArgument,
                  (end ? std::string(end) : "level set u=" + value_text(value)) + " is not a disk (" +
                      std::to_string(parts[0].boundary_loops.size()) + " boundary loops, Euler characteristic " +
                      std::to_string(parts[0].euler) + ")" + (end ? "" : nearest_saddle(value)) +
                      ": the sweep needs disk-shaped slices; choose other extrema (§4.1.1), e.g. cut a handle "
                      "with the minimum and maximum sets on either side of it");
    slices.push_back(std::move(parts[0]));
  }
  return slices;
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
  const TetMesh tets =
      tetgen_tetrahedralize(surface, options.edge_fraction * diagonal, options.interior_edge_fraction * diagonal);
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

  // 4. Slices, flattening and corners; sliced again (once) when the layers need more.
  int64_t slice_count = options.slices;
  std::vector<Slice> slices;
  std::vector<std::array<int64_t, 4>> corners;
  std::vector<std::vector<double>> flats;
  std::vector<double> arc;
  int64_t nu = 0, nv = 0, nw = 0, nr = 0;
  for (int attempt = 0; attempt < 2; ++attempt) {
    t0 = Clock::now();
    slices = sweep_slices(tets, boundary, u, in_min, in_max, slice_count, report.saddles, report, progress);
    report.seconds_slicing += seconds_since(t0);
    t0 = Clock::now();
    std::vector<SliceCorners> own;
    std::vector<const Slice*> chain;
    flats.clear();
    int64_t medial_slices = 0;
    for (size_t i = 0; i < slices.size(); ++i) {
      progress.report(0.4 + 0.15 * double(i) / slices.size(), "corners");
      flats.push_back(cgal_lscm(slices[i]));
      // The two-endpoint medial-axis rule where it applies, else the PCA box (§4.2.1); the
      // eigenvalue ratio for Algorithm 2's ε test comes from the area moments either way.
      own.push_back(pca_box_corners(slices[i], flats.back()));
      const MedialCorners medial = medial_axis_corners(slices[i], flats.back());
      if (medial.found) own.back().loop_index = medial.loop_index, ++medial_slices;
      chain.push_back(&slices[i]);
    }
    report.medial_axis_slices = medial_slices;
    corners = match_corner_chains(chain, own, options.corner_ratio_epsilon, options.svdsa_iterations);
    report.seconds_corners += seconds_since(t0);
    arc.assign(slices.size(), 0.0);
    double side_u = 0, side_v = 0, offset = 0;  // mean lengths of sides 0/2 and 1/3, and of d
    for (size_t i = 0; i < slices.size(); ++i) {
      if (i > 0) arc[i] = arc[i - 1] + sweep_step(slices[i - 1], slices[i]);
      const auto sides = side_lengths(slices[i], corners[i]);
      const double weight = 1.0 / static_cast<double>(slices.size());
      side_u += weight * 0.5 * (sides[0] + sides[2]), side_v += weight * 0.5 * (sides[1] + sides[3]);
      // d_max / 3 is R/3 for a disk and W/6 for a strip; area / (2 · perimeter) lies between.
      offset += weight * area(slices[i]) / (2.0 * (sides[0] + sides[1] + sides[2] + sides[3]));
    }
    if (explicit_resolution) {
      nu = options.resolution[0], nv = options.resolution[1], nw = options.resolution[2];
      nr = std::max<int64_t>(1, std::llround((nu + nv) / 8.0));
    } else {
      // Cells of about one size h: Q's sides are about a side minus 2d, the side patches d thick.
      // Hexes = nW · (nU·nV + 2·nR·(nU + nV)), decreasing in h: a few scaling steps hit the target.
      double h = std::cbrt(volume / static_cast<double>(options.target_hexes));
      for (int step = 0; step < 12; ++step) {
        nu = std::max<int64_t>(2, std::llround(std::max(side_u - offset, 0.5 * side_u) / h));
        nv = std::max<int64_t>(2, std::llround(std::max(side_v - offset, 0.5 * side_v) / h));
        nr = std::max<int64_t>(1, std::llround(offset / h));
        nw = std::max<int64_t>(1, std::llround(arc.back() / h));
        const double count = double(nw) * double(nu * nv + 2 * nr * (nu + nv));
        h *= std::cbrt(count / static_cast<double>(options.target_hexes));
      }
    }
    if (nw + 1 <= slice_count) break;
    if (attempt == 1 || 2 * nw + 1 > 100000)
      throw Error(ErrorCode::InvalidArgument, "nW = " + std::to_string(nw) + " needs more slices than allowed");
    slice_count = 2 * nw + 1;
  }
  report.num_slices = static_cast<int64_t>(slices.size());
  report.resolution = {{nu, nv, nw}};

  // 5. Layers at uniform arc length; per-slice mean-value maps carry the five-patch grid.
  t0 = Clock::now();
  const int64_t n_slices = static_cast<int64_t>(slices.size());
  std::vector<int64_t> layer(static_cast<size_t>(nw + 1));
  for (int64_t k = 0; k <= nw; ++k) {
    const double target = arc.back() * double(k) / double(nw);
    int64_t best = static_cast<int64_t>(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin());
    if (best > 0 && (best >= n_slices || target - arc[best - 1] < arc[best] - target)) --best;
    const int64_t low = k == 0 ? 0 : layer[k - 1] + 1, high = n_slices - 1 - (nw - k);
    layer[k] = k == nw ? n_slices - 1 : std::clamp(best, low, high);
  }
  const FivePatchGrid grid = five_patch_grid(nu, nv, nr, 1.0 / 6.0);
  const int64_t m = grid.num_points();
  std::vector<double> coordinates(static_cast<size_t>(3 * m * (nw + 1)));
  for (int64_t k = 0; k <= nw; ++k) {
    progress.report(0.55 + 0.15 * double(k) / (nw + 1), "parameterize");
    const SquareMap map(slices[layer[k]], corners[layer[k]]);
    const InnerQuad inner = inner_quad_layout(slices[layer[k]], flats[layer[k]], map.uv(), corners[layer[k]], grid);
    if (!inner.q_loop.empty()) ++report.distance_field_layers;
    const std::vector<double> square = inner.q_loop.empty() ? grid.points : place_five_patch_grid(grid, inner.q_loop);
    for (int64_t p = 0; p < m; ++p) {
      const auto x = map.point(square[2 * p], square[2 * p + 1]);
      for (int d = 0; d < 3; ++d) coordinates[3 * (k * m + p) + d] = x[d];
    }
  }
  std::vector<int64_t> hexes;
  hexes.reserve(static_cast<size_t>(8 * grid.num_quads() * nw));
  for (int64_t k = 0; k < nw; ++k)
    for (int64_t q = 0; q < grid.num_quads(); ++q) {
      for (int c = 0; c < 4; ++c) hexes.push_back(k * m + grid.quads[4 * q + c]);
      for (int c = 0; c < 4; ++c) hexes.push_back((k + 1) * m + grid.quads[4 * q + c]);
    }
  // Quads turn counter-clockwise about grad u and layers rise with u, so hexes are positive;
  // a majority vote guards the convention.
  int64_t negative = 0;
  for (size_t h = 0; h < hexes.size() / 8; ++h)
    if (min_corner_scaled_jacobian(coordinates, &hexes[8 * h]) < 0) ++negative;
  if (2 * negative > static_cast<int64_t>(hexes.size() / 8))
    for (size_t h = 0; h < hexes.size() / 8; ++h)
      for (int c = 0; c < 4; ++c) std::swap(hexes[8 * h + c], hexes[8 * h + 4 + c]);
  report.seconds_parameterize = seconds_since(t0);

  // 6. Smoothing: sharp cap rims fixed, boundary on the surface, interior free.
  progress.report(0.7, "smoothing");
  t0 = Clock::now();
  const SurfaceTree tree(surface.coordinates, surface.triangles);
  std::vector<SmoothKind> kinds(static_cast<size_t>(m * (nw + 1)), SmoothKind::Interior);
  const bool sharp_rim[2] = {rim_is_sharp(surface, input_min), rim_is_sharp(surface, input_max)};
  for (int64_t k = 0; k <= nw; ++k)
    for (int64_t p = 0; p < m; ++p) {
      const bool cap = k == 0 || k == nw;
      if (grid.on_boundary[p] && cap && sharp_rim[k == 0 ? 0 : 1]) kinds[k * m + p] = SmoothKind::Fixed;
      else if (grid.on_boundary[p] || cap) kinds[k * m + p] = SmoothKind::Surface;
    }
  const bool pad = options.padding == 1 || (options.padding < 0 && !(sharp_rim[0] && sharp_rim[1]));
  report.padded = improve_swept_mesh(coordinates, hexes, kinds, surface, diagonal, pad, options);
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
  // Two-sided boundary distance: hex boundary vertices to the input, input vertices to the
  // hex boundary (its quads split into triangles).
  std::map<std::array<int64_t, 4>, std::pair<int, std::array<int64_t, 4>>> faces;
  for (int64_t h = 0; h < mesh.num_hexes(); ++h)
    for (const auto& f : hex_ref::kFaceCorners) {
      std::array<int64_t, 4> ids, key;
      for (int c = 0; c < 4; ++c) ids[c] = mesh.hexes()[8 * h + f[c]];
      key = ids;
      std::sort(key.begin(), key.end());
      auto& entry = faces[key];
      entry.first++, entry.second = ids;
    }
  std::vector<int64_t> boundary_triangles;
  std::vector<uint8_t> boundary_vertex(static_cast<size_t>(mesh.num_vertices()), 0);
  for (const auto& [key, entry] : faces)
    if (entry.first == 1) {
      const auto& q = entry.second;
      boundary_triangles.insert(boundary_triangles.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
      for (int64_t v : q) boundary_vertex[v] = 1;
    }
  double hausdorff = 0;
  for (int64_t v = 0; v < mesh.num_vertices(); ++v)
    if (boundary_vertex[v]) hausdorff = std::max(hausdorff, tree.distance(Eigen::Map<const Eigen::Vector3d>(&mesh.coordinates()[3 * v])));
  const SurfaceTree hex_boundary(mesh.coordinates(), boundary_triangles);
  for (int64_t v = 0; v < surface.num_vertices(); ++v)
    hausdorff = std::max(hausdorff, hex_boundary.distance(Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * v])));
  report.hausdorff_relative = hausdorff / diagonal;
  if (options.max_hausdorff_relative > 0 && report.hausdorff_relative > options.max_hausdorff_relative)
    throw Error(ErrorCode::NotConverged,
                "the swept mesh's boundary is " + std::to_string(100 * report.hausdorff_relative) +
                    " % of the diagonal away from the surface (limit " + std::to_string(100 * options.max_hausdorff_relative) +
                    " %): the sweep misses parts of the shape (branches need the bifurcation stage); try other "
                    "extrema or a finer resolution");
  report.seconds_checks = seconds_since(t0);
  report.seconds_total = seconds_since(start);
  progress.report(1.0, "done");
  result.mesh = std::move(mesh);
  return result;
}

}  // namespace hxs
