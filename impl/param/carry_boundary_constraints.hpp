// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "optimize/optimize_mesh.hpp"
#include "param/resample_base_complex.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// How each vertex of a re-sampled mesh is held during optimisation, carried over from how the
/// old mesh's vertices were held (`old`, per old vertex, against the same surface model): a
/// vertex laid on a base-complex node takes that node vertex's role; on a boundary
/// base-complex edge, Curve when every inner vertex of the edge's chain sits on one curve
/// (a chain of one mesh edge: when both ends are on it), else Surface; on a boundary patch,
/// Surface; inside a component, Interior. Linear in the new vertices plus the chains read.
BoundaryConstraints carry_boundary_constraints(const ResampledMesh& resampled, const Structure& old_structure,
                                               const BoundaryConstraints& old);

/// The constraints of a mesh against the surface model built from its own boundary: each
/// vertex as the model classified it.
BoundaryConstraints source_constraints(const SurfaceModel& model, int64_t num_vertices);

/// The mesh's coordinates (#vertices × 3) with its boundary vertices put back onto the surface
/// model as `constraints` hold them: Surface ones onto the surface, Curve ones onto their curve;
/// corners and interior vertices stay. O(#vertices · log #surface faces).
std::vector<double> project_onto_surface(const HexMesh& mesh, const BoundaryConstraints& constraints,
                                         const SurfaceModel& model);

}  // namespace hxs
