// SPDX-License-Identifier: BSD-3-Clause
#include "align/correct_misalignments.hpp"

#include <algorithm>

#include "align/collapse_sheet.hpp"
#include "align/misalignment_candidates.hpp"
#include "align/rank_misalignment_candidates.hpp"
#include "core/error.hpp"
#include "optimize/optimize_mesh.hpp"
#include "optimize/surface_model.hpp"
#include "param/carry_boundary_constraints.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

// The constraints after a correction: a merged vertex takes the strongest of its members'
// (corner over curve over surface over interior), so a boundary column end keeps the vertex on
// the boundary.
BoundaryConstraints carry_constraints(const BoundaryConstraints& old, const CollapsedMesh& c) {
  const size_t n = static_cast<size_t>(c.mesh.num_vertices());
  BoundaryConstraints out{std::vector<SurfaceRole>(n, SurfaceRole::Interior), std::vector<int32_t>(n, -1)};
  for (size_t v = 0; v < c.new_vertex.size(); ++v) {
    const int64_t w = c.new_vertex[v];
    if (w < 0 || old.roles[v] <= out.roles[static_cast<size_t>(w)]) continue;
    out.roles[static_cast<size_t>(w)] = old.roles[v];
    out.curves[static_cast<size_t>(w)] = old.curves[v];
  }
  return out;
}

}  // namespace

CorrectionResult correct_misalignments(const HexMesh& mesh, const CorrectionOptions& options) {
  if (mesh.num_hexes() == 0) throw Error(ErrorCode::InvalidMesh, "the mesh has no hexes");
  if (options.max_corrections < -1) throw Error(ErrorCode::InvalidArgument, "max_corrections must be -1 (no limit) or >= 0");
  CorrectionResult out;
  out.structure = extract_structure(mesh, options.progress.slice(0.0, 0.1));
  out.mesh = mesh;
  const SingularityGraph reference = out.structure.singularity;
  SurfaceModel& model = out.surface;
  BoundaryConstraints roles;
  if (options.project_boundary) {
    SurfaceModelOptions so;
    so.feature_angle_degrees = options.feature_angle_degrees;
    so.detect_features = options.detect_features;
    model = SurfaceModel::from_hex_boundary(mesh, so);
    roles = source_constraints(model, mesh.num_vertices());
  }
  std::vector<MisalignmentCandidate> candidates = find_misalignment_candidates(out.structure);
  out.candidates = static_cast<int64_t>(candidates.size());
  // The geometric acceptance needs the input's surface (built above when projecting).
  const bool geometry_checked = options.project_boundary && (options.keep_untangled || options.max_boundary_distance > 0);
  const int64_t inverted = geometry_checked && options.keep_untangled ? measure_mesh(mesh, model, 1).inverted : 0;
  RankingOptions ro;
  ro.alpha = options.alpha;
  ro.beta = options.beta;
  ro.seed = options.seed;
  const int64_t rounds = out.structure.base_complex.num_components();
  for (int64_t round = 0; round < rounds && !candidates.empty(); ++round) {
    if (options.max_corrections >= 0 && static_cast<int64_t>(out.corrections.size()) >= options.max_corrections) break;
    // Progress: the share of this round among the rounds the candidates left suggest.
    const double done = static_cast<double>(round) / static_cast<double>(round + static_cast<int64_t>(candidates.size()));
    const double next = static_cast<double>(round + 1) / static_cast<double>(round + 1 + static_cast<int64_t>(candidates.size()) - 1);
    const Progress step = options.progress.slice(0.1 + 0.9 * done, 0.1 + 0.9 * std::max(done, std::min(1.0, next)));
    const auto ranked = rank_misalignment_candidates(out.mesh, out.structure, reference, candidates, ro, step);
    bool applied = false;
    for (const RankedCandidate& r : ranked) {
      try {
        // Geometry first (one distance query per boundary sample), then the structure.
        CollapsedMesh collapsed = collapse_sheet(out.mesh, out.structure, r.configuration);
        BoundaryConstraints next_roles;
        HexMesh next = collapsed.mesh;
        if (options.project_boundary) {
          next_roles = carry_constraints(roles, collapsed);
          next = HexMesh(project_onto_surface(collapsed.mesh, next_roles, model), collapsed.mesh.hexes());
        }
        if (geometry_checked) {
          if (options.max_boundary_distance > 0 &&
              relative_boundary_distance(next, model, 1) > options.max_boundary_distance)
            continue;
          if (options.keep_untangled && measure_mesh(next, model, 1).inverted > inverted) continue;
        }
        Structure after = extract_structure(next);
        if (!keeps_structure(after, reference) ||
            after.base_complex.num_components() >= out.structure.base_complex.num_components())
          continue;
        AppliedCorrection a;
        a.sheet = r.candidate.sheet;
        a.components_before = out.structure.base_complex.num_components();
        a.components_after = after.base_complex.num_components();
        a.face_quads = r.candidate.face_quads;
        a.thickness = r.candidate.thickness;
        a.entangled = r.candidate.entangled;
        out.corrections.push_back(a);
        out.mesh = std::move(next);
        roles = std::move(next_roles);
        out.structure = std::move(after);
        applied = true;
        break;
      } catch (const Error& e) {
        if (e.code() == ErrorCode::Cancelled) throw;
      }
    }
    if (!applied) break;
    candidates = find_misalignment_candidates(out.structure);
  }
  out.constraints = std::move(roles);
  options.progress.report(1.0, "correcting misalignments");
  return out;
}

}  // namespace hxs
