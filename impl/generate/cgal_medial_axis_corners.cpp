// SPDX-License-Identifier: BSD-3-Clause
#include "generate/cgal_medial_axis_corners.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <list>
#include <utility>

#include "generate/slice_corners.hpp"

namespace hxs {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int64_t, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<int64_t, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// A resampled boundary that crosses itself is refused (exception), not repaired.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;
using Vec2 = Eigen::Vector2d;

constexpr int64_t kUnset = -1;

// Boundary resampled at uniform arc length (its arc positions kept to map back to the loop),
// then smoothed by a few binomial passes: the marching-tetrahedra boundary zig-zags at the tet
// size, which would grow spurious medial branches.
struct Resampled {
  std::vector<Vec2> points;
  std::vector<double> arc;     // arc length of each sample along the original loop
  std::vector<double> loop_arc;  // arc length of each original loop vertex
};

Resampled resample(const Slice& slice, const std::vector<double>& flat) {
  const auto& loop = slice.boundary();
  const size_t n = loop.size();
  Resampled r;
  r.loop_arc.assign(n + 1, 0.0);
  auto p = [&](size_t i) { return Vec2(flat[2 * loop[i % n]], flat[2 * loop[i % n] + 1]); };
  for (size_t i = 0; i < n; ++i) r.loop_arc[i + 1] = r.loop_arc[i] + (p(i + 1) - p(i)).norm();
  const double total = r.loop_arc[n];
  const size_t count = std::clamp<size_t>(n, 48, 256);
  size_t seg = 0;
  for (size_t k = 0; k < count; ++k) {
    const double target = total * double(k) / double(count);
    while (seg + 1 < n && r.loop_arc[seg + 1] < target) ++seg;
    const double span = r.loop_arc[seg + 1] - r.loop_arc[seg];
    const double t = span > 0 ? (target - r.loop_arc[seg]) / span : 0.0;
    r.points.push_back((1 - t) * p(seg) + t * p(seg + 1));
    r.arc.push_back(target);
  }
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<Vec2> next(count);
    for (size_t k = 0; k < count; ++k)
      next[k] = 0.25 * r.points[(k + count - 1) % count] + 0.5 * r.points[k] + 0.25 * r.points[(k + 1) % count];
    r.points.swap(next);
  }
  return r;
}

// The loop position whose arc length is nearest to `arc`.
int64_t loop_position(const Resampled& r, double arc) {
  const size_t n = r.loop_arc.size() - 1;
  const size_t i = static_cast<size_t>(std::lower_bound(r.loop_arc.begin(), r.loop_arc.end(), arc) - r.loop_arc.begin());
  if (i == 0) return 0;
  const size_t best = (i > n || arc - r.loop_arc[i - 1] < r.loop_arc[i] - arc) ? i - 1 : i;
  return static_cast<int64_t>(best % n);
}

}  // namespace

