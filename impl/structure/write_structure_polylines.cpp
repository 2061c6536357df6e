// SPDX-License-Identifier: BSD-3-Clause
#include "structure/write_structure_polylines.hpp"

#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"

namespace hxs {
namespace {

struct Polylines {
  std::vector<int64_t> offsets{0};  // #lines + 1
  std::vector<int64_t> vertices;    // mesh vertex ids
  std::vector<std::pair<std::string, std::vector<int64_t>>> cell_data;
};

void require_same_mesh(const HexMesh& mesh, const Structure& s) {
  if (mesh.num_vertices() != s.num_vertices || mesh.num_hexes() != s.num_hexes)
    throw Error(ErrorCode::InvalidArgument,
                "the mesh (" + std::to_string(mesh.num_vertices()) + " vertices, " + std::to_string(mesh.num_hexes()) +
                    " hexes) is not the one the structure was extracted from (" + std::to_string(s.num_vertices) +
                    " vertices, " + std::to_string(s.num_hexes) + " hexes)");
}

void write_polylines(const std::string& path, const HexMesh& mesh, const Polylines& lines, const char* title) {
  // Only the vertices the lines use, in order of first use.
  std::unordered_map<int64_t, int64_t> local;
  std::vector<int64_t> points;
  for (int64_t v : lines.vertices)
    if (local.emplace(v, static_cast<int64_t>(points.size())).second) points.push_back(v);
  AtomicFileWriter out(path);
  out.write("# vtk DataFile Version 3.0\n");
  out.write(title);
  out.write("\nASCII\nDATASET POLYDATA\nPOINTS ");
  out.write_int(static_cast<int64_t>(points.size()));
  out.write(" double\n");
  for (int64_t v : points) {
    const auto p = mesh.point(VertexId(v));
    out.write_double(p[0]);
    out.write(' ');
    out.write_double(p[1]);
    out.write(' ');
    out.write_double(p[2]);
    out.write('\n');
  }
  const int64_t n = static_cast<int64_t>(lines.offsets.size()) - 1;
  out.write("LINES ");
  out.write_int(n);
  out.write(' ');
  out.write_int(n + static_cast<int64_t>(lines.vertices.size()));
  out.write('\n');
  for (int64_t l = 0; l < n; ++l) {
    out.write_int(lines.offsets[l + 1] - lines.offsets[l]);
    for (int64_t i = lines.offsets[l]; i < lines.offsets[l + 1]; ++i) {
      out.write(' ');
      out.write_int(local[lines.vertices[i]]);
    }
    out.write('\n');
  }
  // FIELD data rather than SCALARS: VTK's legacy reader keeps only the first SCALARS array.
  out.write("CELL_DATA ");
  out.write_int(n);
  out.write("\nFIELD FieldData ");
  out.write_int(static_cast<int64_t>(lines.cell_data.size()));
  out.write('\n');
  for (const auto& [name, values] : lines.cell_data) {
    out.write(name);
    out.write(" 1 ");
    out.write_int(n);
    out.write(" int\n");
    for (int64_t v : values) {
      out.write_int(v);
      out.write('\n');
    }
  }
  out.commit();
}

}  // namespace

void write_singular_edges_vtk(const std::string& path, const HexMesh& mesh, const Structure& s) {
  require_same_mesh(mesh, s);
  Polylines lines;
  lines.cell_data = {{"valence", {}}, {"boundary", {}}, {"closed", {}}, {"singular_edge", {}}};
  for (int64_t e = 0; e < s.singularity.num_edges(); ++e) {
    const SingularEdgeId id(e);
    for (VertexId v : s.singularity.edge_vertices(id)) lines.vertices.push_back(v.value());
    lines.offsets.push_back(static_cast<int64_t>(lines.vertices.size()));
    const auto& info = s.singularity.edge(id);
    lines.cell_data[0].second.push_back(info.valence);
    lines.cell_data[1].second.push_back(info.boundary ? 1 : 0);
    lines.cell_data[2].second.push_back(info.closed ? 1 : 0);
    lines.cell_data[3].second.push_back(e);
  }
  write_polylines(path, mesh, lines, "hexstruct singular edges");
}

void write_base_complex_wireframe_vtk(const std::string& path, const HexMesh& mesh, const Structure& s) {
  require_same_mesh(mesh, s);
  const BaseComplex& bc = s.base_complex;
  Polylines lines;
  lines.cell_data = {{"valence", {}}, {"singular_valence", {}}, {"sheet", {}}, {"boundary", {}}, {"edge", {}}};
  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    const BaseEdgeId id(b);
    for (VertexId v : bc.edge_vertices(id)) lines.vertices.push_back(v.value());
    lines.offsets.push_back(static_cast<int64_t>(lines.vertices.size()));
    const int32_t se = bc.edge_singular[b];
    lines.cell_data[0].second.push_back(static_cast<int64_t>(bc.edge_component_list(id).size()));
    lines.cell_data[1].second.push_back(se >= 0 ? s.singularity.edge(SingularEdgeId(se)).valence : 0);
    lines.cell_data[2].second.push_back(s.sheets.edge_sheet[b]);
    lines.cell_data[3].second.push_back(bc.edge_boundary[b]);
    lines.cell_data[4].second.push_back(b);
  }
  write_polylines(path, mesh, lines, "hexstruct base-complex wireframe");
}

}  // namespace hxs
