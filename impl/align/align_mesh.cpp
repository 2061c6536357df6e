// SPDX-License-Identifier: BSD-3-Clause
#include "align/align_mesh.hpp"

#include <chrono>

#include "align/correct_misalignments.hpp"
#include "core/error.hpp"
#include "core/unit_scale.hpp"
#include "param/remesh.hpp"
#include "structure/compare_singularity_graphs.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {

AlignResult align_mesh(const HexMesh& mesh, const AlignOptions& options) {
  // Far from unit size: in exactly rescaled coordinates (core/unit_scale.hpp), then back; every
  // reported length is relative.
  if (const int e = unit_scale_exponent(mesh); e != 0)
    return with_mesh_scaled_back(align_mesh(scale_by_power_of_two(mesh, e), options), e);
  const auto start = std::chrono::steady_clock::now();
  if (options.remesh.target_hexes < 0) throw Error(ErrorCode::InvalidArgument, "the target element count must not be negative");
  if (options.remesh.threads < 0) throw Error(ErrorCode::InvalidArgument, "threads must not be negative");
  if (!(options.max_boundary_distance >= 0))
    throw Error(ErrorCode::InvalidArgument, "max_boundary_distance must be >= 0");
  CorrectionOptions co;
  co.max_corrections = options.max_corrections;
  co.seed = options.seed;
  co.max_boundary_distance = options.max_boundary_distance;
  co.feature_angle_degrees = options.remesh.feature_angle_degrees;
  co.detect_features = options.remesh.boundary == BoundaryMode::SurfaceFeatures;
  co.progress = options.progress.slice(0.0, 0.4);
  const CorrectionResult corrected = correct_misalignments(mesh, co);

  RemeshOptions ro = options.remesh;
  ro.target_hexes = options.remesh.target_hexes > 0 ? options.remesh.target_hexes : mesh.num_hexes();
  ro.progress = options.progress.slice(0.4, 0.95);
  // Held on, and measured against, the input's surface: the corrected mesh's own boundary is
  // coarser where sheets were removed.
  ro.surface = &corrected.surface;
  ro.surface_constraints = &corrected.constraints;
  RemeshResult remeshed = remesh(corrected.mesh, ro);

  options.progress.report(0.95, "measuring against the input");
  AlignResult out;
  out.mesh = std::move(remeshed.mesh);
  AlignReport& r = out.report;
  r.candidates = corrected.candidates;
  r.corrections = static_cast<int64_t>(corrected.corrections.size());
  r.hexes = out.mesh.num_hexes();
  r.quality = remeshed.report.quality;  // its boundary distance is to the input's surface
  const Structure before = extract_structure(mesh);
  const Structure after = extract_structure(out.mesh);
  r.components_before = before.base_complex.num_components();
  r.components_after = after.base_complex.num_components();
  r.singular_edges_before = before.singularity.num_edges();
  r.singular_edges_after = after.singularity.num_edges();
  r.singularity_graph_unchanged = compare_singularity_graphs(before.singularity, after.singularity).empty();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  options.progress.report(1.0, "aligning");
  return out;
}

}  // namespace hxs
