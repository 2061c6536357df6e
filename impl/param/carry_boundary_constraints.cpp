// SPDX-License-Identifier: BSD-3-Clause
#include "param/carry_boundary_constraints.hpp"

#include "core/error.hpp"

namespace hxs {
namespace {

// The one curve every vertex of `vertices` lies on (Curve, or Corner ending it), or -1.
int32_t common_curve(IdSpan<VertexId> chain, const BoundaryConstraints& old) {
  // Inner vertices decide; a chain without inner vertices is decided by its two ends.
  const size_t first = chain.size() > 2 ? 1 : 0, last = chain.size() > 2 ? chain.size() - 1 : chain.size();
  int32_t curve = -1;
  for (size_t k = first; k < last; ++k) {
    const size_t v = static_cast<size_t>(chain[k].value());
    if (old.roles[v] == SurfaceRole::Corner && chain.size() <= 2) continue;
    if (old.roles[v] != SurfaceRole::Curve) return -1;
    if (curve >= 0 && old.curves[v] != curve) return -1;
    curve = old.curves[v];
  }
  return curve;
}

}  // namespace

BoundaryConstraints carry_boundary_constraints(const ResampledMesh& r, const Structure& s, const BoundaryConstraints& old) {
  const BaseComplex& bc = s.base_complex;
  if (old.roles.size() != static_cast<size_t>(s.num_vertices) || old.curves.size() != old.roles.size())
    throw Error(ErrorCode::InvalidArgument, "the old constraints need one role and curve per old vertex");
  const size_t nv = r.vertex_entity.size();
  BoundaryConstraints out{std::vector<SurfaceRole>(nv, SurfaceRole::Interior), std::vector<int32_t>(nv, -1)};
  for (size_t v = 0; v < nv; ++v) {
    const int64_t id = r.vertex_entity_id[v];
    switch (r.vertex_entity[v]) {
      case BaseComplexEntity::Component:
        break;
      case BaseComplexEntity::Patch:
        if (bc.is_boundary_patch(PatchId(id))) out.roles[v] = SurfaceRole::Surface;
        break;
      case BaseComplexEntity::Edge: {
        if (!bc.edge_boundary[static_cast<size_t>(id)]) break;
        const int32_t curve = common_curve(bc.edge_vertices(BaseEdgeId(id)), old);
        out.roles[v] = curve >= 0 ? SurfaceRole::Curve : SurfaceRole::Surface;
        out.curves[v] = curve;
        break;
      }
      case BaseComplexEntity::Node:
        out.roles[v] = old.roles[static_cast<size_t>(id)];
        out.curves[v] = old.curves[static_cast<size_t>(id)];
        break;
    }
  }
  return out;
}

BoundaryConstraints source_constraints(const SurfaceModel& model, int64_t num_vertices) {
  if (model.source_roles().size() != static_cast<size_t>(num_vertices))
    throw Error(ErrorCode::InvalidArgument, "the surface model was not built from this mesh");
  return {model.source_roles(), model.source_curves()};
}

std::vector<double> project_onto_surface(const HexMesh& mesh, const BoundaryConstraints& c, const SurfaceModel& model) {
  if (c.roles.size() != static_cast<size_t>(mesh.num_vertices()) || c.curves.size() != c.roles.size())
    throw Error(ErrorCode::InvalidArgument, "the constraints need one role and curve per vertex");
  std::vector<double> xyz = mesh.coordinates();
  for (size_t v = 0; v < c.roles.size(); ++v) {
    Point3 p{xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
    if (c.roles[v] == SurfaceRole::Surface) p = model.project_to_surface(p);
    else if (c.roles[v] == SurfaceRole::Curve && c.curves[v] >= 0) p = model.project_to_curve(c.curves[v], p);
    else continue;
    for (int d = 0; d < 3; ++d) xyz[3 * v + static_cast<size_t>(d)] = p[static_cast<size_t>(d)];
  }
  return xyz;
}

}  // namespace hxs
