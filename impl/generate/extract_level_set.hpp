// SPDX-License-Identifier: BSD-3-Clause
// Level sets of the sweep function by marching tetrahedra (§4.1.2), and the two end caps (the
// surface regions where u is 0 or 1).
#pragma once
#include <vector>

#include "core/triangle_surface.hpp"
#include "generate/slice.hpp"
#include "generate/tet_mesh.hpp"

namespace hxs {

/// The components of {u = value}, each oriented along grad u. A vertex with u == value counts
/// as above it; crossing points are kept at least 1 % of an edge from its ends so that no
/// triangle degenerates.
std::vector<Slice> extract_level_set(const TetMesh& mesh, const std::vector<double>& u, double value);

/// The surface triangles (of `boundary`, over the tet mesh's first vertices) whose three
/// vertices are all in `set`, oriented along grad u: reversed for the u = 0 end. `vertex_tet`
/// (per boundary vertex, a tet containing it) gives each part its `tet`.
std::vector<Slice> extract_end_cap(const TriangleSurface& boundary, const std::vector<uint8_t>& in_set, bool is_minimum,
                                   double value, const std::vector<int64_t>& vertex_tet = {});

}  // namespace hxs
