// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/write_ovm.hpp"

#include <algorithm>
#include <array>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/ovm_hex_numbering.hpp"

namespace hxs {
namespace {

struct PairHash {
  size_t operator()(const std::pair<int64_t, int64_t>& p) const noexcept {
    return std::hash<int64_t>()(p.first * 0x9E3779B97F4A7C15ll ^ p.second);
  }
};

struct QuadHash {
  size_t operator()(const std::array<int64_t, 4>& q) const noexcept {
    size_t h = 0;
    for (const int64_t v : q) h = h * 0x100000001B3ull ^ std::hash<int64_t>()(v);
    return h;
  }
};

bool same_cycle(const std::array<int64_t, 4>& a, const std::array<int64_t, 4>& b) {
  for (int r = 0; r < 4; ++r) {
    bool equal = true;
    for (int k = 0; k < 4 && equal; ++k) equal = a[static_cast<size_t>(k)] == b[static_cast<size_t>((k + r) % 4)];
    if (equal) return true;
  }
  return false;
}

}  // namespace

void write_ovm(const std::string& path, const HexMesh& mesh) {
  const int64_t nh = mesh.num_hexes();
  const std::vector<int64_t>& hexes = mesh.hexes();
  std::vector<int64_t> edges;  // 2 per edge
  std::unordered_map<std::pair<int64_t, int64_t>, int64_t, PairHash> edge_ids;
  std::vector<std::array<int64_t, 4>> faces;  // vertex cycles
  std::vector<int64_t> face_halfedges;        // 4 per face
  std::unordered_map<std::array<int64_t, 4>, std::vector<int64_t>, QuadHash> faces_by_set;
  std::vector<int64_t> cells(static_cast<size_t>(6 * nh));
  edge_ids.reserve(static_cast<size_t>(3 * nh + 16));
  faces_by_set.reserve(static_cast<size_t>(3 * nh + 16));

  auto halfedge = [&](int64_t a, int64_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = edge_ids.find(key);
    if (it == edge_ids.end()) {
      it = edge_ids.emplace(key, static_cast<int64_t>(edges.size() / 2)).first;
      edges.push_back(a);
      edges.push_back(b);
    }
    return 2 * it->second + (edges[static_cast<size_t>(2 * it->second)] == a ? 0 : 1);
  };

  for (int64_t h = 0; h < nh; ++h) {
    std::array<int64_t, 8> ovm{};
    for (int k = 0; k < 8; ++k) ovm[static_cast<size_t>(k)] = hexes[static_cast<size_t>(8 * h + ovm_hex::kOvmToVtk[k])];
    std::array<int64_t, 8> sorted = ovm;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      throw Error(ErrorCode::InvalidMesh, path + ": hex " + std::to_string(h) +
                                              " repeats a vertex; OVM cannot store its zero-length edge");
    for (int f = 0; f < 6; ++f) {
      std::array<int64_t, 4> cycle{};
      for (int k = 0; k < 4; ++k) cycle[static_cast<size_t>(k)] = ovm[static_cast<size_t>(ovm_hex::kFaces[f][k])];
      std::array<int64_t, 4> key = cycle;
      std::sort(key.begin(), key.end());
      std::vector<int64_t>& candidates = faces_by_set[key];
      const std::array<int64_t, 4> reversed = {cycle[3], cycle[2], cycle[1], cycle[0]};
      int64_t halfface = -1;
      for (const int64_t id : candidates) {
        if (same_cycle(faces[static_cast<size_t>(id)], cycle)) halfface = 2 * id;
        else if (same_cycle(faces[static_cast<size_t>(id)], reversed)) halfface = 2 * id + 1;
        if (halfface >= 0) break;
      }
      if (halfface < 0) {
        const int64_t id = static_cast<int64_t>(faces.size());
        faces.push_back(cycle);
        for (int k = 0; k < 4; ++k) face_halfedges.push_back(halfedge(cycle[static_cast<size_t>(k)], cycle[static_cast<size_t>((k + 1) % 4)]));
        candidates.push_back(id);
        halfface = 2 * id;
      }
      cells[static_cast<size_t>(6 * h + f)] = halfface;
    }
  }

  AtomicFileWriter w(path);
  w.write("OVM ASCII\nVertices\n");
  w.write_int(mesh.num_vertices());
  w.write('\n');
  const std::vector<double>& xyz = mesh.coordinates();
  for (size_t i = 0; i < xyz.size(); i += 3) {
    w.write_double(xyz[i]);
    w.write(' ');
    w.write_double(xyz[i + 1]);
    w.write(' ');
    w.write_double(xyz[i + 2]);
    w.write('\n');
  }
  w.write("Edges\n");
  w.write_int(static_cast<int64_t>(edges.size() / 2));
  w.write('\n');
  for (size_t e = 0; e < edges.size(); e += 2) {
    w.write_int(edges[e]);
    w.write(' ');
    w.write_int(edges[e + 1]);
    w.write('\n');
  }
  w.write("Faces\n");
  w.write_int(static_cast<int64_t>(faces.size()));
  w.write('\n');
  for (size_t i = 0; i < face_halfedges.size(); i += 4) {
    w.write('4');
    for (size_t k = 0; k < 4; ++k) {
      w.write(' ');
      w.write_int(face_halfedges[i + k]);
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
