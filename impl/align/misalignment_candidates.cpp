// SPDX-License-Identifier: BSD-3-Clause
#include "align/misalignment_candidates.hpp"


namespace hxs {

std::vector<uint8_t> nodes_on_singularity_graph(const Structure& structure) {
  const BaseComplex& bc = structure.base_complex;
  std::vector<uint8_t> on(static_cast<size_t>(bc.num_nodes()), 0);
  for (int64_t n = 0; n < bc.num_nodes(); ++n) on[n] = bc.node_singular[n] >= 0;
  // A node inside a singular edge ends the base-complex edges that lie on it.
  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    if (bc.edge_singular[b] < 0) continue;
    for (BaseNodeId n : bc.nodes(BaseEdgeId(b))) on[static_cast<size_t>(n.value())] = 1;
  }
  return on;
}

std::vector<MisalignmentCandidate> find_misalignment_candidates(const Structure& structure) {
  const BaseComplex& bc = structure.base_complex;
  const auto on_graph = nodes_on_singularity_graph(structure);
  // Base-complex edges per singular edge, to tell a part from the whole.
  std::vector<int64_t> pieces(static_cast<size_t>(structure.singularity.num_edges()), 0);
  for (int64_t b = 0; b < bc.num_edges(); ++b)
    if (bc.edge_singular[b] >= 0) ++pieces[static_cast<size_t>(bc.edge_singular[b])];
  std::vector<int64_t> in_sheet(pieces.size(), 0);

  std::vector<MisalignmentCandidate> out;
  const auto& sheets = structure.sheets.sheets;
  for (size_t s = 0; s < sheets.size(); ++s) {
    const BaseComplexSubset& sheet = sheets[s];
    if (sheet.touches_degenerate || sheet.components.empty() || sheet.middle.empty()) continue;
    bool ok = true;
    for (int32_t b : sheet.middle) {
      const int32_t sing = bc.edge_singular[static_cast<size_t>(b)];
      if (sing >= 0) {
        ++in_sheet[static_cast<size_t>(sing)];
        continue;
      }
      const auto ends = bc.nodes(BaseEdgeId(b));
      if (on_graph[static_cast<size_t>(ends[0].value())] && on_graph[static_cast<size_t>(ends[1].value())]) ok = false;
    }
    for (int32_t b : sheet.middle) {
      const int32_t sing = bc.edge_singular[static_cast<size_t>(b)];
      if (sing < 0) continue;
      if (in_sheet[static_cast<size_t>(sing)] >= pieces[static_cast<size_t>(sing)]) ok = false;
      in_sheet[static_cast<size_t>(sing)] = 0;  // reset for the next sheet
    }
    if (!ok) continue;
    MisalignmentCandidate c;
    c.sheet = static_cast<int32_t>(s);
    c.thickness = static_cast<int64_t>(bc.edge_mesh_edges(BaseEdgeId(sheet.middle.front())).size());
    c.components = static_cast<int64_t>(sheet.components.size());
    c.entangled = !sheet.regular();
    for (size_t k = 0; k < sheet.components.size(); ++k) {
      const auto& dims = bc.component_dims[static_cast<size_t>(sheet.components[k])];
      for (int axis = 0; axis < 3; ++axis)
        if (sheet.component_axes[k] & (1u << axis))
          c.face_quads += static_cast<int64_t>(dims[(axis + 1) % 3]) * dims[(axis + 2) % 3];
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace hxs
