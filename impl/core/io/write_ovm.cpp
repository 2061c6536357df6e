// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/write_ovm.hpp"

#include <algorithm>
#include <array>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/ovm_hex_numbering.hpp"

namespace hxs {
namespace {

// The VTK local face (hex_ref::kFaceCorners) holding the corners of each OVM half-face slot.
struct SlotFaces {
  int local_face[6];
};
constexpr SlotFaces slot_faces() {
  SlotFaces out{};
  for (int f = 0; f < 6; ++f)
    for (int lf = 0; lf < 6; ++lf) {
      int shared = 0;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) shared += ovm_hex::kOvmToVtk[ovm_hex::kFaces[f][j]] == hex_ref::kFaceCorners[lf][i];
      if (shared == 4) out.local_face[f] = lf;
    }
  return out;
}
constexpr SlotFaces kSlotFaces = slot_faces();

bool same_cycle(const std::array<VertexId, 4>& a, const std::array<int64_t, 4>& b) {
  for (int r = 0; r < 4; ++r) {
    bool equal = true;
    for (int k = 0; k < 4 && equal; ++k) equal = a[static_cast<size_t>(k)].value() == b[static_cast<size_t>((k + r) % 4)];
    if (equal) return true;
  }
  return false;
}

}  // namespace

void write_ovm(const std::string& path, const HexMesh& mesh) {
  const int64_t nh = mesh.num_hexes();
  const std::vector<int64_t>& hexes = mesh.hexes();
  for (int64_t h = 0; h < nh; ++h) {
    std::array<int64_t, 8> sorted{};
    std::copy(hexes.begin() + 8 * h, hexes.begin() + 8 * h + 8, sorted.begin());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Error(ErrorCode::InvalidMesh,
                  path + ": hex " + std::to_string(h) + " repeats a vertex; OVM cannot store its zero-length edge");
  }
  // The mesh's own deduplicated edges and quads become OVM's edges and faces.
  const HexTopology& topology = mesh.topology();

  // Half-faces of each hex, inward (OVM's convention), in OVM's slot order. Face q is written
  // as quad_vertices(q), which is outward for quad_hex(q, 0): half-face 2q is that listing,
  // 2q+1 its reverse.
  std::vector<int64_t> cells(static_cast<size_t>(6 * nh));
  for (int64_t h = 0; h < nh; ++h) {
    for (int f = 0; f < 6; ++f) {
      const int lf = kSlotFaces.local_face[f];
      const QuadId q = topology.hex_quad(HexId(h), lf);
      std::array<int64_t, 4> outward{};
      for (int k = 0; k < 4; ++k) outward[static_cast<size_t>(k)] = hexes[static_cast<size_t>(8 * h + hex_ref::kFaceCorners[lf][k])];
      const std::array<int64_t, 4> inward = {outward[3], outward[2], outward[1], outward[0]};
      const auto listed = topology.quad_vertices(q);
      if (same_cycle(listed, inward))
        cells[static_cast<size_t>(6 * h + f)] = 2 * q.value();
      else if (same_cycle(listed, outward))
        cells[static_cast<size_t>(6 * h + f)] = 2 * q.value() + 1;
      else
        throw Error(ErrorCode::InvalidMesh, path + ": face " + std::to_string(lf) + " of hex " + std::to_string(h) +
                                                " has the vertices of quad " + std::to_string(q.value()) +
                                                " in another cyclic order; OVM cannot store both");
    }
  }

  AtomicFileWriter w(path);
  w.write("OVM ASCII\nVertices\n");
  w.write_int(mesh.num_vertices());
  w.write('\n');
  w.write_point_lines(mesh.coordinates(), "\n");
  w.write("Edges\n");
  w.write_int(topology.num_edges());
  w.write('\n');
  for (int64_t e = 0; e < topology.num_edges(); ++e) {
    const auto ends = topology.edge_vertices(EdgeId(e));
    w.write_int(ends[0].value());
    w.write(' ');
    w.write_int(ends[1].value());
    w.write('\n');
  }
  w.write("Faces\n");
  w.write_int(topology.num_quads());
  w.write('\n');
  for (int64_t q = 0; q < topology.num_quads(); ++q) {
    const auto corners = topology.quad_vertices(QuadId(q));
    w.write('4');
    for (int k = 0; k < 4; ++k) {
      const EdgeId e = topology.quad_edge(QuadId(q), k);
      const bool forward = topology.edge_vertices(e)[0] == corners[static_cast<size_t>(k)];
      w.write(' ');
      w.write_int(2 * e.value() + (forward ? 0 : 1));
    }
    w.write('\n');
  }
  w.write("Polyhedra\n");
  w.write_int(nh);
  w.write('\n');
  for (size_t i = 0; i < cells.size(); i += 6) {
    w.write('6');
    for (size_t k = 0; k < 6; ++k) {
      w.write(' ');
      w.write_int(cells[i + k]);
    }
    w.write('\n');
  }
  w.commit();
}

}  // namespace hxs
