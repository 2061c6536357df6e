// SPDX-License-Identifier: BSD-3-Clause
#include "param/remesh.hpp"

#include <chrono>
#include <string>

#include "core/error.hpp"
#include "core/unit_scale.hpp"
#include "param/resample_base_complex.hpp"
#include "param/sheet_layer_counts.hpp"
#include "core/parallel_chunks.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

// How each re-sampled vertex is held during optimisation: by the entity it was laid on.
BoundaryConstraints constraints_for(const ResampledMesh& r, const Structure& s, const SurfaceModel& model) {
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
        // On a feature curve when every mesh edge of the chain is a sharp edge of one curve.
        const auto chain = bc.edge_vertices(BaseEdgeId(id));
        int32_t curve = model.curve_of_edge(chain[0].value(), chain[1].value());
        for (size_t k = 2; k < chain.size() && curve >= 0; ++k)
          if (model.curve_of_edge(chain[k - 1].value(), chain[k].value()) != curve) curve = -1;
        out.roles[v] = curve >= 0 ? SurfaceRole::Curve : SurfaceRole::Surface;
        out.curves[v] = curve;
        break;
      }
      case BaseComplexEntity::Node:
        out.roles[v] = model.source_roles()[static_cast<size_t>(id)];
        out.curves[v] = model.source_curves()[static_cast<size_t>(id)];
        break;
    }
  }
  return out;
}

}  // namespace

RemeshResult remesh(const HexMesh& mesh, const RemeshOptions& options) {
  // Far from unit size: in exactly rescaled coordinates (core/unit_scale.hpp), then back.
  if (const int e = unit_scale_exponent(mesh); e != 0) {
    RemeshResult r = remesh(scale_by_power_of_two(mesh, e), options);
    r.mesh = scale_by_power_of_two(r.mesh, -e);
    return r;
  }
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
  const SurfaceModel model = SurfaceModel::from_hex_boundary(mesh, so);
  RemeshResult result;
  if (options.optimize) {
    OptimizeOptions oo;
    oo.boundary = options.boundary;
    oo.feature_angle_degrees = options.feature_angle_degrees;
    oo.max_iterations = options.max_iterations;
    oo.time_limit_seconds = options.time_limit_seconds;
    oo.threads = options.threads;
    oo.progress = options.progress.slice(0.15, 0.9);
    OptimizeResult optimised = optimize_mesh(resampled.mesh, model, constraints_for(resampled, structure, model), oo);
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
