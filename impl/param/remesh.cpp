// SPDX-License-Identifier: BSD-3-Clause
#include "param/remesh.hpp"

#include <chrono>
#include <string>

#include "core/error.hpp"
#include "core/unit_scale.hpp"
#include "param/carry_boundary_constraints.hpp"
#include "param/resample_base_complex.hpp"
#include "param/sheet_layer_counts.hpp"
#include "core/parallel_chunks.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {

RemeshResult remesh(const HexMesh& mesh, const RemeshOptions& options) {
  // Far from unit size: in exactly rescaled coordinates (core/unit_scale.hpp), then back.
  if (const int e = unit_scale_exponent(mesh); e != 0)
    return with_mesh_scaled_back(remesh(scale_by_power_of_two(mesh, e), options), e);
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
  if (external != (options.surface_constraints != nullptr))
    throw Error(ErrorCode::InvalidArgument, "an external surface needs the input's constraints on it, and only then");
  const SurfaceModel own = external ? SurfaceModel() : SurfaceModel::from_hex_boundary(mesh, so);
  const SurfaceModel& model = external ? *options.surface : own;
  const BoundaryConstraints input = external ? *options.surface_constraints : source_constraints(model, mesh.num_vertices());
  RemeshResult result;
  if (options.optimize) {
    OptimizeOptions oo;
    oo.boundary = options.boundary;
    oo.feature_angle_degrees = options.feature_angle_degrees;
    oo.max_iterations = options.max_iterations;
    oo.time_limit_seconds = options.time_limit_seconds;
    oo.threads = options.threads;
    oo.progress = options.progress.slice(0.15, 0.9);
    OptimizeResult optimised = optimize_mesh(resampled.mesh, model, carry_boundary_constraints(resampled, structure, input), oo);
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
