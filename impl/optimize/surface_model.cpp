// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/surface_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

Point3 at(const std::vector<double>& xyz, int64_t v) { return {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]}; }
Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double squared(const Point3& a, const Point3& b) {
  const Point3 d = sub(a, b);
  return dot(d, d);
}

double angle_between(const Point3& a, const Point3& b) {
  const double l = std::sqrt(dot(a, a) * dot(b, b));
  return l > 0 ? std::acos(std::clamp(dot(a, b) / l, -1.0, 1.0)) : 0.0;
}

/// A boundary edge with one of its faces; sorted, an edge's two faces are neighbours.
struct EdgeFace {
  int64_t a, b, face;
  bool operator<(const EdgeFace& o) const { return a != o.a ? a < o.a : (b != o.b ? b < o.b : face < o.face); }
};

/// Keeps the sharp quad edges that are creases: the bend between the faces beyond the two
/// quads of the edge (across their opposite sides) is at most 1/min_share times the edge's own.
/// A narrow chamfer (two creases one quad apart, half the bend each) stays; a bend spread
/// evenly over three or more quads is, at this resolution, a curved surface.
void keep_creases(const std::vector<int64_t>& quads, const std::vector<Point3>& normals,
                  const std::vector<EdgeFace>& edge_faces, double min_share,
                  std::vector<std::pair<int64_t, int64_t>>& sharp) {
  auto face_beyond = [&](int64_t f, int64_t a, int64_t b) {
    const int64_t* v = &quads[static_cast<size_t>(4 * f)];
    int k = 0;
    while (k < 3 && !((v[k] == a && v[(k + 1) % 4] == b) || (v[k] == b && v[(k + 1) % 4] == a))) ++k;
    const int64_t c = v[(k + 2) % 4], d = v[(k + 3) % 4];
    auto it = std::lower_bound(edge_faces.begin(), edge_faces.end(), EdgeFace{std::min(c, d), std::max(c, d), -1});
    return it->face != f ? it->face : std::next(it)->face;  // the boundary is closed and manifold here
  };
  std::vector<std::pair<int64_t, int64_t>> kept;
  for (const auto& e : sharp) {
    auto it = std::lower_bound(edge_faces.begin(), edge_faces.end(), EdgeFace{e.first, e.second, -1});
    const int64_t f1 = it->face, f2 = std::next(it)->face;
    const double own = angle_between(normals[f1], normals[f2]);
    const double across = angle_between(normals[face_beyond(f1, e.first, e.second)], normals[face_beyond(f2, e.first, e.second)]);
    if (own >= min_share * across) kept.push_back(e);
  }
  sharp.swap(kept);
}

}  // namespace

