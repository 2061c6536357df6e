// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/mesh_sets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "fixtures/mesh_fixtures.hpp"

namespace hxs {
namespace {

TEST(MeshSets, BoundaryFacesOfAGridAreItsOuterFaces) {
  // A 3x2x2 grid of unit cubes: the boundary is 2(3*2 + 3*2 + 2*2) = 32 quads, and the local
  // face of each says which side of the box it lies on (face f: axis f/2, side f%2).
  const HexMesh mesh = fixtures::grid(3, 2, 2);
  const std::vector<HexFace> faces = boundary_faces(mesh);
  ASSERT_EQ(faces.size(), 32u);
  const double box[3] = {3, 2, 2};
  std::set<std::pair<int64_t, int>> seen;
  for (const HexFace& f : faces) {
    EXPECT_TRUE(seen.insert({f.hex, f.face}).second);
    const int axis = f.face / 2;
    const double want = (f.face % 2) ? box[axis] : 0.0;
    for (const int64_t v : hex_face_vertices(mesh, f)) EXPECT_EQ(mesh.point(VertexId(v))[static_cast<size_t>(axis)], want);
  }
}

TEST(MeshSets, FindHexFacePrefersTheHexTheQuadFacesOutOf) {
  const HexMesh mesh = fixtures::grid(2, 1, 1);  // hexes 0 and 1 share the face x = 1
  const HexFace right_of_0{0, 1};
  const std::array<int64_t, 4> q = hex_face_vertices(mesh, right_of_0);
  EXPECT_EQ(find_hex_face(mesh, q), std::optional<HexFace>(right_of_0));
  const std::array<int64_t, 4> reversed = {q[0], q[3], q[2], q[1]};
  EXPECT_EQ(find_hex_face(mesh, reversed), std::optional<HexFace>(HexFace{1, 0}));
  EXPECT_FALSE(find_hex_face(mesh, {0, 1, 2, 99}).has_value());
  EXPECT_FALSE(find_hex_face(mesh, {0, 1, 4, 5}).has_value());  // not a face
}

TEST(MeshSets, ValidationNamesTheProblem) {
  const HexMesh mesh = fixtures::grid(2, 1, 1);
  auto code = [&](const MeshSets& s) {
    try {
      validate_mesh_sets(mesh, s);
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::Internal;
  };
  MeshSets ok;
  ok.element_blocks = {{1, "a", {0}}, {2, "b", {1}}};
  ok.node_sets = {{1, "n", {0, 3}}};
  ok.side_sets = {{7, "s", {{0, 0}, {1, 1}}}};
  EXPECT_NO_THROW(validate_mesh_sets(mesh, ok));
  MeshSets s = ok;
  s.element_blocks[1].hexes = {0};
  EXPECT_EQ(code(s), ErrorCode::InvalidArgument);  // hex in two blocks
  s = ok;
  s.side_sets[0].sides.push_back({0, 6});
  EXPECT_EQ(code(s), ErrorCode::InvalidArgument);
  s = ok;
  s.node_sets[0].vertices.push_back(12);
  EXPECT_EQ(code(s), ErrorCode::InvalidArgument);
  s = ok;
  s.node_sets.push_back({1, "dup", {1}});
  EXPECT_EQ(code(s), ErrorCode::InvalidArgument);
  s = ok;
  s.element_blocks[0].id = 0;
  EXPECT_EQ(code(s), ErrorCode::InvalidArgument);
}

TEST(MeshSets, BlocksFromLabels) {
  const HexMesh mesh = fixtures::grid(3, 1, 1);
  const std::vector<ElementBlock> b = blocks_from_labels(mesh, {2, 0, 2}, 1, "component_");
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].id, 1);
  EXPECT_EQ(b[0].name, "component_0");
  EXPECT_EQ(b[0].hexes, std::vector<int64_t>{1});
  EXPECT_EQ(b[1].id, 3);
  EXPECT_EQ(b[1].hexes, (std::vector<int64_t>{0, 2}));
  EXPECT_THROW(blocks_from_labels(mesh, {0, 0}, 1, ""), Error);
  EXPECT_THROW(blocks_from_labels(mesh, {-1, 0, 0}, 1, ""), Error);
}

}  // namespace
}  // namespace hxs
