// SPDX-License-Identifier: BSD-3-Clause
// Incremental structure: after every step of a sequence of local changes on real meshes, the
// re-extracted structure equals a full extraction in every array; and extraction gives the
// same arrays on 1, 2 and 4 threads.
#include "structure/reextract_structure.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "same_structure.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

bool have(const std::string& file) {
  FILE* f = std::fopen(file.c_str(), "rb");
  if (f) std::fclose(f);
  return f != nullptr;
}

std::string data(const char* relative) { return std::string(HXS_SHARED_DATA_DIR) + "/hex/" + relative; }

// The mesh without the hexes not kept, renumbered as change_after_removal() says.
HexMesh remove_hexes(const HexMesh& mesh, const MeshChange& change) {
  std::vector<int64_t> new_vertex(static_cast<size_t>(mesh.num_vertices()), -1);
  std::vector<double> xyz;
  for (size_t v = 0; v < change.old_vertex.size(); ++v) {
    new_vertex[static_cast<size_t>(change.old_vertex[v])] = static_cast<int64_t>(v);
    const auto p = mesh.point(VertexId(change.old_vertex[v]));
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  std::vector<int64_t> hexes;
  for (int64_t g : change.old_hex)
    for (int c = 0; c < 8; ++c) hexes.push_back(new_vertex[static_cast<size_t>(mesh.hex_vertex(HexId(g), c).value())]);
  return HexMesh(std::move(xyz), std::move(hexes));
}

// Removes boundary hexes one at a time (the highest-numbered one whose removal leaves a
// manifold mesh), re-extracting incrementally and comparing with a full extraction each time.
void run_removals(HexMesh mesh, int steps) {
  Structure structure = extract_structure(mesh);
  int64_t reused = 0;
  for (int step = 0; step < steps; ++step) {
    const HexTopology& t = mesh.topology();
    std::vector<int64_t> candidates;
    for (QuadId q : t.boundary_quads()) candidates.push_back(t.quad_hex(q, 0).value());
    std::sort(candidates.rbegin(), candidates.rend());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    bool removed = false;
    for (size_t k = 0; k < candidates.size() && k < 40 && !removed; ++k) {
      std::vector<uint8_t> kept(static_cast<size_t>(mesh.num_hexes()), 1);
      kept[static_cast<size_t>(candidates[k])] = 0;
      const MeshChange change = change_after_removal(mesh, kept);
      HexMesh next = remove_hexes(mesh, change);
      Structure full;
      try {
        full = extract_structure(next);
      } catch (const Error& e) {
        if (e.code() == ErrorCode::InvalidMesh) continue;  // not manifold without that hex
        throw;
      }
      ReextractStats stats;
      const Structure incremental = reextract_structure(next, mesh, structure, change, {}, &stats);
      SCOPED_TRACE("step " + std::to_string(step) + ", removed hex " + std::to_string(candidates[k]));
      EXPECT_EQ(stats.unchanged_hexes, next.num_hexes());
      testing::expect_same_structure(incremental, full);
      reused += stats.reused_components;
      mesh = std::move(next);
      structure = incremental;
      removed = true;
    }
    ASSERT_TRUE(removed) << "no removable boundary hex at step " << step;
  }
  EXPECT_GT(reused, 0) << "no component kept its block: the test exercised nothing incremental";
}

TEST(ReextractStructure, EqualsFullExtractionAfterEveryRemovalOnRealMeshes) {
  int ran = 0;
  for (const char* file : {"huang2014_l1polycube/rod.vtk", "pz_hexalab_copies/kitten.mesh",
                           "pz_hexalab_copies/bunny.vtk", "gao2017_octree/bone_input_tri_hexa.vtk"}) {
    if (!have(data(file))) continue;
    SCOPED_TRACE(file);
    ReadOptions options;
    options.accept_hex_as_cell_type_10 = true;
    run_removals(read_hex_mesh(data(file), options).mesh, 4);
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "shared data not available";
}

TEST(ReextractStructure, EqualsFullExtractionOnAConstructedMesh) { run_removals(fixtures::pillowed_grid(2), 3); }

TEST(ReextractStructure, ChangedCornersAreNotReused) {
  // A map that claims every hex unchanged while the mesh is different: checked, not trusted.
  const HexMesh a = fixtures::pillowed_grid(1);
  const Structure sa = extract_structure(a);
  const HexMesh b = fixtures::refine(a);
  MeshChange lie;
  for (int64_t h = 0; h < b.num_hexes(); ++h) lie.old_hex.push_back(h % a.num_hexes());
  for (int64_t v = 0; v < b.num_vertices(); ++v) lie.old_vertex.push_back(v % a.num_vertices());
  ReextractStats stats;
  testing::expect_same_structure(reextract_structure(b, a, sa, lie, {}, &stats), extract_structure(b));
  EXPECT_LT(stats.unchanged_hexes, b.num_hexes());
}

TEST(ReextractStructure, RefusesMismatchedInput) {
  const HexMesh a = fixtures::pillowed_grid(1);
  const Structure sa = extract_structure(a);
  MeshChange wrong;
  wrong.old_hex.assign(3, 0);
  EXPECT_THROW(reextract_structure(a, a, sa, wrong), Error);
  const MeshChange same = change_after_removal(a, std::vector<uint8_t>(static_cast<size_t>(a.num_hexes()), 1));
  const HexMesh other = fixtures::refine(a);
  EXPECT_THROW(reextract_structure(a, other, sa, same), Error);
}

TEST(ExtractStructureThreads, SameArraysOn1To4Threads) {
  // Above 50,000 hexes, where the parallel passes use threads.
  std::vector<HexMesh> meshes;
  meshes.push_back(fixtures::pillowed_grid(13));
  for (const char* file : {"huang2014_l1polycube/rod.vtk", "gao2019_octree/swivel2_7494.mesh"})
    if (have(data(file))) meshes.push_back(fixtures::refine(read_hex_mesh(data(file)).mesh));
  for (const HexMesh& mesh : meshes) {
    StructureOptions one;
    one.threads = 1;
    const Structure reference = extract_structure(HexMesh(mesh), one);
    for (int threads : {2, 4}) {
      StructureOptions options;
      options.threads = threads;
      SCOPED_TRACE(std::to_string(mesh.num_hexes()) + " hexes, " + std::to_string(threads) + " threads");
      testing::expect_same_structure(extract_structure(HexMesh(mesh), options), reference);
    }
  }
}

}  // namespace
}  // namespace hxs
