// SPDX-License-Identifier: BSD-3-Clause
// Saddles of a piecewise linear field on a tet mesh (Banchoff's link criterion, as used for
// the bifurcations of §4.3): an interior vertex whose lower or upper link has more than one
// component, or a surface vertex whose surface link changes sign more than twice. Ties are
// broken by vertex id (simulation of simplicity), so the result is deterministic.
#pragma once
#include <cstdint>
#include <vector>

#include "core/triangle_surface.hpp"
#include "generate/sweep_options.hpp"
#include "generate/tet_mesh.hpp"

namespace hxs {

/// `boundary` holds the surface triangles over the tet mesh's first vertices; vertices with
/// `fixed` set (the Dirichlet sets) are skipped. Ascending by u.
std::vector<SweepSaddle> find_saddles(const TetMesh& mesh, const TriangleSurface& boundary, const std::vector<double>& u,
                                      const std::vector<uint8_t>& fixed);

}  // namespace hxs
