// SPDX-License-Identifier: BSD-3-Clause
// Node sets, side sets and element blocks: the labels solvers attach to a mesh (boundary
// conditions, loads, materials), kept beside a HexMesh by the readers and writers that can
// carry them (MEDIT references, Gmsh physical groups, Exodus II sets and blocks, CGNS
// boundary conditions, Abaqus *NSET/*ELSET/*SURFACE). A side is (hex, local face) with the
// face numbered as in core/hex_reference.hpp (0: u=0, 1: u=1, 2: v=0, 3: v=1, 4: w=0,
// 5: w=1).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hxs {

/// One face of one hex: hex id and local face 0..5 (hex_reference.hpp kFaceCorners).
struct HexFace {
  int64_t hex = -1;
  int face = -1;
  bool operator==(const HexFace& o) const { return hex == o.hex && face == o.face; }
};

/// A named set of vertices (Exodus node set, Gmsh physical point group, MEDIT vertex ref).
struct NodeSet {
  int64_t id = 0;  ///< >= 1, unique among node sets
  std::string name;
  std::vector<int64_t> vertices;  ///< vertex ids, no repeats
};

/// A named set of hex faces (Exodus side set, Gmsh physical surface, MEDIT quad ref, CGNS BC).
struct SideSet {
  int64_t id = 0;  ///< >= 1, unique among side sets
  std::string name;
  std::vector<HexFace> sides;  ///< no repeats
};

/// A named group of hexes (Exodus element block, Gmsh physical volume, MEDIT hex ref). Blocks
/// are disjoint: a hex is in at most one block.
struct ElementBlock {
  int64_t id = 0;  ///< >= 1, unique among blocks
  std::string name;
  std::vector<int64_t> hexes;  ///< hex ids, ascending
};

struct MeshSets {
  std::vector<NodeSet> node_sets;
  std::vector<SideSet> side_sets;
  std::vector<ElementBlock> element_blocks;
  bool empty() const { return node_sets.empty() && side_sets.empty() && element_blocks.empty(); }
};

/// Throws Error(InvalidArgument) naming the set unless: ids >= 1 and unique per kind; vertex
/// and hex ids in range; faces in 0..5; no repeats inside a set; no hex in two blocks.
void validate_mesh_sets(const HexMesh& mesh, const MeshSets& sets);

/// Per hex, the index into sets.element_blocks of its block, or -1. #hexes entries.
/// Precondition: validate_mesh_sets passed.
std::vector<int64_t> hex_block_index(const HexMesh& mesh, const MeshSets& sets);

/// The hex face with exactly these 4 vertices (any order). When two hexes share it, the one
/// whose face lists the vertices in the same cyclic order (the quad's normal pointing out of
/// that hex) wins, else the lower hex id. nullopt if no hex has such a face. Uses
/// mesh.topology() (Error(InvalidMesh) if a hex repeats a vertex).
std::optional<HexFace> find_hex_face(const HexMesh& mesh, const std::array<int64_t, 4>& quad);

/// The 4 vertices of a hex face, counter-clockwise seen from outside that hex.
std::array<int64_t, 4> hex_face_vertices(const HexMesh& mesh, const HexFace& side);

/// Every boundary quad as (owning hex, local face), in the order of
/// HexTopology::boundary_quads() (Error(InvalidMesh) if a hex repeats a vertex).
std::vector<HexFace> boundary_faces(const HexMesh& mesh);

/// Element blocks from one integer label per hex (component id, material id, MEDIT ref): one
/// block per distinct label, ascending; block id = label + id_offset (must end up >= 1), name
/// = name_prefix + label. Error(InvalidArgument) if labels.size() != #hexes or an id < 1.
std::vector<ElementBlock> blocks_from_labels(const HexMesh& mesh, const std::vector<int64_t>& labels,
                                             int64_t id_offset, const std::string& name_prefix);

}  // namespace hxs
