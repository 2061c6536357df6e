// SPDX-License-Identifier: BSD-3-Clause
#include "core/hex_topology.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/hex_mesh.hpp"
#include "core/hex_reference.hpp"
#include "fixtures/mesh_fixtures.hpp"

namespace hxs {
namespace {

// Closed-form counts of an nx × ny × nz grid.
struct GridCounts {
  int64_t v, e, q, h, bq, be, bv;
};
GridCounts grid_counts(int64_t a, int64_t b, int64_t c) {
  GridCounts g;
  g.v = (a + 1) * (b + 1) * (c + 1);
  g.e = a * (b + 1) * (c + 1) + (a + 1) * b * (c + 1) + (a + 1) * (b + 1) * c;
  g.q = (a + 1) * b * c + a * (b + 1) * c + a * b * (c + 1);
  g.h = a * b * c;
  g.bq = 2 * (a * b + b * c + a * c);
  g.bv = g.v - (a - 1) * (b - 1) * (c - 1);
  g.be = g.bq * 2;  // each boundary quad has 4 edges, each boundary edge 2 boundary quads
  return g;
}

TEST(HexTopology, GridCountsMatchClosedForm) {
  for (auto dims : {std::array<int64_t, 3>{1, 1, 1}, {2, 3, 4}, {5, 1, 2}, {6, 6, 6}}) {
    const HexMesh mesh = fixtures::grid(dims[0], dims[1], dims[2]);
    const HexTopology& t = mesh.topology();
    const GridCounts g = grid_counts(dims[0], dims[1], dims[2]);
    EXPECT_EQ(t.num_vertices(), g.v);
    EXPECT_EQ(t.num_edges(), g.e);
    EXPECT_EQ(t.num_quads(), g.q);
    EXPECT_EQ(t.num_hexes(), g.h);
    EXPECT_EQ(static_cast<int64_t>(t.boundary_quads().size()), g.bq);
    EXPECT_EQ(static_cast<int64_t>(t.boundary_edges().size()), g.be);
    EXPECT_EQ(static_cast<int64_t>(t.boundary_vertices().size()), g.bv);
    EXPECT_TRUE(t.non_manifold_edges().empty());
    EXPECT_TRUE(t.non_manifold_quads().empty());
  }
}

TEST(HexTopology, HexEdgesAndQuadsAreConsistent) {
  const HexMesh mesh = fixtures::grid(3, 2, 2);
  const HexTopology& t = mesh.topology();
  for (int64_t h = 0; h < t.num_hexes(); ++h) {
    for (int e = 0; e < 12; ++e) {
      const auto ends = t.edge_vertices(t.hex_edge(HexId(h), e));
      std::set<VertexId> got(ends.begin(), ends.end());
      std::set<VertexId> want = {mesh.hex_vertex(HexId(h), hex_ref::kEdgeCorners[e][0]),
                                 mesh.hex_vertex(HexId(h), hex_ref::kEdgeCorners[e][1])};
      EXPECT_EQ(got, want);
      EXPECT_LT(ends[0], ends[1]);
    }
    for (int f = 0; f < 6; ++f) {
      const QuadId q = t.hex_quad(HexId(h), f);
      EXPECT_EQ(t.local_face_of(HexId(h), q), f);
      const auto qv = t.quad_vertices(q);
      std::set<VertexId> got(qv.begin(), qv.end());
      std::set<VertexId> want;
      for (int c : hex_ref::kFaceCorners[f]) want.insert(mesh.hex_vertex(HexId(h), c));
      EXPECT_EQ(got, want);
      for (int k = 0; k < 4; ++k) {
        const auto ends = t.edge_vertices(t.quad_edge(q, k));
        const std::set<VertexId> edge(ends.begin(), ends.end());
        EXPECT_EQ(edge, (std::set<VertexId>{qv[k], qv[(k + 1) % 4]}));
      }
    }
  }
}

TEST(HexTopology, InteriorEdgeFanIsAnOrderedCycle) {
  const HexMesh mesh = fixtures::grid(2, 2, 2);
  const HexTopology& t = mesh.topology();
  int interior = 0;
  for (int64_t e = 0; e < t.num_edges(); ++e) {
    const EdgeId edge(e);
    const auto fan = t.edge_quads(edge);
    if (t.is_boundary_edge(edge)) {
      EXPECT_EQ(static_cast<int64_t>(fan.size()), t.edge_valence(edge) + 1);
      EXPECT_TRUE(t.is_boundary_quad(fan[0]));
      EXPECT_TRUE(t.is_boundary_quad(fan[fan.size() - 1]));
    } else {
      ++interior;
      EXPECT_EQ(t.edge_valence(edge), 4);
      EXPECT_EQ(fan.size(), 4u);
    }
    // Consecutive fan quads share the fan hex, which contains the edge.
    for (int64_t i = 0; i < t.edge_valence(edge); ++i) {
      const HexId h = t.edge_fan_hex(edge, i);
      ASSERT_TRUE(h.valid());
      EXPECT_GE(t.local_edge_of(h, edge), 0);
      EXPECT_GE(t.local_face_of(h, fan[i]), 0);
      EXPECT_GE(t.local_face_of(h, fan[(i + 1) % fan.size()]), 0);
    }
  }
  EXPECT_EQ(interior, 6);  // the 6 half-edges around the centre vertex
}

TEST(HexTopology, ValencesOnAGrid) {
  const HexMesh mesh = fixtures::grid(2, 2, 2);
  const HexTopology& t = mesh.topology();
  std::map<int64_t, int> histogram;
  for (int64_t e = 0; e < t.num_edges(); ++e) ++histogram[t.edge_valence(EdgeId(e))];
  // 24 cube-edge segments (valence 1), 24 face-interior edges on the boundary (2), 6 inner (4).
  EXPECT_EQ(histogram[1], 24);
  EXPECT_EQ(histogram[2], 24);
  EXPECT_EQ(histogram[4], 6);
  EXPECT_EQ(t.vertex_valence(VertexId(13)), 8);  // the centre
  EXPECT_FALSE(t.is_boundary_vertex(VertexId(13)));
  EXPECT_EQ(t.vertex_valence(VertexId(0)), 1);
}

TEST(HexTopology, HexNeighborsAcrossFaces) {
  const HexMesh mesh = fixtures::grid(3, 1, 1);
  const HexTopology& t = mesh.topology();
  EXPECT_EQ(t.hex_neighbor(HexId(0), 1), HexId(1));  // face 1 is u = 1
  EXPECT_EQ(t.hex_neighbor(HexId(1), 0), HexId(0));
  EXPECT_FALSE(t.hex_neighbor(HexId(0), 0).valid());
  EXPECT_EQ(t.hex_neighbor(HexId(2), 1), HexId::invalid());
}

TEST(HexTopology, IdsAreDeterministic) {
  const HexMesh a = fixtures::grid(4, 3, 2);
  const HexMesh b = fixtures::grid(4, 3, 2);
  const HexTopology& ta = a.topology();
  const HexTopology& tb = b.topology();
  ASSERT_EQ(ta.num_edges(), tb.num_edges());
  for (int64_t e = 0; e < ta.num_edges(); ++e) EXPECT_EQ(ta.edge_vertices(EdgeId(e)), tb.edge_vertices(EdgeId(e)));
  for (int64_t h = 0; h < ta.num_hexes(); ++h)
    for (int f = 0; f < 6; ++f) EXPECT_EQ(ta.hex_quad(HexId(h), f), tb.hex_quad(HexId(h), f));
}

TEST(HexTopology, RepeatedVertexIsRefusedWithItsHex) {
  std::vector<double> xyz(24, 0.0);
  for (int i = 0; i < 24; ++i) xyz[i] = i;
  const HexMesh mesh(xyz, {0, 1, 2, 3, 4, 5, 6, 6});
  try {
    mesh.topology();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("hex 0"), std::string::npos);
  }
}

TEST(HexTopology, ThreeHexesOnOneQuadAreNonManifold) {
  // Two cubes stacked on z, and a third glued to the same top face of the first.
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             0, 0, 2, 1, 0, 2, 1, 1, 2, 0, 1, 2, 0, 0, 3, 1, 0, 3, 1, 1, 3, 0, 1, 3};
  const HexMesh mesh(xyz, {0, 1, 2, 3, 4, 5, 6, 7, 4, 5, 6, 7, 8, 9, 10, 11, 4, 5, 6, 7, 12, 13, 14, 15});
  const HexTopology& t = mesh.topology();
  EXPECT_EQ(t.non_manifold_quads().size(), 1u);
  EXPECT_FALSE(t.non_manifold_edges().empty());
}

