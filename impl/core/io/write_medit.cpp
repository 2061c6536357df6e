// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/write_medit.hpp"

#include "core/io/atomic_file_writer.hpp"

namespace hxs {

void write_medit(const std::string& path, const HexMesh& mesh) {
  AtomicFileWriter w(path);
  w.write("MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n");
  w.write_int(mesh.num_vertices());
  w.write('\n');
  w.write_point_lines(mesh.coordinates(), " 0\n");
  w.write("\nHexahedra\n");
  w.write_int(mesh.num_hexes());
  w.write('\n');
  const std::vector<int64_t>& hexes = mesh.hexes();
  for (size_t i = 0; i < hexes.size(); i += 8) {
    for (size_t k = 0; k < 8; ++k) {
      w.write_int(hexes[i + k] + 1);
      w.write(' ');
    }
    w.write("0\n");
  }
  w.write("\nEnd\n");
  w.commit();
}

}  // namespace hxs
