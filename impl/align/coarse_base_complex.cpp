// SPDX-License-Identifier: BSD-3-Clause
#include "align/coarse_base_complex.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/vertex_edges.hpp"
#include "param/resample_base_complex.hpp"
#include "structure/compare_singularity_graphs.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

std::optional<CoarseBaseComplex> try_layers(const HexMesh& mesh, const Structure& s, int64_t layers) {
  const BaseComplex& bc = s.base_complex;
  ResampledMesh r = resample_base_complex(mesh, s, std::vector<int64_t>(s.sheets.sheets.size(), layers));
  CoarseBaseComplex out;
  out.layers = layers;
  out.mesh = std::move(r.mesh);
  try {
    out.structure = extract_structure(out.mesh);
  } catch (const Error&) {
    return std::nullopt;
  }
  const BaseComplex& cb = out.structure.base_complex;
  if (cb.num_nodes() != bc.num_nodes() || cb.num_edges() != bc.num_edges() || cb.num_patches() != bc.num_patches() ||
      cb.num_components() != bc.num_components() ||
      !compare_singularity_graphs(s.singularity, out.structure.singularity).empty())
    return std::nullopt;
  // Coarse vertices of the original nodes (by their old vertex) and edge midpoints.
  const size_t nv = static_cast<size_t>(out.mesh.num_vertices());
  std::vector<int64_t> vertex_of_old(static_cast<size_t>(mesh.num_vertices()), -1);
  std::vector<int64_t> midpoint(static_cast<size_t>(bc.num_edges()), -1);
  for (size_t v = 0; v < nv; ++v) {
    if (r.vertex_entity[v] == BaseComplexEntity::Node) vertex_of_old[static_cast<size_t>(r.vertex_entity_id[v])] = static_cast<int64_t>(v);
    if (r.vertex_entity[v] == BaseComplexEntity::Edge) midpoint[static_cast<size_t>(r.vertex_entity_id[v])] = static_cast<int64_t>(v);
  }
  std::vector<int32_t> node_of_vertex(nv, -1);
  for (int64_t n = 0; n < cb.num_nodes(); ++n) node_of_vertex[static_cast<size_t>(cb.node_vertex[n])] = static_cast<int32_t>(n);
  out.node_map.assign(static_cast<size_t>(bc.num_nodes()), -1);
  for (int64_t n = 0; n < bc.num_nodes(); ++n) {
    const int64_t v = vertex_of_old[static_cast<size_t>(bc.node_vertex[n])];
    if (v < 0 || node_of_vertex[static_cast<size_t>(v)] < 0) return std::nullopt;
    out.node_map[n] = node_of_vertex[static_cast<size_t>(v)];
  }
  const HexTopology& t = out.mesh.topology();
  const VertexEdges ve(t);
  std::vector<int32_t> base_of_mesh_edge(static_cast<size_t>(t.num_edges()), -1);
  for (int64_t b = 0; b < cb.num_edges(); ++b)
    for (EdgeId e : cb.edge_mesh_edges(BaseEdgeId(b))) base_of_mesh_edge[static_cast<size_t>(e.value())] = static_cast<int32_t>(b);
  out.edge_map.assign(static_cast<size_t>(bc.num_edges()), -1);
  std::vector<uint8_t> used(static_cast<size_t>(cb.num_edges()), 0);
  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    const auto ends = bc.nodes(BaseEdgeId(b));
    const int32_t c0 = out.node_map[static_cast<size_t>(ends[0].value())], c1 = out.node_map[static_cast<size_t>(ends[1].value())];
    const VertexId a(cb.node_vertex[static_cast<size_t>(c0)]);
    const VertexId z = layers == 1 ? VertexId(cb.node_vertex[static_cast<size_t>(c1)]) : VertexId(midpoint[static_cast<size_t>(b)]);
    if (!z.valid()) return std::nullopt;
    const EdgeId e = ve.edge_between(a, z);
    if (!e.valid()) return std::nullopt;
    const int32_t cbe = base_of_mesh_edge[static_cast<size_t>(e.value())];
    if (cbe < 0 || used[static_cast<size_t>(cbe)]) return std::nullopt;
    const auto cends = cb.nodes(BaseEdgeId(cbe));
    const bool same = (cends[0].value() == c0 && cends[1].value() == c1) || (cends[0].value() == c1 && cends[1].value() == c0);
    if (!same) return std::nullopt;
    used[static_cast<size_t>(cbe)] = 1;
    out.edge_map[b] = cbe;
  }
  return out;
}

}  // namespace

std::optional<CoarseBaseComplex> coarse_base_complex(const HexMesh& mesh, const Structure& structure) {
  for (int64_t layers : {1, 2})
    if (auto c = try_layers(mesh, structure, layers)) return c;
  return std::nullopt;
}

std::optional<ZigzagConfiguration> to_coarse(const CoarseBaseComplex& coarse, const Structure& original,
                                             const ZigzagConfiguration& configuration) {
  const auto& middle = original.sheets.sheets.at(static_cast<size_t>(configuration.sheet)).middle;
  const int32_t first = coarse.edge_map[static_cast<size_t>(middle.front())];
  const int32_t sheet = coarse.structure.sheets.edge_sheet[static_cast<size_t>(first)];
  const auto& coarse_middle = coarse.structure.sheets.sheets[static_cast<size_t>(sheet)].middle;
  if (coarse_middle.size() != middle.size()) return std::nullopt;
  ZigzagConfiguration out;
  out.sheet = sheet;
  out.survivor.assign(middle.size(), -1);
  for (size_t k = 0; k < middle.size(); ++k) {
    const int32_t e = coarse.edge_map[static_cast<size_t>(middle[k])];
    const auto it = std::lower_bound(coarse_middle.begin(), coarse_middle.end(), e);
    if (it == coarse_middle.end() || *it != e) return std::nullopt;
    out.survivor[static_cast<size_t>(it - coarse_middle.begin())] = coarse.node_map[static_cast<size_t>(configuration.survivor[k])];
  }
  return out;
}

}  // namespace hxs