TEST(HexTopology, TwoCubesSharingOnlyAnEdgeMakeItNonManifold) {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 1, 0, 2, 2, 0, 1, 2, 0, 2, 1, 1, 2, 2, 1, 1, 2, 1};
  // Second cube [1,2]x[1,2]x[0,1] shares the edge (2,6) = x=1,y=1 with the first.
  const HexMesh mesh(xyz, {0, 1, 2, 3, 4, 5, 6, 7, 2, 8, 9, 10, 6, 11, 12, 13});
  const HexTopology& t = mesh.topology();
  ASSERT_EQ(t.non_manifold_edges().size(), 1u);
  const auto ends = t.edge_vertices(t.non_manifold_edges()[0]);
  EXPECT_EQ(ends[0], VertexId(2));
  EXPECT_EQ(ends[1], VertexId(6));
}

TEST(HexTopology, EmptyMesh) {
  const HexMesh mesh;
  const HexTopology& t = mesh.topology();
  EXPECT_EQ(t.num_edges(), 0);
  EXPECT_EQ(t.num_quads(), 0);
  EXPECT_TRUE(t.boundary_quads().empty());
}

TEST(HexTopology, MemoryIsCompact) {
  const HexMesh mesh = fixtures::grid(20, 20, 20);
  const double per_hex = static_cast<double>(mesh.topology().memory_bytes()) / static_cast<double>(mesh.num_hexes());
  EXPECT_LT(per_hex, 320.0);
}

