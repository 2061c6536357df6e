// SPDX-License-Identifier: BSD-3-Clause
// Inputs and outputs of the sweep hex-mesher (dissertation ch. 4): the sweep design (where the
// harmonic field is 0 and 1), slicing and resolution, and the measured report.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hxs {

/// A Dirichlet set of the harmonic field: input-surface vertices chosen by any of points with a
/// radius, explicit vertex ids, or a half-space beyond a plane. All empty = the default (an
/// end of the shape's principal axis, §4.1.1).
struct SweepExtremum {
  std::vector<std::array<double, 3>> points;  ///< surface vertices within `radius` of a point
  double radius = 0;                          ///< <= 0: the nearest vertex of each point only
  std::vector<int64_t> vertex_ids;            ///< input-surface vertex ids, 0-based
  bool use_plane = false;                     ///< vertices with (x - plane_point)·plane_normal >= 0
  std::array<double, 3> plane_point{{0, 0, 0}};
  std::array<double, 3> plane_normal{{0, 0, 1}};
  bool empty() const { return points.empty() && vertex_ids.empty() && !use_plane; }
};

struct SweepOptions {
  SweepExtremum minimum;            ///< u = 0
  SweepExtremum maximum;            ///< u = 1
  /// Tet edge at the surface / bounding-box diagonal: §4.1's 0.5 %. The surface is refined
  /// (flat, refine_surface) to it and TetGen keeps those triangles.
  double edge_fraction = 0.005;
  /// Inside, TetGen's quality refinement grades the tets up to this fraction; a value <=
  /// edge_fraction meshes the whole volume at edge_fraction (0.5 % everywhere would be millions
  /// of tets for a sphere: 3.4 GB and more than 10 minutes here).
  double interior_edge_fraction = 0.02;
  double default_end_band = 0.01;   ///< default extrema: vertices within this fraction of the
                                    ///< principal-axis extent from either end
  int64_t slices = 120;             ///< level sets (>= 3), ends included
  std::array<int64_t, 3> resolution{{0, 0, 0}};  ///< (nU, nV, nW); all 0 = from target_hexes
  int64_t target_hexes = 8000;      ///< used when resolution is 0
  double corner_ratio_epsilon = 1.5;  ///< ε of Algorithm 2
  int64_t svdsa_iterations = 30;    ///< Algorithm 3 iterations
  int64_t smoothing_iterations = 30;
  double optimize_seconds = 60;     ///< time limit of the final optimize_mesh pass (run when a
                                    ///< corner scaled Jacobian is below 0.5); 0 = skip it. A
                                    ///< safety net: the iteration limit normally ends the pass,
                                    ///< so results do not depend on the machine's load
  int64_t optimize_iterations = 500;  ///< L-BFGS iterations of that pass; 0 = skip it
  int32_t threads = 0;              ///< quality evaluation threads; 0 = all
  /// A result whose two-sided boundary distance exceeds this fraction of the diagonal is
  /// refused (NotConverged): the sweep missed part of the shape. 0 = no limit.
  double max_hausdorff_relative = 0.05;
  /// Padding (§4.4): one layer of hexes over the whole boundary, which moves the valence-1
  /// rim edges of the end regions inside. -1 (default) = where an end region's rim is smooth
  /// (there the rim hexes are flat without it) and the mesh without padding has a minimum
  /// scaled Jacobian below 0.2 (padding adds components), 0 = never, 1 = always.
  int32_t padding = -1;
};

struct SweepSaddle {
  std::array<double, 3> position;
  double value;
  bool on_boundary;
};

struct SweepReport {
  int64_t num_tets = 0;
  int64_t num_tet_vertices = 0;
  int64_t num_slices = 0;
  int64_t max_slice_components = 0;  ///< components of the most branched level set
  int64_t junctions = 0;            ///< bifurcations meshed (2-way splits and merges, §4.3.1)
  int64_t tubes = 0;                ///< branches between ends and junctions
  std::vector<SweepSaddle> saddles;
  std::array<int64_t, 3> resolution{{0, 0, 0}};  ///< (nU, nV, nW) used, of the first tube
  int64_t hexes = 0;
  int64_t components = 0;           ///< base-complex components of the result
  double min_scaled_jacobian = 0;
  double avg_scaled_jacobian = 0;
  double hausdorff_relative = 0;    ///< two-sided boundary distance / input bbox diagonal
  bool padded = false;              ///< a padding layer was added
  int64_t medial_axis_slices = 0;   ///< slices cornered by the two-endpoint rule (§4.2.1), the
                                    ///< others by the PCA box
  int64_t distance_field_layers = 0;  ///< layers whose inner quad came from the distance field
                                      ///< (§4.2.3); the others used the uniform square layout
  // seconds per stage
  double seconds_tetrahedralize = 0, seconds_harmonic = 0, seconds_slicing = 0, seconds_corners = 0,
         seconds_parameterize = 0, seconds_smoothing = 0, seconds_checks = 0, seconds_total = 0;
};

}  // namespace hxs
