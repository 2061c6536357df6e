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
/// triangles across shared edges, the band doubled (at most 64×) until the patch has at least 4 triangles.
ExtremaSets select_extrema(const TriangleSurface& surface, const SweepOptions& options);

}  // namespace hxs
