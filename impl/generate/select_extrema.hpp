// SPDX-License-Identifier: BSD-3-Clause
// The Dirichlet vertex sets of the sweep's harmonic field (§4.1.1): the user's points with a
// radius, vertex ids or plane region, or by default the two ends of the principal axis.
#pragma once
#include <cstdint>
#include <vector>

#include "core/triangle_surface.hpp"
#include "generate/sweep_options.hpp"

namespace hxs {

struct ExtremaSets {
  std::vector<int64_t> minimum;  ///< surface vertex ids with u = 0, ascending
  std::vector<int64_t> maximum;  ///< surface vertex ids with u = 1, ascending
};

/// Throws Error(InvalidArgument) for an out-of-range id, an empty set, or overlapping sets.
/// Default ends: at each end of the principal axis (PCA of the vertices), the patch of whole
/// triangles within `default_end_band` of the extent reached from the extreme vertex's
/// triangles across shared edges, the band doubled (at most 64×) until the patch has at least 4
/// triangles; when the triangles those vertices close are no disk (end_region_is_disk), the band
/// is halved (at most 6 times), and last the star of the extreme vertex is taken.
ExtremaSets select_extrema(const TriangleSurface& surface, const SweepOptions& options);

/// Whether the surface triangles whose three corners are all in `vertex_ids` (an end region as
/// the sweep takes it) form one disk: edge-connected, Euler characteristic 1, one boundary loop,
/// no pinched vertex.
bool end_region_is_disk(const TriangleSurface& surface, const std::vector<int64_t>& vertex_ids);

}  // namespace hxs
