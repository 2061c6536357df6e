// SPDX-License-Identifier: BSD-3-Clause
// Flattening of a disk-shaped slice by least-squares conformal maps (Lévy et al. 2002), with
// CGAL's Surface_mesh_parameterization (GPL-3; libhexstruct_generate only). §4.1.2.
#pragma once
#include <vector>

#include "generate/slice.hpp"

namespace hxs {

/// #vertices × 2 coordinates; counter-clockwise where the slice is (so orientation matches
/// grad u), scaled to the slice's own size (the boundary length is preserved).
/// Throws Error(NotConverged) when CGAL fails. Precondition: slice.is_disk().
std::vector<double> cgal_lscm(const Slice& slice);

}  // namespace hxs