SurfaceModel SurfaceModel::from_hex_boundary(const HexMesh& mesh, const SurfaceModelOptions& options) {
  const HexTopology& t = mesh.topology();
  std::vector<int64_t> quads;
  quads.reserve(t.boundary_quads().size() * 4);
  for (QuadId q : t.boundary_quads()) {
    // Outward orientation: the owning hex's local face lists its corners counter-clockwise
    // seen from outside.
    const HexId h = t.quad_hex(q, 0);
    const int f = t.quad_local_face(q, 0);
    static constexpr int kFaceCorners[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                               {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
    for (int k = 0; k < 4; ++k) quads.push_back(mesh.hex_vertex(h, kFaceCorners[f][k]).value());
  }
  SurfaceModel model;
  model.build(mesh.coordinates(), quads, 4, options);
  return model;
}

SurfaceModel SurfaceModel::from_triangles(const TriangleSurface& surface, const SurfaceModelOptions& options) {
  SurfaceModel model;
  model.build(surface.coordinates, surface.triangles, 3, options);
  return model;
}

void SurfaceModel::build(std::vector<double> coordinates, const std::vector<int64_t>& faces, int face_size,
                         const SurfaceModelOptions& options) {
  coordinates_ = std::move(coordinates);
  const int64_t nv = static_cast<int64_t>(coordinates_.size() / 3);
  const int64_t nf = static_cast<int64_t>(faces.size()) / face_size;
  if (!(options.feature_angle_degrees > 0 && options.feature_angle_degrees < 180))
    throw Error(ErrorCode::InvalidArgument, "feature angle " + std::to_string(options.feature_angle_degrees) +
                                                " is outside (0, 180) degrees");
  // Bounding box of the faces' vertices.
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (int64_t v : faces)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], coordinates_[3 * v + a]), hi[a] = std::max(hi[a], coordinates_[3 * v + a]);
  diagonal_ = nf > 0 ? std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                 (hi[2] - lo[2]) * (hi[2] - lo[2]))
                     : 0.0;

  // Face normals (quads: cross of the diagonals, independent of any triangulation).
  std::vector<Point3> normals(static_cast<size_t>(nf));
  for (int64_t f = 0; f < nf; ++f) {
    const int64_t* v = &faces[static_cast<size_t>(f * face_size)];
    normals[f] = face_size == 4 ? cross(sub(at(coordinates_, v[2]), at(coordinates_, v[0])),
                                        sub(at(coordinates_, v[3]), at(coordinates_, v[1])))
                                : cross(sub(at(coordinates_, v[1]), at(coordinates_, v[0])),
                                        sub(at(coordinates_, v[2]), at(coordinates_, v[0])));
  }
  // Edges with their faces: sorted (a, b, face) triples.
  std::vector<EdgeFace> edge_faces;
  edge_faces.reserve(faces.size());
  for (int64_t f = 0; f < nf; ++f)
    for (int k = 0; k < face_size; ++k) {
      const int64_t a = faces[f * face_size + k], b = faces[f * face_size + (k + 1) % face_size];
      edge_faces.push_back({std::min(a, b), std::max(a, b), f});
    }
  std::sort(edge_faces.begin(), edge_faces.end());
  const double cos_limit = std::cos(options.feature_angle_degrees * M_PI / 180.0);
  std::vector<std::pair<int64_t, int64_t>> sharp;
  for (size_t i = 0; i < edge_faces.size();) {
    size_t j = i;
    while (j < edge_faces.size() && edge_faces[j].a == edge_faces[i].a && edge_faces[j].b == edge_faces[i].b) ++j;
    if (j - i != 2)
      throw Error(ErrorCode::InvalidMesh, "the boundary is not a closed 2-manifold: edge (" + std::to_string(edge_faces[i].a) +
                                              ", " + std::to_string(edge_faces[i].b) + ") is in " +
                                              std::to_string(j - i) + " boundary faces");
    if (options.detect_features) {
      const Point3& n1 = normals[edge_faces[i].face];
      const Point3& n2 = normals[edge_faces[i + 1].face];
      const double l = std::sqrt(dot(n1, n1) * dot(n2, n2));
      if (l > 0 && dot(n1, n2) < cos_limit * l) sharp.emplace_back(edge_faces[i].a, edge_faces[i].b);
    }
    i = j;
  }
  if (face_size == 4 && options.min_crease_share > 0 && !sharp.empty())
    keep_creases(faces, normals, edge_faces, options.min_crease_share, sharp);

  // Roles: boundary vertices slide on the surface; one with 2 sharp edges on a curve; with 1
  // or 3+ it is a corner.
  roles_.assign(static_cast<size_t>(nv), SurfaceRole::Interior);
  vertex_curve_.assign(static_cast<size_t>(nv), -1);
  for (int64_t v : faces) roles_[v] = SurfaceRole::Surface;
  std::vector<int32_t> sharp_count(static_cast<size_t>(nv), 0);
  for (const auto& e : sharp) ++sharp_count[e.first], ++sharp_count[e.second];
  for (int64_t v = 0; v < nv; ++v)
    if (sharp_count[v] == 2) roles_[v] = SurfaceRole::Curve;
    else if (sharp_count[v] > 0) roles_[v] = SurfaceRole::Corner;
  // A curve vertex where the curve itself bends by more than the feature angle is a corner
  // too: sliding along the curve would round the kink off.
  {
    std::vector<Point3> first_dir(static_cast<size_t>(nv), Point3{0, 0, 0});
    std::vector<uint8_t> has_first(static_cast<size_t>(nv), 0);
    for (const auto& e : sharp)
      for (int side = 0; side < 2; ++side) {
        const int64_t v = side ? e.second : e.first, w = side ? e.first : e.second;
        if (roles_[v] != SurfaceRole::Curve) continue;
        const Point3 d = sub(at(coordinates_, w), at(coordinates_, v));
        if (!has_first[v]) {
          first_dir[v] = d;
          has_first[v] = 1;
          continue;
        }
        // The two edges leave v in directions d1, d2; a straight curve has them opposite.
        const Point3& d1 = first_dir[v];
        const double l = std::sqrt(dot(d1, d1) * dot(d, d));
        if (l > 0 && -dot(d1, d) < cos_limit * l) roles_[v] = SurfaceRole::Corner;
      }
  }

  // A curve vertex whose two sharp edges are sides of one face lies where the curve runs
  // around that face (two consecutive sides of a quad): holding it on the curve would pin the
  // face flat. It slides on the surface instead, and its two edges stop being sharp.
  if (face_size == 4 && !sharp.empty()) {
    auto is_sharp = [&](int64_t a, int64_t b) {
      return std::binary_search(sharp.begin(), sharp.end(), std::make_pair(std::min(a, b), std::max(a, b)));
    };
    std::vector<uint8_t> demote(static_cast<size_t>(nv), 0);
    for (int64_t f = 0; f < nf; ++f)
      for (int k = 0; k < 4; ++k) {
        const int64_t prev = faces[4 * f + (k + 3) % 4], v = faces[4 * f + k], next = faces[4 * f + (k + 1) % 4];
        if (roles_[v] == SurfaceRole::Curve && is_sharp(prev, v) && is_sharp(v, next)) demote[v] = 1;
      }
    std::vector<std::pair<int64_t, int64_t>> kept;
    for (const auto& e : sharp)
      if (!demote[e.first] && !demote[e.second]) kept.push_back(e);
    for (int64_t v = 0; v < nv; ++v)
      if (demote[v]) roles_[v] = SurfaceRole::Surface;
    sharp.swap(kept);
    // Ends of the removed edges lose a sharp edge: recount their roles.
    std::fill(sharp_count.begin(), sharp_count.end(), 0);
    for (const auto& e : sharp) ++sharp_count[e.first], ++sharp_count[e.second];
    for (int64_t v = 0; v < nv; ++v)
      if (roles_[v] == SurfaceRole::Curve && sharp_count[v] != 2) roles_[v] = sharp_count[v] == 0 ? SurfaceRole::Surface : SurfaceRole::Corner;
  }

  // Chain sharp edges into curves through Curve vertices; corners end them. Sharp edges are
  // sorted, so curve ids follow the smallest edge of each chain: deterministic.
  std::vector<std::vector<int64_t>> incident(static_cast<size_t>(nv));
  for (size_t e = 0; e < sharp.size(); ++e) incident[sharp[e].first].push_back(static_cast<int64_t>(e)),
                                              incident[sharp[e].second].push_back(static_cast<int64_t>(e));
  std::vector<int32_t> edge_curve(sharp.size(), -1);
  for (size_t e0 = 0; e0 < sharp.size(); ++e0) {
    if (edge_curve[e0] >= 0) continue;
    const int32_t curve = static_cast<int32_t>(curve_segments_.size());
    curve_segments_.emplace_back();
    std::vector<int64_t> stack = {static_cast<int64_t>(e0)};
    edge_curve[e0] = curve;
    while (!stack.empty()) {  // each sharp edge is pushed once: bounded
      const int64_t e = stack.back();
      stack.pop_back();
      curve_segments_[curve].push_back(sharp[e].first);
      curve_segments_[curve].push_back(sharp[e].second);
      for (int64_t v : {sharp[e].first, sharp[e].second}) {
        if (roles_[v] != SurfaceRole::Curve) continue;
        vertex_curve_[v] = curve;
        for (int64_t n : incident[v])
          if (edge_curve[n] < 0) edge_curve[n] = curve, stack.push_back(n);
      }
    }
  }
  for (size_t e = 0; e < sharp.size(); ++e) feature_edges_.push_back({sharp[e].first, sharp[e].second, edge_curve[e]});
  for (const auto& segments : curve_segments_) {
    std::vector<double> boxes;  // 6 per segment: min xyz, max xyz
    for (size_t s = 0; s < segments.size(); s += 2) {
      for (int a = 0; a < 3; ++a) boxes.push_back(std::min(coordinates_[3 * segments[s] + a], coordinates_[3 * segments[s + 1] + a]));
      for (int a = 0; a < 3; ++a) boxes.push_back(std::max(coordinates_[3 * segments[s] + a], coordinates_[3 * segments[s + 1] + a]));
    }
    curve_trees_.emplace_back(boxes);
  }

  // Triangles for the tree: quads split along their shorter diagonal.
  triangles_.clear();
  triangles_.reserve(static_cast<size_t>(nf * 3 * (face_size - 2)));
  for (int64_t f = 0; f < nf; ++f) {
    const int64_t* v = &faces[static_cast<size_t>(f * face_size)];
    if (face_size == 3) {
      triangles_.insert(triangles_.end(), {v[0], v[1], v[2]});
    } else if (squared(at(coordinates_, v[0]), at(coordinates_, v[2])) <=
               squared(at(coordinates_, v[1]), at(coordinates_, v[3]))) {
      triangles_.insert(triangles_.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
    } else {
      triangles_.insert(triangles_.end(), {v[0], v[1], v[3], v[1], v[2], v[3]});
    }
  }
  tree_ = BoundingVolumeTree(triangle_boxes(coordinates_, triangles_));
}

