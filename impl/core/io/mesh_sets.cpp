// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/mesh_sets.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"

namespace hxs {
namespace {

template <class Set>
void check_ids(const std::vector<Set>& sets, const char* kind) {
  std::set<int64_t> seen;
  for (const Set& s : sets) {
    if (s.id < 1)
      throw Error(ErrorCode::InvalidArgument, std::string(kind) + " '" + s.name + "' has id " + std::to_string(s.id) +
                                                  "; ids must be >= 1");
    if (!seen.insert(s.id).second)
      throw Error(ErrorCode::InvalidArgument, std::string("two ") + kind + "s have id " + std::to_string(s.id));
  }
}

std::string label(const char* kind, int64_t id, const std::string& name) {
  return std::string(kind) + " " + std::to_string(id) + (name.empty() ? "" : " '" + name + "'");
}

}  // namespace

void validate_mesh_sets(const HexMesh& mesh, const MeshSets& sets) {
  check_ids(sets.node_sets, "node set");
  check_ids(sets.side_sets, "side set");
  check_ids(sets.element_blocks, "element block");
  const int64_t nv = mesh.num_vertices(), nh = mesh.num_hexes();
  for (const NodeSet& s : sets.node_sets) {
    std::vector<char> seen(static_cast<size_t>(nv), 0);
    for (const int64_t v : s.vertices) {
      if (v < 0 || v >= nv)
        throw Error(ErrorCode::InvalidArgument, label("node set", s.id, s.name) + " holds vertex " + std::to_string(v) +
                                                    " of " + std::to_string(nv));
      if (seen[static_cast<size_t>(v)]++)
        throw Error(ErrorCode::InvalidArgument, label("node set", s.id, s.name) + " holds vertex " + std::to_string(v) + " twice");
    }
  }
  for (const SideSet& s : sets.side_sets) {
    std::set<std::pair<int64_t, int>> seen;
    for (const HexFace& f : s.sides) {
      if (f.hex < 0 || f.hex >= nh || f.face < 0 || f.face >= hex_ref::kFaces)
        throw Error(ErrorCode::InvalidArgument, label("side set", s.id, s.name) + " holds side (hex " +
                                                    std::to_string(f.hex) + ", face " + std::to_string(f.face) + ") of " +
                                                    std::to_string(nh) + " hexes with faces 0..5");
      if (!seen.insert({f.hex, f.face}).second)
        throw Error(ErrorCode::InvalidArgument, label("side set", s.id, s.name) + " holds side (hex " +
                                                    std::to_string(f.hex) + ", face " + std::to_string(f.face) + ") twice");
    }
  }
  std::vector<int64_t> owner(static_cast<size_t>(nh), -1);
  for (const ElementBlock& b : sets.element_blocks) {
    for (const int64_t h : b.hexes) {
      if (h < 0 || h >= nh)
        throw Error(ErrorCode::InvalidArgument, label("element block", b.id, b.name) + " holds hex " + std::to_string(h) +
                                                    " of " + std::to_string(nh));
      if (owner[static_cast<size_t>(h)] >= 0)
        throw Error(ErrorCode::InvalidArgument, "hex " + std::to_string(h) + " is in element block " +
                                                    std::to_string(owner[static_cast<size_t>(h)]) + " and in " +
                                                    label("element block", b.id, b.name) + "; blocks must be disjoint");
      owner[static_cast<size_t>(h)] = b.id;
    }
  }
}

std::vector<int64_t> hex_block_index(const HexMesh& mesh, const MeshSets& sets) {
  std::vector<int64_t> out(static_cast<size_t>(mesh.num_hexes()), -1);
  for (size_t b = 0; b < sets.element_blocks.size(); ++b)
    for (const int64_t h : sets.element_blocks[b].hexes) out[static_cast<size_t>(h)] = static_cast<int64_t>(b);
  return out;
}

std::array<int64_t, 4> hex_face_vertices(const HexMesh& mesh, const HexFace& side) {
  std::array<int64_t, 4> out{};
  for (int k = 0; k < 4; ++k)
    out[static_cast<size_t>(k)] = mesh.hex_vertex(HexId(side.hex), hex_ref::kFaceCorners[static_cast<size_t>(side.face)][static_cast<size_t>(k)]).value();
  return out;
}

std::optional<HexFace> find_hex_face(const HexMesh& mesh, const std::array<int64_t, 4>& quad) {
  for (const int64_t v : quad)
    if (v < 0 || v >= mesh.num_vertices()) return std::nullopt;
  std::array<int64_t, 4> sorted = quad;
  std::sort(sorted.begin(), sorted.end());
  const HexTopology& topo = mesh.topology();
  std::optional<HexFace> found;
  for (const HexId h : topo.vertex_hexes(VertexId(quad[0]))) {
    for (int f = 0; f < hex_ref::kFaces; ++f) {
      const HexFace candidate{h.value(), f};
      const std::array<int64_t, 4> corners = hex_face_vertices(mesh, candidate);
      std::array<int64_t, 4> cs = corners;
      std::sort(cs.begin(), cs.end());
      if (cs != sorted) continue;
      // Same cyclic order: the quad's normal points out of this hex.
      const auto start = std::find(corners.begin(), corners.end(), quad[0]) - corners.begin();
      bool same = true;
      for (int k = 0; k < 4; ++k)
        same = same && corners[static_cast<size_t>((start + k) % 4)] == quad[static_cast<size_t>(k)];
      if (same) return candidate;
      if (!found) found = candidate;
    }
  }
  return found;
}

std::vector<HexFace> boundary_faces(const HexMesh& mesh) {
  const HexTopology& topo = mesh.topology();
  std::vector<HexFace> out;
  out.reserve(topo.boundary_quads().size());
  for (const QuadId q : topo.boundary_quads()) out.push_back({topo.quad_hex(q, 0).value(), topo.quad_local_face(q, 0)});
  return out;
}

std::vector<ElementBlock> blocks_from_labels(const HexMesh& mesh, const std::vector<int64_t>& labels,
                                             int64_t id_offset, const std::string& name_prefix) {
  if (static_cast<int64_t>(labels.size()) != mesh.num_hexes())
    throw Error(ErrorCode::InvalidArgument, std::to_string(labels.size()) + " labels for " +
                                                std::to_string(mesh.num_hexes()) + " hexes");
  std::map<int64_t, std::vector<int64_t>> by_label;
  for (size_t h = 0; h < labels.size(); ++h) by_label[labels[h]].push_back(static_cast<int64_t>(h));
  std::vector<ElementBlock> out;
  for (auto& [l, hexes] : by_label) {
    ElementBlock b;
    b.id = l + id_offset;
    if (b.id < 1)
      throw Error(ErrorCode::InvalidArgument, "label " + std::to_string(l) + " + offset " + std::to_string(id_offset) +
                                                  " gives block id " + std::to_string(b.id) + "; ids must be >= 1");
    b.name = name_prefix + std::to_string(l);
    b.hexes = std::move(hexes);
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace hxs
