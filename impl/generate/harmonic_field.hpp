// SPDX-License-Identifier: BSD-3-Clause
// The sweep function u of §4.1.1: ∇²u = 0 on the tet mesh by the Galerkin (P1) Laplacian,
// u = 0 on one vertex set and u = 1 on another, solved by a sparse (supernodal) Cholesky factorisation.
#pragma once
#include <cstdint>
#include <vector>

#include "generate/tet_mesh.hpp"

namespace hxs {

/// One value per tet vertex, in [0, 1] up to round-off. Throws Error(NotConverged) when the
/// factorisation fails (a part of the volume not connected to either set).
std::vector<double> harmonic_field(const TetMesh& mesh, const std::vector<int64_t>& zero_set,
                                   const std::vector<int64_t>& one_set);

/// The gradient of the piecewise linear field u on tet t (constant per tet).
void tet_gradient(const TetMesh& mesh, const std::vector<double>& u, int64_t t, double out_gradient[3]);

}  // namespace hxs
