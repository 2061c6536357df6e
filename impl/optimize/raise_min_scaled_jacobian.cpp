// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/raise_min_scaled_jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/hex_reference.hpp"

namespace hxs {
namespace {

Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double normalized_det(const Point3& a, const Point3& b, const Point3& c) {
  const double l = std::sqrt(dot(a, a) * dot(b, b) * dot(c, c));
  return l > 0 ? dot(a, cross(b, c)) / l : -1.0;  // a collapsed corner counts as the worst
}

}  // namespace

double hex_scaled_jacobian(const Point3 (&p)[8]) {
  double m = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto& t = hex_ref::kCornerTripod[c];
    m = std::min(m, normalized_det(sub(p[t[0]], p[c]), sub(p[t[1]], p[c]), sub(p[t[2]], p[c])));
  }
  // Principal axes at the centre: sums of the 4 edges of each direction.
  Point3 axes[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int e = 0; e < 12; ++e) {
    const auto& ec = hex_ref::kEdgeCorners[e];
    const Point3 d = sub(p[ec[1]], p[ec[0]]);
    for (int a = 0; a < 3; ++a) axes[hex_ref::kEdgeDirection[e]][a] += d[a];
  }
  return std::min(m, normalized_det(axes[0], axes[1], axes[2]));
}

void raise_min_scaled_jacobian(std::vector<double>& x, const std::vector<int64_t>& hexes,
                               const std::vector<SurfaceRole>& roles, const std::vector<int32_t>& curves,
                               const SurfaceModel& surface, const RaiseMinOptions& options) {
  const int64_t nv = static_cast<int64_t>(x.size() / 3), nh = static_cast<int64_t>(hexes.size() / 8);
  if (nh == 0) return;
  std::vector<int64_t> offsets(static_cast<size_t>(nv + 1), 0), incident(static_cast<size_t>(8 * nh));
  for (int64_t v : hexes) ++offsets[v + 1];
  for (int64_t v = 0; v < nv; ++v) offsets[v + 1] += offsets[v];
  {
    std::vector<int64_t> fill(offsets.begin(), offsets.end() - 1);
    for (int64_t k = 0; k < 8 * nh; ++k) incident[fill[hexes[k]]++] = k / 8;
  }
  auto point = [&](int64_t v) { return Point3{x[3 * v], x[3 * v + 1], x[3 * v + 2]}; };
  auto hex_sj = [&](int64_t h) {
    Point3 p[8];
    for (int c = 0; c < 8; ++c) p[c] = point(hexes[8 * h + c]);
    return hex_scaled_jacobian(p);
  };
  auto local_min = [&](int64_t v) {
    double m = std::numeric_limits<double>::infinity();
    for (int64_t k = offsets[v]; k < offsets[v + 1]; ++k) m = std::min(m, hex_sj(incident[k]));
    return m;
  };
  auto local_size = [&](int64_t v) {  // mean length of the hex edges at v
    double s = 0;
    int n = 0;
    for (int64_t k = offsets[v]; k < offsets[v + 1]; ++k) {
      const int64_t h = incident[k];
      for (const auto& e : hex_ref::kEdgeCorners) {
        const int64_t a = hexes[8 * h + e[0]], b = hexes[8 * h + e[1]];
        if (a != v && b != v) continue;
        const Point3 d = sub(point(a), point(b));
        s += std::sqrt(dot(d, d));
        ++n;
      }
    }
    return n ? s / n : 0.0;
  };
  // How far the vertex being moved may leave the surface (max_off_surface, lift_share),
  // decided per vertex; 0: it stays on the surface.
  double off_limit = 0;
  auto place = [&](int64_t v, const Point3& p) {
    if (roles[v] == SurfaceRole::Curve) return surface.project_to_curve(curves[v], p);
    if (roles[v] != SurfaceRole::Surface) return p;
    const Point3 s = surface.project_to_surface(p);
    if (!(off_limit > 0)) return s;
    // At most off_limit from the surface, along the way back to it.
    const Point3 d = sub(p, s);
    const double l = std::sqrt(dot(d, d));
    if (l <= off_limit) return p;
    const double f = off_limit / l;
    return Point3{s[0] + f * d[0], s[1] + f * d[1], s[2] + f * d[2]};
  };

  const std::vector<double> initial = options.max_boundary_slide > 0 ? x : std::vector<double>();
  auto within_slide = [&](int64_t v, const Point3& p, double size) {
    if (options.max_boundary_slide <= 0 || roles[v] == SurfaceRole::Interior) return true;
    const Point3 d = sub(p, {initial[3 * v], initial[3 * v + 1], initial[3 * v + 2]});
    return dot(d, d) <= options.max_boundary_slide * options.max_boundary_slide * size * size;
  };
  std::vector<double> sj(static_cast<size_t>(nh));
  std::vector<int64_t> order(static_cast<size_t>(nh));
  std::vector<uint8_t> mark(static_cast<size_t>(nv), 0);
  double previous_min = -std::numeric_limits<double>::infinity();
  int flat_sweeps = 0;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    options.progress.report(static_cast<double>(sweep) / options.max_sweeps, "raising the minimum scaled Jacobian");
    for (int64_t h = 0; h < nh; ++h) sj[h] = hex_sj(h);
    std::iota(order.begin(), order.end(), 0);
    const int64_t take = std::min<int64_t>(nh, options.max_worst_hexes);
    std::partial_sort(order.begin(), order.begin() + take, order.end(),
                      [&](int64_t a, int64_t b) { return sj[a] < sj[b] || (sj[a] == sj[b] && a < b); });
    // Work on the worst hexes (at most max_worst_hexes, all within `band` of the minimum or
    // among the worst 1%): the very worst may be pinned by its constraints while others
    // around it can still improve.
    const double current = sj[order[0]];
    // Stop when two sweeps in a row lift the minimum by less than 1e-4.
    if (sweep > 0 && current < previous_min + 1e-4) {
      if (++flat_sweeps >= 2) break;
    } else {
      flat_sweeps = 0;
    }
    previous_min = std::max(previous_min, current);
    const double cutoff = std::max(current + options.band, sj[order[std::max<int64_t>(0, take / 50 - 1)]]);
    std::vector<int64_t> active;
    for (int64_t k = 0; k < take && sj[order[k]] <= cutoff; ++k)
      for (int c = 0; c < 8; ++c) {
        const int64_t v = hexes[8 * order[k] + c];
        if (!mark[v] && roles[v] != SurfaceRole::Corner) mark[v] = 1, active.push_back(v);
      }
    std::sort(active.begin(), active.end());
    int64_t moves = 0;
    for (int64_t v : active) {
      mark[v] = 0;
      // Move directions: 3 axes for free vertices, the tangent plane's 2 for surface ones, the
      // curve's tangent for curve ones (both senses of each).
      Point3 dirs[3];
      int ndirs = 0;
      if (roles[v] == SurfaceRole::Interior) {
        dirs[0] = {1, 0, 0}, dirs[1] = {0, 1, 0}, dirs[2] = {0, 0, 1};
        ndirs = 3;
      } else {
        const auto proj = roles[v] == SurfaceRole::Curve ? surface.project_to_curve_with_tangent(curves[v], point(v))
                                                         : surface.project_to_surface_with_normal(point(v));
        const Point3 n = proj.direction;
        if (dot(n, n) == 0) continue;
        if (roles[v] == SurfaceRole::Curve) {
          dirs[0] = n;
          ndirs = 1;
        } else {
          const Point3 helper = std::abs(n[0]) < 0.9 ? Point3{1, 0, 0} : Point3{0, 1, 0};
          Point3 t1 = cross(n, helper);
          const double l = std::sqrt(dot(t1, t1));
          t1 = {t1[0] / l, t1[1] / l, t1[2] / l};
          dirs[0] = t1;
          dirs[1] = cross(n, t1);
          ndirs = 2;
        }
      }
      double best = local_min(v);
      const Point3 start = point(v);
      Point3 at = start;
      const double size = local_size(v);
      off_limit = 0;
      if (roles[v] == SurfaceRole::Surface) {
        if (best <= 0) off_limit = options.max_off_surface;
        else if (best < options.lift_below) off_limit = options.lift_share * size;
      }
      if (off_limit > 0) dirs[ndirs++] = cross(dirs[0], dirs[1]);  // the normal
      double step = 0.2 * size;
      const double min_step = 1e-3 * size;
      for (int tries = 0; tries < 16 && step > min_step; ++tries) {
        bool moved = false;
        for (int d = 0; d < ndirs && !moved; ++d)
          for (double sense : {1.0, -1.0}) {
            const Point3 cand = place(v, {at[0] + sense * step * dirs[d][0], at[1] + sense * step * dirs[d][1],
                                          at[2] + sense * step * dirs[d][2]});
            if (best > 0 && !within_slide(v, cand, size)) continue;  // untangling may go further
            for (int a = 0; a < 3; ++a) x[3 * v + a] = cand[a];
            const double m = local_min(v);
            if (m > best + 1e-5) {  // a real gain, not round-off
              best = m;
              at = cand;
              moved = true;
              ++moves;
              break;
            }
          }
        for (int a = 0; a < 3; ++a) x[3 * v + a] = at[a];
        if (!moved) step *= 0.5;
      }
    }
    if (moves == 0) break;
  }
}

}  // namespace hxs
