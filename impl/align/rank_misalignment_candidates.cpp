// SPDX-License-Identifier: BSD-3-Clause
#include "align/rank_misalignment_candidates.hpp"

#include <algorithm>
#include <optional>

#include "align/coarse_base_complex.hpp"
#include "align/collapse_sheet.hpp"
#include "core/error.hpp"
#include "structure/compare_singularity_graphs.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

// N_B' after correcting `configuration` on (mesh, structure), or -1 when the correction breaks
// the structure.
int64_t components_after(const HexMesh& mesh, const Structure& structure, const ZigzagConfiguration& configuration,
                         const SingularityGraph& reference) {
  try {
    const CollapsedMesh collapsed = collapse_sheet(mesh, structure, configuration);
    if (collapsed.mesh.num_hexes() == 0) return -1;
    const Structure after = extract_structure(collapsed.mesh);
    return keeps_structure(after, reference) ? after.base_complex.num_components() : -1;
  } catch (const Error& e) {
    if (e.code() == ErrorCode::Cancelled) throw;
    return -1;  // a correction that makes the mesh non-manifold or repeats a vertex
  }
}

}  // namespace

bool keeps_structure(const Structure& corrected, const SingularityGraph& reference) {
  const BaseComplex& bc = corrected.base_complex;
  for (int64_t c = 0; c < bc.num_components(); ++c)
    if (bc.is_degenerate(ComponentId(c))) return false;
  return compare_singularity_graphs(reference, corrected.singularity).empty();
}

std::vector<RankedCandidate> rank_misalignment_candidates(const HexMesh& mesh, const Structure& structure,
                                                          const SingularityGraph& reference,
                                                          const std::vector<MisalignmentCandidate>& candidates,
                                                          const RankingOptions& options, const Progress& progress) {
  std::vector<RankedCandidate> out;
  if (candidates.empty()) return out;
  progress.report(0.0, "laying out the coarse base-complex");
  const std::optional<CoarseBaseComplex> coarse = coarse_base_complex(mesh, structure);
  for (size_t i = 0; i < candidates.size(); ++i) {
    progress.report(static_cast<double>(i) / static_cast<double>(candidates.size()), "ranking misalignment candidates");
    const MisalignmentCandidate& m = candidates[i];
    std::optional<ZigzagConfiguration> config = choose_zigzag_configuration(structure, m.sheet, options.seed);
    if (!config) continue;
    int64_t after = -1;
    if (coarse) {
      if (const auto c = to_coarse(*coarse, structure, *config)) after = components_after(coarse->mesh, coarse->structure, *c, reference);
    } else {
      after = components_after(mesh, structure, *config, reference);
    }
    if (after < 0) continue;
    RankedCandidate r;
    r.candidate = m;
    r.configuration = std::move(*config);
    r.geometry = static_cast<double>(m.face_quads) + options.beta * static_cast<double>(m.thickness * m.thickness);
    r.components_after = after;
    r.weight = options.alpha * r.geometry + static_cast<double>(after);
    out.push_back(std::move(r));
  }
  std::stable_sort(out.begin(), out.end(), [](const RankedCandidate& a, const RankedCandidate& b) { return a.weight < b.weight; });
  progress.report(1.0, "ranking misalignment candidates");
  return out;
}

}  // namespace hxs