int32_t SurfaceModel::curve_of_edge(int64_t a, int64_t b) const {
  if (a > b) std::swap(a, b);
  auto it = std::lower_bound(feature_edges_.begin(), feature_edges_.end(), std::make_pair(a, b),
                             [](const FeatureEdge& e, const std::pair<int64_t, int64_t>& k) {
                               return e.a != k.first ? e.a < k.first : e.b < k.second;
                             });
  return it != feature_edges_.end() && it->a == a && it->b == b ? it->curve : -1;
}

int64_t SurfaceModel::num_corners() const { return std::count(roles_.begin(), roles_.end(), SurfaceRole::Corner); }

Point3 SurfaceModel::project_to_surface(const Point3& p, int64_t* hint) const {
  const auto hit = tree_.closest(
      p,
      [this](int64_t t, const Point3& q, Point3& c) {
        const int64_t* v = &triangles_[static_cast<size_t>(3 * t)];
        c = closest_point_on_triangle(q, at(coordinates_, v[0]), at(coordinates_, v[1]), at(coordinates_, v[2]));
        return squared(c, q);
      },
      hint ? *hint : -1);
  if (hint) *hint = hit.primitive;
  return hit.primitive >= 0 ? hit.point : p;
}

Point3 SurfaceModel::project_to_surface(const Point3& p, NearbyTriangles& nearby, double reach) const {
  auto closest_on = [this](int64_t t, const Point3& q, Point3& c) {
    const int64_t* v = &triangles_[static_cast<size_t>(3 * t)];
    c = closest_point_on_triangle(q, at(coordinates_, v[0]), at(coordinates_, v[1]), at(coordinates_, v[2]));
    return squared(c, q);
  };
  if (!(nearby.reach >= 0 && squared(p, nearby.centre) <= nearby.reach * nearby.reach)) {
    const auto hit = tree_.closest(p, closest_on, nearby.last);
    if (hit.primitive < 0) return p;
    nearby.centre = p;
    nearby.reach = std::max(reach, 0.0);
    nearby.last = hit.primitive;
    // A relative margin so rounding in the distances cannot drop the triangle that is closest.
    const double radius = (std::sqrt(hit.squared_distance) + 2.0 * nearby.reach) * (1.0 + 1e-9) + 1e-300;
    std::vector<std::pair<double, int64_t>> found;  // (distance, triangle) once sorted
    tree_.within(p, radius * radius, closest_on, found);
    for (auto& f : found) f.first = std::sqrt(f.first);
    std::sort(found.begin(), found.end());
    nearby.triangles.resize(found.size());
    nearby.distances.resize(found.size());
    for (size_t k = 0; k < found.size(); ++k) nearby.distances[k] = found[k].first, nearby.triangles[k] = found[k].second;
    return hit.point;
  }
  // The tree's tie rule: the smallest index among exactly equal distances. A triangle at
  // distance D from the centre is at least D − offset from p; the margin keeps rounding from
  // skipping one that ties.
  const double offset = std::sqrt(squared(p, nearby.centre));
  double best = std::numeric_limits<double>::infinity(), best_distance = best;
  int64_t best_t = -1;
  Point3 best_point = p;
  for (size_t k = 0; k < nearby.triangles.size(); ++k) {
    if (nearby.distances[k] - offset > best_distance * (1.0 + 1e-9) + 1e-300) break;
    const int64_t t = nearby.triangles[k];
    Point3 c;
    const double d2 = closest_on(t, p, c);
    if (d2 < best || (d2 == best && t < best_t)) best = d2, best_t = t, best_point = c, best_distance = std::sqrt(d2);
  }
  nearby.last = best_t;
  return best_point;
}