TEST(HexMesh, RefusesBadInput) {
  auto code_of = [](auto&& make) {
    try {
      make();
    } catch (const Error& e) {
      return e.code();
    }
    return ErrorCode::Internal;
  };
  EXPECT_EQ(code_of([] { HexMesh({0, 0}, {}); }), ErrorCode::InvalidArgument);
  EXPECT_EQ(code_of([] { HexMesh(std::vector<double>(24, 0.0), {0, 1, 2}); }), ErrorCode::InvalidArgument);
  EXPECT_EQ(code_of([] { HexMesh(std::vector<double>(24, 0.0), {0, 1, 2, 3, 4, 5, 6, 8}); }), ErrorCode::OutOfRange);
  EXPECT_EQ(code_of([] { HexMesh(std::vector<double>(24, 0.0), {0, 1, 2, 3, 4, 5, 6, -1}); }), ErrorCode::OutOfRange);
  std::vector<double> nan(24, 0.0);
  nan[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(code_of([&] { HexMesh(nan, {0, 1, 2, 3, 4, 5, 6, 7}); }), ErrorCode::InvalidMesh);
  nan[5] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(code_of([&] { HexMesh(nan, {0, 1, 2, 3, 4, 5, 6, 7}); }), ErrorCode::InvalidMesh);
}

TEST(HexMesh, CopyAndMoveKeepTopologyUsable) {
  HexMesh a = fixtures::grid(2, 2, 2);
  const int64_t edges = a.topology().num_edges();
  HexMesh b = a;
  EXPECT_EQ(b.topology().num_edges(), edges);
  HexMesh c = std::move(a);
  EXPECT_EQ(c.topology().num_edges(), edges);
}

}  // namespace
}  // namespace hxs

namespace hxs {
namespace {

// Issue 14, defect 8: the topology of a hex repeating a vertex used to throw through
// std::call_once, which hangs the second caller under ThreadSanitizer. The failure is kept:
// every call, from any thread, gets the same error.
TEST(HexMesh, TopologyFailureIsKeptAndReportedToEveryCaller) {
  const HexMesh mesh({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1}, {0, 1, 2, 3, 4, 5, 2, 7});
  std::string first;
  try {
    mesh.topology();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    first = e.what();
  }
  ASSERT_NE(first.find("twice"), std::string::npos) << first;
  std::vector<std::thread> threads;
  std::vector<std::string> seen(8);
  for (size_t t = 0; t < seen.size(); ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 50; ++k) {
        try {
          mesh.topology();
        } catch (const Error& e) {
          if (e.code() == ErrorCode::InvalidMesh) seen[t] = e.what();
        }
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& s : seen) EXPECT_EQ(s, first);
}

}  // namespace
}  // namespace hxs
