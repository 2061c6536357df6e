// SPDX-License-Identifier: BSD-3-Clause
#include "structure/extract_structure.hpp"

#include <string>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "structure/extract_base_complex.hpp"
#include "structure/extract_singularity_graph.hpp"
#include "core/progress.hpp"
#include "core/validate_mesh.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {

size_t Structure::memory_bytes() const {
  size_t bytes = sizeof(*this) + singularity.memory_bytes() + base_complex.memory_bytes();
  for (const auto& s : sheets.sheets) bytes += s.memory_bytes();
  for (const auto& c : chords.chords) bytes += c.memory_bytes();
  bytes += sheets.edge_sheet.capacity() * sizeof(int32_t) + chords.patch_chord.capacity() * sizeof(int32_t);
  return bytes;
}

Structure extract_structure(const HexMesh& mesh, const Progress& progress) {
  StructureOptions options;
  options.progress = progress;
  return extract_structure(mesh, options);
}

Structure extract_structure(const HexMesh& mesh, const StructureOptions& options) {
  return extract_structure(mesh, options, nullptr);
}

Structure extract_structure(const HexMesh& mesh, const StructureOptions& options, const KnownBlocks* known) {
  const Progress& stages = options.progress;
  stages.report(0.0, "building topology");
  const HexTopology& topology = mesh.topology(options.threads, stages.slice(0.0, 0.05));
  const VertexEdges vertex_edges(topology, options.threads);
  // The one definition of "valid for structure" (core/validate_mesh.hpp).
  require_valid_for_structure(mesh, vertex_edges, options.threads);
  Structure s;
  s.num_vertices = mesh.num_vertices();
  s.num_hexes = mesh.num_hexes();
  stages.report(0.05, "extracting the singularity graph");
  s.singularity = extract_singularity_graph(topology, vertex_edges);
  s.base_complex = extract_base_complex(mesh, topology, vertex_edges, s.singularity, stages.slice(0.1, 0.9),
                                        options.threads, known);
  stages.report(0.9, "extracting sheets and chords");
  s.sheets = extract_base_complex_sheets(s.base_complex);
  s.chords = extract_base_complex_chords(s.base_complex);
  stages.report(1.0, "structure done");
  return s;
}

}  // namespace hxs
