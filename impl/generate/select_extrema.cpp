// SPDX-License-Identifier: BSD-3-Clause
#include "generate/select_extrema.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

Eigen::Vector3d vertex(const TriangleSurface& s, int64_t i) {
  return Eigen::Vector3d(s.coordinates[3 * i], s.coordinates[3 * i + 1], s.coordinates[3 * i + 2]);
}

std::vector<int64_t> select_user(const TriangleSurface& s, const SweepExtremum& e, const char* which) {
  const int64_t nv = s.num_vertices();
  std::vector<uint8_t> chosen(static_cast<size_t>(nv), 0);
  for (int64_t id : e.vertex_ids) {
    if (id < 0 || id >= nv)
      throw Error(ErrorCode::OutOfRange, std::string(which) + " vertex id " + std::to_string(id) + " is not in [0, " +
                                             std::to_string(nv) + ")");
    chosen[id] = 1;
  }
  for (const auto& p : e.points) {
    const Eigen::Vector3d c(p[0], p[1], p[2]);
    if (!c.allFinite()) throw Error(ErrorCode::InvalidArgument, std::string(which) + " point is not finite");
    int64_t nearest = -1;
    double best = std::numeric_limits<double>::infinity();
    for (int64_t i = 0; i < nv; ++i) {
      const double d = (vertex(s, i) - c).norm();
      if (d < best) best = d, nearest = i;
      if (e.radius > 0 && d <= e.radius) chosen[i] = 1;
    }
    if (nearest >= 0) chosen[nearest] = 1;
  }
  if (e.use_plane) {
    const Eigen::Vector3d o(e.plane_point[0], e.plane_point[1], e.plane_point[2]);
    const Eigen::Vector3d n(e.plane_normal[0], e.plane_normal[1], e.plane_normal[2]);
    if (!o.allFinite() || !n.allFinite() || n.norm() == 0)
      throw Error(ErrorCode::InvalidArgument, std::string(which) + " plane needs a finite point and a non-zero normal");
    for (int64_t i = 0; i < nv; ++i)
      if ((vertex(s, i) - o).dot(n) >= 0) chosen[i] = 1;
  }
  std::vector<int64_t> ids;
  for (int64_t i = 0; i < nv; ++i)
    if (chosen[i]) ids.push_back(i);
  if (ids.empty()) throw Error(ErrorCode::InvalidArgument, std::string(which) + " set selects no surface vertex");
  return ids;
}

