// SPDX-License-Identifier: BSD-3-Clause
// The topology is built in parallel; its ids must not depend on the number of threads, and
// must follow the documented numbering (edges and quads by their smallest vertex, then by
// first use in hex order), also when the vertex numbering is random and pieces of vertices
// own each other's neighbours. The meshes have more than 50,000 hexes: smaller ones are built
// on one thread whatever is asked.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"

namespace hxs {
namespace {

// The same mesh with its vertices renumbered at random.
HexMesh shuffled(const HexMesh& mesh, unsigned seed) {
  const int64_t nv = mesh.num_vertices();
  std::vector<int64_t> new_id(static_cast<size_t>(nv));
  std::iota(new_id.begin(), new_id.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(new_id.begin(), new_id.end(), rng);
  std::vector<double> xyz(mesh.coordinates().size());
  for (int64_t v = 0; v < nv; ++v)
    for (int a = 0; a < 3; ++a) xyz[3 * new_id[v] + a] = mesh.coordinates()[3 * v + a];
  std::vector<int64_t> hexes(mesh.hexes());
  for (int64_t& v : hexes) v = new_id[v];
  return HexMesh(std::move(xyz), std::move(hexes));
}

// Every array of the topology, flattened, through the public accessors.
std::vector<int64_t> flatten(const HexTopology& t) {
  std::vector<int64_t> out = {t.num_vertices(), t.num_edges(), t.num_quads(), t.num_hexes()};
  for (int64_t h = 0; h < t.num_hexes(); ++h) {
    for (int k = 0; k < 12; ++k) out.push_back(t.hex_edge(HexId(h), k).value());
    for (int k = 0; k < 6; ++k) out.push_back(t.hex_quad(HexId(h), k).value());
  }
  for (int64_t e = 0; e < t.num_edges(); ++e) {
    const EdgeId id(e);
    for (VertexId v : t.edge_vertices(id)) out.push_back(v.value());
    out.push_back(t.edge_valence(id));
    out.push_back(t.is_boundary_edge(id) * 2 + t.is_manifold_edge(id));
    out.push_back(-1);
    for (QuadId q : t.edge_quads(id)) out.push_back(q.value());
  }
  for (int64_t q = 0; q < t.num_quads(); ++q)
    for (int side = 0; side < 2; ++side) {
      out.push_back(t.quad_hex(QuadId(q), side).value());
      out.push_back(t.quad_local_face(QuadId(q), side));
    }
  for (int64_t v = 0; v < t.num_vertices(); ++v) {
    out.push_back(-2);
    for (HexId h : t.vertex_hexes(VertexId(v))) out.push_back(h.value());
    out.push_back(t.is_boundary_vertex(VertexId(v)));
  }
  for (QuadId q : t.boundary_quads()) out.push_back(q.value());
  for (EdgeId e : t.boundary_edges()) out.push_back(e.value());
  for (VertexId v : t.boundary_vertices()) out.push_back(v.value());
  for (QuadId q : t.non_manifold_quads()) out.push_back(q.value());
  for (EdgeId e : t.non_manifold_edges()) out.push_back(e.value());
  return out;
}

// Edges and quads are numbered by their smallest vertex: those ids never decrease with it.
void expect_numbered_by_smallest_vertex(const HexTopology& t) {
  int64_t previous = -1;
  for (int64_t e = 0; e < t.num_edges(); ++e) {
    const auto ends = t.edge_vertices(EdgeId(e));
    ASSERT_LT(ends[0].value(), ends[1].value());
    ASSERT_GE(ends[0].value(), previous) << "edge " << e;
    previous = ends[0].value();
  }
  previous = -1;
  for (int64_t q = 0; q < t.num_quads(); ++q) {
    int64_t smallest = INT64_MAX;
    for (VertexId v : t.quad_vertices(QuadId(q))) smallest = std::min(smallest, v.value());
    ASSERT_GE(smallest, previous) << "quad " << q;
    previous = smallest;
  }
}

void expect_same_for_1_2_4_threads(const HexMesh& mesh) {
  const std::vector<int64_t> one = flatten(HexTopology(mesh, 1));
  for (int threads : {2, 4}) {
    const HexTopology t(mesh, threads);
    EXPECT_TRUE(flatten(t) == one) << threads << " threads";
  }
  expect_numbered_by_smallest_vertex(HexTopology(mesh, 3));
}

TEST(HexTopologyThreads, GridIsTheSameForAnyThreadCount) {
  expect_same_for_1_2_4_threads(fixtures::grid(40, 40, 35, 0.1));
}

TEST(HexTopologyThreads, RandomVertexNumberingIsTheSameForAnyThreadCount) {
  expect_same_for_1_2_4_threads(shuffled(fixtures::grid(38, 38, 36), 5));
}

TEST(HexTopologyThreads, RealMeshIsTheSameForAnyThreadCount) {
  const std::string file = std::string(HXS_SHARED_DATA_DIR) + "/hex/huang2014_l1polycube/rod.vtk";
  if (FILE* f = std::fopen(file.c_str(), "rb")) std::fclose(f);
  else GTEST_SKIP() << file << " not available";
  const HexMesh mesh = fixtures::refine(read_hex_mesh(file).mesh);  // 88,736 hexes
  expect_same_for_1_2_4_threads(mesh);
  expect_same_for_1_2_4_threads(shuffled(mesh, 11));
}

// Quads in three hexes (some hexes repeated) and fans that are not discs (some hexes twisted):
// the non-manifold paths of the build (extra quads, fans left ascending) on several threads.
TEST(HexTopologyThreads, NonManifoldInputIsTheSameForAnyThreadCount) {
  const HexMesh grid = shuffled(fixtures::grid(40, 40, 33), 7);
  std::vector<int64_t> hexes = grid.hexes();
  const int64_t n = grid.num_hexes();
  for (int64_t h = 0; h < n; h += 11) hexes.insert(hexes.end(), grid.hexes().begin() + 8 * h, grid.hexes().begin() + 8 * h + 8);
  for (int64_t h = 0; h < n; h += 13) std::swap(hexes[8 * h + 1], hexes[8 * h + 2]);
  const HexMesh mesh(grid.coordinates(), std::move(hexes));
  const HexTopology t(mesh, 1);
  EXPECT_FALSE(t.non_manifold_quads().empty());
  EXPECT_FALSE(t.non_manifold_edges().empty());
  expect_same_for_1_2_4_threads(mesh);
}

}  // namespace
}  // namespace hxs
