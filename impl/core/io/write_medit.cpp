// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/write_medit.hpp"

#include "core/io/atomic_file_writer.hpp"

namespace hxs {

void write_medit(const std::string& path, const HexMesh& mesh, const MeshSets& sets) {
  // A MEDIT vertex has one reference: the id of the first node set holding it.
  std::vector<int64_t> vertex_ref(static_cast<size_t>(mesh.num_vertices()), 0);
  for (auto s = sets.node_sets.rbegin(); s != sets.node_sets.rend(); ++s)
    for (const int64_t v : s->vertices) vertex_ref[static_cast<size_t>(v)] = s->id;
  const std::vector<int64_t> block = hex_block_index(mesh, sets);
  AtomicFileWriter w(path);
  w.write("MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n");
  w.write_int(mesh.num_vertices());
  w.write('\n');
  const std::vector<double>& xyz = mesh.coordinates();
  for (size_t v = 0; v < vertex_ref.size(); ++v) {
    for (size_t k = 0; k < 3; ++k) {
      w.write_double(xyz[3 * v + k]);
      w.write(' ');
    }
    w.write_int(vertex_ref[v]);
    w.write('\n');
  }
  size_t num_quads = 0;
  for (const SideSet& s : sets.side_sets) num_quads += s.sides.size();
  if (num_quads > 0) {
    w.write("\nQuadrilaterals\n");
    w.write_int(static_cast<int64_t>(num_quads));
    w.write('\n');
    for (const SideSet& s : sets.side_sets) {
      for (const HexFace& f : s.sides) {
        for (const int64_t v : hex_face_vertices(mesh, f)) {
          w.write_int(v + 1);
          w.write(' ');
        }
        w.write_int(s.id);
        w.write('\n');
      }
    }
  }
  w.write("\nHexahedra\n");
  w.write_int(mesh.num_hexes());
  w.write('\n');
  const std::vector<int64_t>& hexes = mesh.hexes();
  for (size_t i = 0; i < hexes.size(); i += 8) {
    for (size_t k = 0; k < 8; ++k) {
      w.write_int(hexes[i + k] + 1);
      w.write(' ');
    }
    const int64_t b = block[i / 8];
    w.write_int(b < 0 ? 0 : sets.element_blocks[static_cast<size_t>(b)].id);
    w.write('\n');
  }
  w.write("\nEnd\n");
  w.commit();
}

}  // namespace hxs
