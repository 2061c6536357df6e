// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/gmsh_io.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::ScratchDir;
using io_test::shared;
using io_test::spit;

// Sets on a 2x2x1 grid: two blocks, the bottom (z = 0) as a side set, the 4 top corners
// as a node set.
MeshSets sample_sets(const HexMesh& mesh) {
  MeshSets s;
  s.element_blocks = {{3, "left", {0, 2}}, {5, "right hexes", {1}}};  // hex 3 unblocked
  SideSet bottom{11, "bottom", {}};
  for (const HexFace& f : boundary_faces(mesh))
    if (f.face == 4) bottom.sides.push_back(f);
  s.side_sets = {bottom};
  s.node_sets = {{2, "top corners", {9, 11, 15, 17}}};
  (void)mesh;
  return s;
}

void expect_same_sets(const MeshSets& a, const MeshSets& b, bool names) {
  ASSERT_EQ(a.element_blocks.size(), b.element_blocks.size());
  for (size_t i = 0; i < a.element_blocks.size(); ++i) {
    EXPECT_EQ(a.element_blocks[i].id, b.element_blocks[i].id);
    if (names) EXPECT_EQ(a.element_blocks[i].name, b.element_blocks[i].name);
    EXPECT_EQ(a.element_blocks[i].hexes, b.element_blocks[i].hexes);
  }
  ASSERT_EQ(a.side_sets.size(), b.side_sets.size());
  for (size_t i = 0; i < a.side_sets.size(); ++i) {
    EXPECT_EQ(a.side_sets[i].id, b.side_sets[i].id);
    if (names) EXPECT_EQ(a.side_sets[i].name, b.side_sets[i].name);
    std::vector<std::pair<int64_t, int>> x, y;
    for (const HexFace& f : a.side_sets[i].sides) x.push_back({f.hex, f.face});
    for (const HexFace& f : b.side_sets[i].sides) y.push_back({f.hex, f.face});
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    EXPECT_EQ(x, y);
  }
  ASSERT_EQ(a.node_sets.size(), b.node_sets.size());
  for (size_t i = 0; i < a.node_sets.size(); ++i) {
    EXPECT_EQ(a.node_sets[i].id, b.node_sets[i].id);
    if (names) EXPECT_EQ(a.node_sets[i].name, b.node_sets[i].name);
    EXPECT_EQ(a.node_sets[i].vertices, b.node_sets[i].vertices);
  }
}

TEST(GmshIo, SharedMfemV22FileReads) {
  const ReadResult r = read_hex_mesh(shared("hex/mfem/unstructured_hex.v22.msh"));
  EXPECT_EQ(r.format, MeshFormat::Gmsh);
  EXPECT_EQ(r.mesh.num_vertices(), 573);  // MANIFEST.md
  EXPECT_EQ(r.mesh.num_hexes(), 400);
  EXPECT_EQ(static_cast<int64_t>(boundary_faces(r.mesh).size()), 252);  // MANIFEST.md bnd_quads
}

TEST(GmshIo, RoundTripKeepsMeshAndSetsInBothVersions) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 2, 1, 0.2);
  const MeshSets sets = sample_sets(mesh);
  for (const int version : {2, 4}) {
    WriteOptions o;
    o.sets = sets;
    o.gmsh_version = version;
    const std::string path = dir.file("m" + std::to_string(version) + ".msh");
    write_hex_mesh(path, mesh, o);
    const std::string head = io_test::slurp(path).substr(0, 40);
    EXPECT_NE(head.find(version == 2 ? "2.2 0 8" : "4.1 0 8"), std::string::npos);
    const ReadResult r = read_hex_mesh(path);
    io_test::expect_same_mesh(mesh, r.mesh, path);
    expect_same_sets(sets, r.sets, true);
  }
}

TEST(GmshIo, SharedMeshesRoundTrip) {
  ScratchDir dir;
  for (const char* name : {"hex/mfem/unstructured_hex.v22.msh", "hex/pz_hexalab_copies/knob.mesh"}) {
    const ReadResult a = read_hex_mesh(shared(name));
    WriteOptions o;
    o.sets = a.sets;
    write_hex_mesh(dir.file("x.msh"), a.mesh, o);
    const ReadResult b = read_hex_mesh(dir.file("x.msh"));
    io_test::expect_same_mesh(a.mesh, b.mesh, name);
    expect_same_sets(a.sets, b.sets, false);
  }
}

