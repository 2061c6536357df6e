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
/// Default ends: the surface vertices whose coordinate along the principal axis (PCA of the
/// vertices) lies within `default_end_band` of the extent from the smallest / largest value,
/// the band doubled (at most 64×) until it holds at least 4 whole triangles.
ExtremaSets select_extrema(const TriangleSurface& surface, const SweepOptions& options);

}  // namespace hxs
