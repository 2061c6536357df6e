// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/triangle_surface.hpp"
#include "optimize/bounding_volume_tree.hpp"

namespace hxs {

/// How a vertex of the surface model's source is held by projection.
enum class SurfaceRole : uint8_t {
  Interior = 0,  ///< not on the boundary: free
  Surface = 1,   ///< slides on the surface
  Curve = 2,     ///< slides on its feature curve
  Corner = 3,    ///< fixed where feature curves meet (or a curve ends)
};

struct SurfaceModelOptions {
  /// A boundary edge is sharp when the normals of its two faces differ by more than this
  /// (degrees, in (0, 180)); default 35.
  double feature_angle_degrees = 35.0;
  /// Quad surfaces only: the share of the bend across an edge and the two faces beyond its
  /// neighbours that the edge must carry to be sharp. A crease carries all of it; a smooth
  /// surface sampled by coarse quads bends evenly, about a third per edge (the bone's 94
  /// edges over 35° are such bends), and a cylinder's wall has no feature. 0: the angle alone.
  double min_crease_share = 0.45;
  /// false: no features at all (every boundary vertex slides on the surface).
  bool detect_features = true;
};

/// The input boundary as a triangle surface with its own bounding-volume tree, its sharp
/// edges chained into feature curves and the corners where curves meet (dissertation §5.3.3,
/// §6.2.4). Built from the boundary quads of a hex mesh (features from the quads' own normals,
/// so a quad's triangulation never makes a false crease) or from a triangle surface. Queries
/// are const and thread safe. Building is O(n log n) in the number of boundary faces.
class SurfaceModel {
 public:
  SurfaceModel() = default;
  /// Throws Error(InvalidMesh) when the boundary is not a closed 2-manifold (an edge in other
  /// than 2 boundary faces), naming the edge.
  static SurfaceModel from_hex_boundary(const HexMesh& mesh, const SurfaceModelOptions& options = {});
  static SurfaceModel from_triangles(const TriangleSurface& surface, const SurfaceModelOptions& options = {});

  /// Per vertex of the source (the hex mesh or triangle surface it was built from): its role,
  /// and for Curve vertices the curve id (else -1).
  const std::vector<SurfaceRole>& source_roles() const { return roles_; }
  const std::vector<int32_t>& source_curves() const { return vertex_curve_; }
  /// Per source edge key (a, b), a < b, that is a feature edge: its curve. Sorted by key.
  struct FeatureEdge {
    int64_t a, b;
    int32_t curve;
  };
  const std::vector<FeatureEdge>& feature_edges() const { return feature_edges_; }
  /// The curve of source edge (a, b) or -1 when it is not a feature edge. O(log n).
  int32_t curve_of_edge(int64_t a, int64_t b) const;

  int64_t num_curves() const { return static_cast<int64_t>(curve_trees_.size()); }
  int64_t num_corners() const;
  int64_t num_triangles() const { return static_cast<int64_t>(triangles_.size() / 3); }

  /// Closest point of the surface to p. With `hint` (in/out): the triangle found last time for
  /// this point, which speeds up the search; updated to this answer's triangle.
  Point3 project_to_surface(const Point3& p, int64_t* hint = nullptr) const;
  /// For a point that moves in small steps (a vertex under optimisation): the triangles that
  /// can hold its closest point while it stays within `reach` of `centre`.
  struct NearbyTriangles {
    Point3 centre{};
    double reach = -1;  ///< < 0: not filled yet
    int64_t last = -1;  ///< the last answer's triangle
    std::vector<int64_t> triangles;  ///< by increasing distance to the centre
    std::vector<double> distances;   ///< each one's distance to the centre
  };
  /// Exactly project_to_surface(p) (same point, same tie rule), found by scanning `nearby`
  /// while p is within its reach; otherwise `nearby` is first refilled around p with `reach`.
  /// The triangles kept are those within d + 2·reach of the centre, d its distance to the
  /// surface: a point within reach of the centre is within d + reach of the old closest
  /// triangle, so its own closest triangle is within d + 2·reach of the centre. The scan runs
  /// by distance to the centre and stops where that distance less p's offset from the centre
  /// exceeds the best found (no later triangle can be closer).
  Point3 project_to_surface(const Point3& p, NearbyTriangles& nearby, double reach) const;
  /// Closest point of feature curve `curve` to p.
  Point3 project_to_curve(int32_t curve, const Point3& p) const;
  /// The closest point with the unit normal of the triangle it lies on (surface) or the unit
  /// tangent of the segment it lies on (curve); a zero vector for degenerate primitives.
  struct Projection {
    Point3 point{};
    Point3 direction{};
  };
  Projection project_to_surface_with_normal(const Point3& p) const;
  Projection project_to_curve_with_tangent(int32_t curve, const Point3& p) const;
  /// Distance from p to the surface.
  double distance(const Point3& p) const;

  /// Bounding-box diagonal of the source.
  double diagonal() const { return diagonal_; }
  const std::vector<double>& coordinates() const { return coordinates_; }
  const std::vector<int64_t>& triangles() const { return triangles_; }

 private:
  void build(std::vector<double> coordinates, const std::vector<int64_t>& faces, int face_size,
             const SurfaceModelOptions& options);

  std::vector<double> coordinates_;
  std::vector<int64_t> triangles_;
  BoundingVolumeTree tree_;
  std::vector<SurfaceRole> roles_;
  std::vector<int32_t> vertex_curve_;
  std::vector<FeatureEdge> feature_edges_;
  std::vector<std::vector<int64_t>> curve_segments_;  ///< per curve: 2 source vertices per segment
  std::vector<BoundingVolumeTree> curve_trees_;
  double diagonal_ = 0;
};

/// Symmetric Hausdorff distance between the boundary of `mesh` and `surface`, sampled at the
/// vertices and face centres of both sides, divided by the surface's bounding-box diagonal.
double relative_boundary_distance(const HexMesh& mesh, const SurfaceModel& surface, int threads = 0);

}  // namespace hxs
