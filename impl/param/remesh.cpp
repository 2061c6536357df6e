// SPDX-License-Identifier: BSD-3-Clause
#include "param/remesh.hpp"

#include <chrono>
#include <string>

#include "core/error.hpp"
#include "param/resample_base_complex.hpp"
#include "param/sheet_layer_counts.hpp"
#include "core/parallel_chunks.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

// The role and curve of each vertex of the input: the caller's, else the surface model's own.
struct InputRoles {
  const std::vector<SurfaceRole>& roles;
  const std::vector<int32_t>& curves;
  bool own;  // the model was built from the input, so its edge keys are the input's vertex ids
};

// The feature curve a base-complex edge on the boundary lies on, or -1.
int32_t edge_curve(const BaseComplex& bc, int64_t edge, const SurfaceModel& model, const InputRoles& in) {
  const auto chain = bc.edge_vertices(BaseEdgeId(edge));
  if (in.own) {
    // On a feature curve when every mesh edge of the chain is a sharp edge of one curve.
    int32_t curve = model.curve_of_edge(chain[0].value(), chain[1].value());
    for (size_t k = 2; k < chain.size() && curve >= 0; ++k)
      if (model.curve_of_edge(chain[k - 1].value(), chain[k].value()) != curve) curve = -1;
    return curve;
  }
  // Else from the vertices' roles: every vertex on one curve, the ends possibly corners.
  int32_t curve = -1;
  for (size_t k = 0; k < chain.size(); ++k) {
    const size_t v = static_cast<size_t>(chain[k].value());
    if ((k == 0 || k + 1 == chain.size()) && in.roles[v] == SurfaceRole::Corner) continue;
    if (in.roles[v] != SurfaceRole::Curve || (curve >= 0 && in.curves[v] != curve)) return -1;
    curve = in.curves[v];
  }
  return curve;
}

// How each re-sampled vertex is held during optimisation: by the entity it was laid on.
BoundaryConstraints constraints_for(const ResampledMesh& r, const Structure& s, const SurfaceModel& model,
                                    const InputRoles& in) {
  const BaseComplex& bc = s.base_complex;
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
        const int32_t curve = edge_curve(bc, id, model, in);
        out.roles[v] = curve >= 0 ? SurfaceRole::Curve : SurfaceRole::Surface;
        out.curves[v] = curve;
        break;
      }
      case BaseComplexEntity::Node:
        out.roles[v] = in.roles[static_cast<size_t>(id)];
        out.curves[v] = in.curves[static_cast<size_t>(id)];
        break;
    }
  }
  return out;
}

}  // namespace

RemeshResult remesh(const HexMesh& mesh, const RemeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (options.target_hexes < 0) throw Error(ErrorCode::InvalidArgument, "the target element count must not be negative");
  if (mesh.num_hexes() == 0) throw Error(ErrorCode::InvalidMesh, "the mesh has no hexes");
  const Structure structure = extract_structure(mesh, options.progress.slice(0.0, 0.1));
  const int64_t target = options.target_hexes > 0 ? options.target_hexes : mesh.num_hexes();
  const std::vector<int64_t> layers = sheet_layer_counts(mesh, structure, target);
  options.progress.report(0.12, "re-sampling components");
  const ResampledMesh resampled = resample_base_complex(mesh, structure, layers);

  SurfaceModelOptions so;
  so.feature_angle_degrees = options.feature_angle_degrees;
  so.detect_features = options.boundary == BoundaryMode::SurfaceFeatures;
  const bool external = options.surface != nullptr;
  if (external != (options.vertex_roles != nullptr) || external != (options.vertex_curves != nullptr) ||
      (external && (options.vertex_roles->size() != static_cast<size_t>(mesh.num_vertices()) ||
                    options.vertex_curves->size() != static_cast<size_t>(mesh.num_vertices()))))
    throw Error(ErrorCode::InvalidArgument, "an external surface needs a role and a curve for every input vertex");
  const SurfaceModel own = external ? SurfaceModel() : SurfaceModel::from_hex_boundary(mesh, so);
  const SurfaceModel& model = external ? *options.surface : own;
  const InputRoles in{external ? *options.vertex_roles : model.source_roles(),
                      external ? *options.vertex_curves : model.source_curves(), !external};
  RemeshResult result;
  if (options.optimize) {
    OptimizeOptions oo;
    oo.boundary = options.boundary;
    oo.feature_angle_degrees = options.feature_angle_degrees;
    oo.max_iterations = options.max_iterations;
    oo.time_limit_seconds = options.time_limit_seconds;
    oo.threads = options.threads;
    oo.progress = options.progress.slice(0.15, 0.9);
    OptimizeResult optimised = optimize_mesh(resampled.mesh, model, constraints_for(resampled, structure, model, in), oo);
    result.mesh = std::move(optimised.mesh);
    result.report.quality = optimised.report;
  } else {
    result.mesh = resampled.mesh;
    result.report.quality = measure_mesh(result.mesh, model, options.threads);
  }
  options.progress.report(0.92, "checking the structure");
  result.report.hexes = result.mesh.num_hexes();
  result.report.components_before = structure.base_complex.num_components();
  result.report.components_after = extract_structure(result.mesh).base_complex.num_components();
  result.report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  options.progress.report(1.0, "remeshing");
  return result;
}

}  // namespace hxs
