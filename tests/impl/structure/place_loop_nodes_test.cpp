// SPDX-License-Identifier: BSD-3-Clause
#include "structure/place_loop_nodes.hpp"

#include <gtest/gtest.h>

#include <set>

#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_singularity_graph.hpp"

namespace hxs {
namespace {

// Angles (vertex ids grow with the angle in the swept fixtures) of the placed nodes.
std::set<int64_t> node_angles(const HexMesh& mesh, int m) {
  const HexTopology& t = mesh.topology();
  const VertexEdges ve(t);
  const SingularityGraph g = extract_singularity_graph(t, ve);
  std::set<int64_t> angles;
  for (VertexId v : place_loop_nodes(mesh, t, ve, g)) angles.insert(v.value() / (mesh.num_vertices() / m));
  return angles;
}

TEST(PlaceLoopNodes, NoLoopsNoNodes) {
  const HexMesh mesh = fixtures::pillowed_grid(1);
  const HexTopology& t = mesh.topology();
  const VertexEdges ve(t);
  EXPECT_TRUE(place_loop_nodes(mesh, t, ve, extract_singularity_graph(t, ve)).empty());
}

TEST(PlaceLoopNodes, ThirdsOfTheFirstLoopThenAlongStraightLines) {
  // The first loop gets nodes at chain positions 0, k/3, 2k/3 (angles 0, 8, 4 when walked
  // 0, 11, 10, ...); the other loops get theirs where straight lines from them reach those.
  const HexMesh mesh = fixtures::square_torus(2, 12, false);
  const HexTopology& t = mesh.topology();
  const VertexEdges ve(t);
  const auto nodes = place_loop_nodes(mesh, t, ve, extract_singularity_graph(t, ve));
  EXPECT_EQ(nodes.size(), 12u);
  EXPECT_EQ(node_angles(mesh, 12), (std::set<int64_t>{0, 4, 8}));
}

TEST(PlaceLoopNodes, OneLongLoopThroughFourCorners) {
  // One loop of length 48 needs only its 3 nodes, at positions 0, 16, 32: angles 0, 8 and 4
  // (walked backwards), on three different corners. (Tracing later adds nodes on the other
  // corners, where the cross-section lines from these meet the loop.)
  const HexMesh mesh = fixtures::square_torus(2, 12, true);
  const HexTopology& t = mesh.topology();
  const VertexEdges ve(t);
  const auto nodes = place_loop_nodes(mesh, t, ve, extract_singularity_graph(t, ve));
  EXPECT_EQ(nodes.size(), 3u);
  EXPECT_EQ(node_angles(mesh, 12), (std::set<int64_t>{0, 4, 8}));
}

TEST(PlaceLoopNodes, InteriorLoopGetsItsOwnThirds) {
  // The star's centre loop sees no node along straight lines (they end on the boundary), so it
  // gets thirds of its own, at the same angles as the corner loops.
  const HexMesh mesh = fixtures::star_torus(1, 9);
  const HexTopology& t = mesh.topology();
  const VertexEdges ve(t);
  const auto nodes = place_loop_nodes(mesh, t, ve, extract_singularity_graph(t, ve));
  EXPECT_EQ(nodes.size(), 12u);
  EXPECT_EQ(node_angles(mesh, 9), (std::set<int64_t>{0, 3, 6}));
}

}  // namespace
}  // namespace hxs