TEST(GmshIo, HandWrittenV41WithPhysicalGroupsAndSparseTags) {
  // Two hexes stacked in z, node tags 10..21 (sparse), the top face as physical surface 7
  // "lid", the volume as physical 1 "steel", node 10 as physical point 3.
  const std::string text = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
3
0 3 "origin"
2 7 "lid"
3 1 "steel"
$EndPhysicalNames
$Entities
1 0 1 1
1 0 0 0 1 3
1 0 0 2 1 1 2 1 7 0
1 0 0 0 1 1 2 1 1 0
$EndEntities
$Nodes
1 12 10 21
3 1 0 12
10
11
12
13
14
15
16
17
18
19
20
21
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
0 0 2
1 0 2
1 1 2
0 1 2
$EndNodes
$Elements
3 4 1 4
3 1 5 2
1 10 11 12 13 14 15 16 17
2 14 15 16 17 18 19 20 21
2 1 3 1
3 18 19 20 21
0 1 15 1
4 10
$EndElements
$NodeData
1
"u"
1
0.0
3
0
1
0
$EndNodeData
)";
  ScratchDir dir;
  spit(dir.file("a.msh"), text);
  const ReadResult r = read_hex_mesh(dir.file("a.msh"));
  ASSERT_EQ(r.mesh.num_hexes(), 2);
  EXPECT_EQ(r.mesh.hex_vertex(HexId(1), 7), VertexId(11));
  ASSERT_EQ(r.sets.element_blocks.size(), 1u);
  EXPECT_EQ(r.sets.element_blocks[0].name, "steel");
  EXPECT_EQ(r.sets.element_blocks[0].hexes, (std::vector<int64_t>{0, 1}));
  ASSERT_EQ(r.sets.side_sets.size(), 1u);
  EXPECT_EQ(r.sets.side_sets[0].id, 7);
  EXPECT_EQ(r.sets.side_sets[0].name, "lid");
  ASSERT_EQ(r.sets.side_sets[0].sides.size(), 1u);
  EXPECT_EQ(r.sets.side_sets[0].sides[0], (HexFace{1, 5}));  // top face of the upper hex
  ASSERT_EQ(r.sets.node_sets.size(), 1u);
  EXPECT_EQ(r.sets.node_sets[0].name, "origin");
  EXPECT_EQ(r.sets.node_sets[0].vertices, std::vector<int64_t>{0});
  EXPECT_TRUE(io_test::has_note(r, "skipped section $NodeData"));
}

ErrorCode code_reading(const std::string& path, std::string* message) {
  try {
    read_hex_mesh(path);
  } catch (const Error& e) {
    *message = e.what();
    return e.code();
  }
  return ErrorCode::Internal;
}

TEST(GmshIo, TruncatedAndLyingFilesAreFormatErrorsWithLines) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 1, 1);
  WriteOptions o;
  o.sets.side_sets = {{1, "", {{0, 0}}}};
  for (const int version : {2, 4}) {
    o.gmsh_version = version;
    write_hex_mesh(dir.file("good.msh"), mesh, o);
    const std::string good = io_test::slurp(dir.file("good.msh"));
    // Every truncation is refused (or reads a consistent prefix) and never crashes.
    for (size_t cut = 0; cut + 1 < good.size(); cut += 7) {
      spit(dir.file("cut.msh"), good.substr(0, cut));
      std::string message;
      const ErrorCode c = code_reading(dir.file("cut.msh"), &message);
      EXPECT_EQ(c, ErrorCode::Format) << "cut at " << cut << ": " << message;
    }
  }
  const std::string lying = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n99999999999\n1 0 0 0\n$EndNodes\n";
  spit(dir.file("lie.msh"), lying);
  std::string message;
  EXPECT_EQ(code_reading(dir.file("lie.msh"), &message), ErrorCode::Format);
  EXPECT_NE(message.find("lie.msh:5:"), std::string::npos) << message;
  const std::string missing_node =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 5 2 0 1 1 1 1 1 1 1 1 9\n$EndElements\n";
  spit(dir.file("node.msh"), missing_node);
  EXPECT_EQ(code_reading(dir.file("node.msh"), &message), ErrorCode::Format);
  EXPECT_NE(message.find("node.msh:10:"), std::string::npos) << message;
  EXPECT_NE(message.find("node 9"), std::string::npos) << message;
  spit(dir.file("bin.msh"), "$MeshFormat\n2.2 1 8\n");
  EXPECT_EQ(code_reading(dir.file("bin.msh"), &message), ErrorCode::Unsupported);
}

}  // namespace
}  // namespace hxs