Point3 SurfaceModel::project_to_curve(int32_t curve, const Point3& p) const {
  if (curve < 0 || curve >= num_curves()) return project_to_surface(p);
  const auto& segments = curve_segments_[static_cast<size_t>(curve)];
  const auto hit = curve_trees_[static_cast<size_t>(curve)].closest(p, [&](int64_t s, const Point3& q, Point3& c) {
    c = closest_point_on_segment(q, at(coordinates_, segments[2 * s]), at(coordinates_, segments[2 * s + 1]));
    return squared(c, q);
  });
  return hit.primitive >= 0 ? hit.point : p;
}

namespace {
Point3 unit(const Point3& v) {
  const double l = std::sqrt(dot(v, v));
  return l > 0 ? Point3{v[0] / l, v[1] / l, v[2] / l} : Point3{0, 0, 0};
}
}  // namespace

SurfaceModel::Projection SurfaceModel::project_to_surface_with_normal(const Point3& p) const {
  const auto hit = tree_.closest(p, [this](int64_t t, const Point3& q, Point3& c) {
    const int64_t* v = &triangles_[static_cast<size_t>(3 * t)];
    c = closest_point_on_triangle(q, at(coordinates_, v[0]), at(coordinates_, v[1]), at(coordinates_, v[2]));
    return squared(c, q);
  });
  if (hit.primitive < 0) return {p, {0, 0, 0}};
  const int64_t* v = &triangles_[static_cast<size_t>(3 * hit.primitive)];
  const Point3 a = at(coordinates_, v[0]);
  return {hit.point, unit(cross(sub(at(coordinates_, v[1]), a), sub(at(coordinates_, v[2]), a)))};
}