// Whether the surface triangles whose three corners are chosen (the end region as
// generate_sweep takes it) form one disk: edge-connected, Euler characteristic 1, one boundary
// loop through vertices with two boundary edges each (no pinch).
bool region_is_disk(const TriangleSurface& s, const std::vector<uint8_t>& chosen,
                    const std::vector<std::vector<int64_t>>& vertex_triangles) {
  const int64_t nt = s.num_triangles();
  std::vector<int64_t> faces;
  for (int64_t f = 0; f < nt; ++f)
    if (chosen[s.triangles[3 * f]] && chosen[s.triangles[3 * f + 1]] && chosen[s.triangles[3 * f + 2]]) faces.push_back(f);
  if (faces.empty()) return false;
  std::map<std::pair<int64_t, int64_t>, int> edges;
  std::map<int64_t, int> boundary_degree;
  std::set<int64_t> vertices;
  for (int64_t f : faces)
    for (int k = 0; k < 3; ++k) {
      const int64_t a = s.triangles[3 * f + k], b = s.triangles[3 * f + (k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
      vertices.insert(a);
    }
  int64_t boundary_edges = 0;
  for (const auto& [e, n] : edges)
    if (n == 1) ++boundary_edges, ++boundary_degree[e.first], ++boundary_degree[e.second];
  for (const auto& [v, d] : boundary_degree)
    if (d != 2) return false;
  if (static_cast<int64_t>(vertices.size()) - static_cast<int64_t>(edges.size()) + static_cast<int64_t>(faces.size()) != 1)
    return false;
  // Edge-connected, and the boundary vertices one cycle (as many as the boundary edges).
  std::set<int64_t> in(faces.begin(), faces.end()), seen{faces.front()};
  std::vector<int64_t> queue{faces.front()};
  for (size_t q = 0; q < queue.size(); ++q)
    for (int k = 0; k < 3; ++k) {
      const int64_t a = s.triangles[3 * queue[q] + k], b = s.triangles[3 * queue[q] + (k + 1) % 3];
      for (int64_t g : vertex_triangles[a]) {
        const int64_t* h = &s.triangles[3 * g];
        if (in.count(g) && !seen.count(g) && (h[0] == b || h[1] == b || h[2] == b)) seen.insert(g), queue.push_back(g);
      }
    }
  if (queue.size() != faces.size() || boundary_edges < 3) return false;
  std::map<int64_t, std::vector<int64_t>> next;
  for (const auto& [e, n] : edges)
    if (n == 1) next[e.first].push_back(e.second), next[e.second].push_back(e.first);
  int64_t start = next.begin()->first, previous = -1, at = start, steps = 0;
  do {
    const int64_t to = next[at][0] != previous ? next[at][0] : next[at][1];
    previous = at, at = to, ++steps;
  } while (at != start && steps <= boundary_edges);
  return steps == boundary_edges;
}

}  // namespace

ExtremaSets select_extrema(const TriangleSurface& s, const SweepOptions& options) {
  ExtremaSets sets;
  const int64_t nv = s.num_vertices();
  if (options.minimum.empty() != options.maximum.empty())
    throw Error(ErrorCode::InvalidArgument, "give both the minimum and the maximum set, or neither");
  if (!options.minimum.empty()) {
    sets.minimum = select_user(s, options.minimum, "minimum");
    sets.maximum = select_user(s, options.maximum, "maximum");
  } else {
    if (!(options.default_end_band > 0 && options.default_end_band < 0.5))
      throw Error(ErrorCode::InvalidArgument, "default_end_band must be in (0, 0.5)");
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int64_t i = 0; i < nv; ++i) mean += vertex(s, i);
    mean /= static_cast<double>(nv);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int64_t i = 0; i < nv; ++i) {
      const Eigen::Vector3d d = vertex(s, i) - mean;
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d axis = eig.eigenvectors().col(2);
    // Deterministic sign: the largest component positive.
    int k = 0;
    axis.cwiseAbs().maxCoeff(&k);
    if (axis[k] < 0) axis = -axis;
    std::vector<double> t(static_cast<size_t>(nv));
    for (int64_t i = 0; i < nv; ++i) t[i] = (vertex(s, i) - mean).dot(axis);
    const double lo = *std::min_element(t.begin(), t.end()), hi = *std::max_element(t.begin(), t.end());
    // Per end, the patch around the extreme vertex: the band's whole triangles reached from it
    // across shared edges. A band may also catch the tip of another protrusion (a second ear),
    // which would make the end region two parts, or triangles touching the patch at a vertex
    // only, which would pinch its rim; the principal axis has one end, a disk.
    // The band doubles (at most 64×) until the patch holds at least 4 triangles: a pointed
    // end may have a single vertex within the first band.
    const int64_t nt = s.num_triangles();
    std::vector<std::vector<int64_t>> vertex_triangles(static_cast<size_t>(nv));
    for (int64_t f = 0; f < nt; ++f)
      for (int k = 0; k < 3; ++k) vertex_triangles[s.triangles[3 * f + k]].push_back(f);
    for (int end = 0; end < 2; ++end) {
      const int64_t tip = static_cast<int64_t>(
          (end == 0 ? std::min_element(t.begin(), t.end()) : std::max_element(t.begin(), t.end())) - t.begin());
      double band = options.default_end_band * (hi - lo);
      auto in = [&](int64_t i) { return end == 0 ? t[i] <= lo + band : t[i] >= hi - band; };
      auto whole = [&](int64_t f) { return in(s.triangles[3 * f]) && in(s.triangles[3 * f + 1]) && in(s.triangles[3 * f + 2]); };
      std::vector<uint8_t> in_patch;
      auto patch = [&] {  // triangles reached from the tip's whole triangles (breadth first)
        in_patch.assign(static_cast<size_t>(nt), 0);
        std::vector<int64_t> queue;
        for (int64_t f : vertex_triangles[tip])
          if (whole(f)) in_patch[f] = 1, queue.push_back(f);
        for (size_t q = 0; q < queue.size(); ++q)
          for (int k = 0; k < 3; ++k) {  // across edge (a, b) of the triangle
            const int64_t a = s.triangles[3 * queue[q] + k], b = s.triangles[3 * queue[q] + (k + 1) % 3];
            for (int64_t g : vertex_triangles[a]) {
              const int64_t* h = &s.triangles[3 * g];
              if (!in_patch[g] && (h[0] == b || h[1] == b || h[2] == b) && whole(g)) in_patch[g] = 1, queue.push_back(g);
            }
          }
        return static_cast<int64_t>(queue.size());
      };
      for (int k = 0; k < 6 && patch() < 4; ++k) band *= 2;
      std::vector<uint8_t> chosen;
      auto choose = [&] {
        chosen.assign(static_cast<size_t>(nv), 0);
        chosen[tip] = 1;
        for (int64_t f = 0; f < nt; ++f)
          if (in_patch[f])
            for (int k = 0; k < 3; ++k) chosen[s.triangles[3 * f + k]] = 1;
      };
      patch(), choose();
      // The patch's vertices may still close triangles outside it that pinch or hole the region
      // (a faceted tip, the quads of a hex mesh's boundary): narrower bands, then the star of
      // the tip alone.
      for (int k = 0; k < 6 && !region_is_disk(s, chosen, vertex_triangles); ++k) band *= 0.5, patch(), choose();
      if (!region_is_disk(s, chosen, vertex_triangles)) {
        chosen.assign(static_cast<size_t>(nv), 0);
        for (int64_t f : vertex_triangles[tip])
          for (int k = 0; k < 3; ++k) chosen[s.triangles[3 * f + k]] = 1;
      }
      auto& set = end == 0 ? sets.minimum : sets.maximum;
      for (int64_t i = 0; i < nv; ++i)
        if (chosen[i]) set.push_back(i);
    }
  }
  std::vector<int64_t> both;
  std::set_intersection(sets.minimum.begin(), sets.minimum.end(), sets.maximum.begin(), sets.maximum.end(),
                        std::back_inserter(both));
  if (!both.empty())
    throw Error(ErrorCode::InvalidArgument, "vertex " + std::to_string(both.front()) +
                                                " is in both the minimum and the maximum set; choose disjoint sets");
  return sets;
}

bool end_region_is_disk(const TriangleSurface& s, const std::vector<int64_t>& vertex_ids) {
  std::vector<uint8_t> chosen(static_cast<size_t>(s.num_vertices()), 0);
  for (int64_t v : vertex_ids)
    if (v >= 0 && v < s.num_vertices()) chosen[v] = 1;
  std::vector<std::vector<int64_t>> vertex_triangles(static_cast<size_t>(s.num_vertices()));
  for (int64_t f = 0; f < s.num_triangles(); ++f)
    for (int k = 0; k < 3; ++k) vertex_triangles[s.triangles[3 * f + k]].push_back(f);
  return region_is_disk(s, chosen, vertex_triangles);
}

}  // namespace hxs