MedialCorners medial_axis_corners(const Slice& slice, const std::vector<double>& flat, double prune_fraction,
                                  double separation_degrees) {
  MedialCorners out;
  const Resampled r = resample(slice, flat);
  const int64_t count = static_cast<int64_t>(r.points.size());
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  try {
    for (int64_t k = 0; k < count; ++k) {
      handles.push_back(cdt.insert(Cdt::Point(r.points[k].x(), r.points[k].y())));
      handles.back()->info() = k;
    }
    for (int64_t k = 0; k < count; ++k) {
      if (handles[k] == handles[(k + 1) % count]) return out;
      cdt.insert_constraint(handles[k], handles[(k + 1) % count]);
    }
  } catch (const std::exception&) {
    return out;  // the smoothed boundary crosses itself: no medial axis here
  }
  if (cdt.number_of_vertices() != static_cast<size_t>(count)) return out;  // merged samples

  // Inside faces: nesting level 1 of the flood fill from the infinite face (levels change only
  // across constrained edges).
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = kUnset;
  std::list<std::pair<Cdt::Face_handle, int64_t>> border{{cdt.infinite_face(), 0}};
  while (!border.empty()) {
    const auto [start, level] = border.front();
    border.pop_front();
    if (start->info() != kUnset) continue;
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      const Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info() != kUnset) continue;
      f->info() = level;
      for (int i = 0; i < 3; ++i) {
        const Cdt::Face_handle g = f->neighbor(i);
        if (g->info() != kUnset) continue;
        if (cdt.is_constrained({f, i})) border.emplace_back(g, level + 1);
        else queue.push_back(g);
      }
    }
  }
  // The dual tree of the inside faces.
  std::vector<Cdt::Face_handle> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() == 1) faces.push_back(f);
  const int64_t nf = static_cast<int64_t>(faces.size());
  if (nf < 3) return out;
  for (int64_t i = 0; i < nf; ++i) faces[i]->info() = 100 + i;  // index, above every nesting level used
  auto index_of = [&](Cdt::Face_handle f) { return f->info() >= 100 ? f->info() - 100 : kUnset; };
  std::vector<std::vector<int64_t>> adjacent(static_cast<size_t>(nf));
  std::vector<double> face_area(static_cast<size_t>(nf));
  double total_area = 0;
  for (int64_t i = 0; i < nf; ++i) {
    const auto& f = faces[i];
    face_area[i] = std::abs(CGAL::to_double(CGAL::area(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point())));
    total_area += face_area[i];
    for (int e = 0; e < 3; ++e) {
      if (cdt.is_constrained({f, e})) continue;
      const int64_t j = index_of(f->neighbor(e));
      if (j >= 0) adjacent[i].push_back(j);
    }
  }
  // Branch pruning (§4.2.1): repeatedly the smallest leaf branch (from a leaf along degree-2
  // faces to a junction) whose area — its faces' and the branches already cut from them — is
  // below prune_fraction of the slice, is removed; a path has no branches and keeps its ends.
  std::vector<int> degree(static_cast<size_t>(nf));
  std::vector<uint8_t> removed(static_cast<size_t>(nf), 0);
  std::vector<double> carried(face_area);
  for (int64_t i = 0; i < nf; ++i) degree[i] = static_cast<int>(adjacent[i].size());
  auto next_of = [&](int64_t from, int64_t at) {  // the live neighbour of `at` other than `from`
    for (int64_t j : adjacent[at])
      if (!removed[j] && j != from) return j;
    return kUnset;
  };
  // Each removal takes away at least one face, so nf rounds bound the loop.
  for (int64_t round = 0; round < nf; ++round) {
    double smallest = prune_fraction * total_area;
    std::vector<int64_t> best_branch;
    int64_t best_junction = kUnset;
    for (int64_t leaf = 0; leaf < nf; ++leaf) {
      if (removed[leaf] || degree[leaf] != 1) continue;
      std::vector<int64_t> branch{leaf};
      double area = carried[leaf];
      int64_t from = leaf, at = next_of(kUnset, leaf);
      while (at != kUnset && degree[at] == 2) {
        branch.push_back(at), area += carried[at];
        const int64_t next = next_of(from, at);
        from = at, at = next;
      }
      if (at == kUnset || degree[at] < 3) continue;  // the whole tree is a path
      if (area < smallest) smallest = area, best_branch = branch, best_junction = at;
    }
    if (best_junction == kUnset) break;
    for (int64_t f : best_branch) removed[f] = 1;
    carried[best_junction] += smallest;
    --degree[best_junction];
  }
  std::vector<int64_t> ends;
  for (int64_t i = 0; i < nf; ++i)
    if (!removed[i] && degree[i] <= 1) ends.push_back(i);
  out.end_points = static_cast<int64_t>(ends.size());
  if (ends.size() != 2) return out;

  // The path between the two ends: a tree with two leaves is a path.
  std::vector<int64_t> path{ends[0]};
  for (int64_t from = kUnset, at = ends[0]; at != ends[1];) {
    const int64_t next = next_of(from, at);
    if (next == kUnset || static_cast<int64_t>(path.size()) > nf) return out;
    path.push_back(next);
    from = at, at = next;
  }
  if (path.size() < 3) return out;
  // Crossing edges of the path, each with its medial point and separation angle.
  struct Crossing {
    int64_t a, b;
    double cosine;  // of the separation angle
  };
  std::vector<Crossing> crossings;
  const double cos_limit = std::cos(separation_degrees * M_PI / 180.0);
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const auto& f = faces[path[k]];
    const auto& g = faces[path[k + 1]];
    const int e = f->index(g);
    const auto va = f->vertex(Cdt::cw(e)), vb = f->vertex(Cdt::ccw(e));
    const auto cf = CGAL::circumcenter(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    const auto cg = CGAL::circumcenter(g->vertex(0)->point(), g->vertex(1)->point(), g->vertex(2)->point());
    const Vec2 m(0.5 * (CGAL::to_double(cf.x()) + CGAL::to_double(cg.x())), 0.5 * (CGAL::to_double(cf.y()) + CGAL::to_double(cg.y())));
    const Vec2 pa = r.points[va->info()] - m, pb = r.points[vb->info()] - m;
    const double na = pa.norm(), nb = pb.norm();
    const double cosine = na > 0 && nb > 0 ? pa.dot(pb) / (na * nb) : 1.0;
    crossings.push_back({va->info(), vb->info(), cosine});
  }
  size_t first = 0, last = crossings.size() - 1;
  while (first < crossings.size() && crossings[first].cosine > cos_limit) ++first;
  while (last > 0 && crossings[last].cosine > cos_limit) --last;
  if (first >= crossings.size() || first >= last) return out;
  std::array<int64_t, 4> c{{loop_position(r, r.arc[crossings[first].a]), loop_position(r, r.arc[crossings[first].b]),
                            loop_position(r, r.arc[crossings[last].a]), loop_position(r, r.arc[crossings[last].b])}};
  std::sort(c.begin(), c.end());
  if (!corners_in_order(c, static_cast<int64_t>(slice.boundary().size()))) return out;
  // A nearly round slice has an arbitrary pruned axis whose traces may stop next to each other;
  // four sides that are not each at least 1/12 of the boundary are no useful corners.
  const size_t n = slice.boundary().size();
  for (int j = 0; j < 4; ++j) {
    const double from = r.loop_arc[static_cast<size_t>(c[j])], to = r.loop_arc[static_cast<size_t>(c[(j + 1) % 4])];
    const double side = j < 3 ? to - from : r.loop_arc[n] - from + to;
    if (side < r.loop_arc[n] / 12.0) return out;
  }
  out.loop_index = c;
  out.found = true;
  return out;
}

}  // namespace hxs
