// SPDX-License-Identifier: BSD-3-Clause
#include "structure/extract_singularity_graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"

namespace hxs {
namespace {

// Consecutive chain vertices are joined by the chain's mesh edges, all irregular, all of the
// singular edge's valence and kind.
void expect_consistent_chains(const HexTopology& t, const SingularityGraph& g) {
  for (int64_t s = 0; s < g.num_edges(); ++s) {
    const SingularEdgeId id(s);
    const auto vs = g.edge_vertices(id);
    const auto es = g.edge_mesh_edges(id);
    ASSERT_EQ(vs.size(), es.size() + 1);
    if (g.edge(id).closed) EXPECT_EQ(vs[0], vs[vs.size() - 1]);
    for (size_t j = 0; j < es.size(); ++j) {
      const auto ends = t.edge_vertices(es[j]);
      EXPECT_TRUE((ends[0] == vs[j] && ends[1] == vs[j + 1]) || (ends[1] == vs[j] && ends[0] == vs[j + 1]));
      EXPECT_TRUE(is_irregular_edge(t, es[j]));
      EXPECT_EQ(t.edge_valence(es[j]), g.edge(id).valence);
      EXPECT_EQ(t.is_boundary_edge(es[j]), g.edge(id).boundary);
    }
    if (!g.edge(id).closed) {
      EXPECT_EQ(vs[0], g.node_vertex(SingularNodeId(g.edge(id).start_node)));
      EXPECT_EQ(vs[vs.size() - 1], g.node_vertex(SingularNodeId(g.edge(id).end_node)));
    }
  }
  // Every irregular mesh edge is in exactly one singular edge.
  std::vector<int> hits(static_cast<size_t>(t.num_edges()), 0);
  for (int32_t e : g.chain_edges) ++hits[e];
  for (int64_t e = 0; e < t.num_edges(); ++e) EXPECT_EQ(hits[e], is_irregular_edge(t, EdgeId(e)) ? 1 : 0);
}

TEST(SingularityGraph, BoxEdgesAndCorners) {
  const HexMesh mesh = fixtures::grid(2, 3, 4);
  const HexTopology& t = mesh.topology();
  const SingularityGraph g = extract_singularity_graph(t, VertexEdges(t));
  ASSERT_EQ(g.num_edges(), 12);
  EXPECT_EQ(g.num_nodes(), 8);
  std::map<size_t, int> lengths;
  for (int64_t s = 0; s < 12; ++s) {
    EXPECT_EQ(g.edge(SingularEdgeId(s)).valence, 1);
    EXPECT_TRUE(g.edge(SingularEdgeId(s)).boundary);
    EXPECT_FALSE(g.edge(SingularEdgeId(s)).closed);
    ++lengths[g.edge_mesh_edges(SingularEdgeId(s)).size()];
  }
  EXPECT_EQ(lengths, (std::map<size_t, int>{{2, 4}, {3, 4}, {4, 4}}));
  for (int64_t n = 0; n < 8; ++n) EXPECT_EQ(g.node_degree[n], 3);
  // The first chain starts at the smallest irregular edge (0,1) and is walked from vertex 0.
  const auto first = g.edge_vertices(SingularEdgeId(0));
  EXPECT_EQ(first[0].value(), 0);
  EXPECT_EQ(first[1].value(), 1);
  EXPECT_EQ(first[2].value(), 2);
  EXPECT_EQ(g.node_vertex(SingularNodeId(0)).value(), 0);
  expect_consistent_chains(t, g);
}

TEST(SingularityGraph, SplitsWhereValenceOrKindChanges) {
  // The prism's rims (valence-1 boundary) meet its valence-1 corner lines at the corners, and
  // the valence-5 centre line ends on the boundary: every chain stops there.
  const HexMesh mesh = fixtures::star_prism(5, 2, 3);
  const HexTopology& t = mesh.topology();
  const SingularityGraph g = extract_singularity_graph(t, VertexEdges(t));
  EXPECT_EQ(g.count(5, false), 1);
  EXPECT_EQ(g.count(1, true), 15);
  EXPECT_EQ(g.num_nodes(), 12);
  for (int64_t s = 0; s < g.num_edges(); ++s) {
    const auto& e = g.edge(SingularEdgeId(s));
    const size_t length = g.edge_mesh_edges(SingularEdgeId(s)).size();
    if (!e.boundary) EXPECT_EQ(length, 3u);                        // the centre line, 3 layers
    else EXPECT_TRUE(length == 3u || length == 4u) << length;       // corner lines; rims 2k
  }
  expect_consistent_chains(t, g);
}

TEST(SingularityGraph, ClosedLoopsStartAtTheirSmallestEdge) {
  const int m = 12;
  const HexMesh mesh = fixtures::square_torus(2, m, false);
  const HexTopology& t = mesh.topology();
  const SingularityGraph g = extract_singularity_graph(t, VertexEdges(t));
  ASSERT_EQ(g.num_edges(), 4);
  EXPECT_EQ(g.num_nodes(), 0);
  const int64_t per_angle = mesh.num_vertices() / m;  // vertex ids grow with the angle
  for (int64_t s = 0; s < 4; ++s) {
    const auto& e = g.edge(SingularEdgeId(s));
    EXPECT_TRUE(e.closed);
    EXPECT_EQ(e.start_node, -1);
    const auto vs = g.edge_vertices(SingularEdgeId(s));
    ASSERT_EQ(vs.size(), static_cast<size_t>(m + 1));
    // From the smaller end of the smallest edge (angle 0), away from its larger end (angle 1).
    EXPECT_LT(vs[0].value(), per_angle);
    EXPECT_EQ(vs[1].value() / per_angle, m - 1);
    EXPECT_EQ(vs[m - 1].value() / per_angle, 1);
  }
  expect_consistent_chains(t, g);
}

TEST(SingularityGraph, TwistedTorusLoopVisitsAllFourCorners) {
  const HexMesh mesh = fixtures::square_torus(3, 6, true);
  const HexTopology& t = mesh.topology();
  const SingularityGraph g = extract_singularity_graph(t, VertexEdges(t));
  ASSERT_EQ(g.num_edges(), 1);
  EXPECT_EQ(g.edge_mesh_edges(SingularEdgeId(0)).size(), 24u);
  expect_consistent_chains(t, g);
}

TEST(SingularityGraph, PillowValences) {
  const HexMesh mesh = fixtures::pillowed_grid(2);
  const HexTopology& t = mesh.topology();
  const SingularityGraph g = extract_singularity_graph(t, VertexEdges(t));
  EXPECT_EQ(g.count(5, false), 12);
  EXPECT_EQ(g.count(3, false), 20);
  EXPECT_EQ(g.count(1, true), 12);
  EXPECT_EQ(g.num_nodes(), 24);
  expect_consistent_chains(t, g);
}

}  // namespace
}  // namespace hxs