SurfaceModel::Projection SurfaceModel::project_to_curve_with_tangent(int32_t curve, const Point3& p) const {
  if (curve < 0 || curve >= num_curves()) return project_to_surface_with_normal(p);
  const auto& segments = curve_segments_[static_cast<size_t>(curve)];
  const auto hit = curve_trees_[static_cast<size_t>(curve)].closest(p, [&](int64_t s, const Point3& q, Point3& c) {
    c = closest_point_on_segment(q, at(coordinates_, segments[2 * s]), at(coordinates_, segments[2 * s + 1]));
    return squared(c, q);
  });
  if (hit.primitive < 0) return {p, {0, 0, 0}};
  const size_t s = static_cast<size_t>(2 * hit.primitive);
  return {hit.point, unit(sub(at(coordinates_, segments[s + 1]), at(coordinates_, segments[s])))};
}

double SurfaceModel::distance(const Point3& p) const { return std::sqrt(squared(project_to_surface(p), p)); }

double relative_boundary_distance(const HexMesh& mesh, const SurfaceModel& surface, int threads) {
  if (!(surface.diagonal() > 0)) return 0.0;
  SurfaceModelOptions plain;
  plain.detect_features = false;
  const SurfaceModel result = SurfaceModel::from_hex_boundary(mesh, plain);
  // Samples: the vertices and triangle centroids of each side, measured against the other.
  auto max_distance = [threads](const SurfaceModel& from, const SurfaceModel& to) {
    const auto& tris = from.triangles();
    const auto& xyz = from.coordinates();
    const int64_t n = static_cast<int64_t>(tris.size() / 3);
    constexpr int64_t kChunk = 1024;
    const int64_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<double> chunk_max(static_cast<size_t>(chunks), 0.0);
    parallel_chunks(chunks, threads, Progress(), "boundary distance", [&](int64_t c) {
      double m = 0;
      for (int64_t t = c * kChunk; t < std::min(n, (c + 1) * kChunk); ++t) {
        Point3 centre{0, 0, 0};
        for (int k = 0; k < 3; ++k) {
          const Point3 p = at(xyz, tris[3 * t + k]);
          m = std::max(m, to.distance(p));
          for (int a = 0; a < 3; ++a) centre[a] += p[a] / 3.0;
        }
        m = std::max(m, to.distance(centre));
      }
      chunk_max[static_cast<size_t>(c)] = m;
    });
    double m = 0;
    for (double x : chunk_max) m = std::max(m, x);
    return m;
  };
  const double d = std::max(max_distance(result, surface), max_distance(surface, result));
  return d / surface.diagonal();
}

}  // namespace hxs
