// SPDX-License-Identifier: BSD-3-Clause
#include "core/validate_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/vertex_edges.hpp"
#include "fixtures/bad_mesh_fixtures.hpp"
#include "fixtures/mesh_fixtures.hpp"

namespace hxs {
namespace {

TEST(ValidateMesh, GridIsValidWithClosedFormEulerAndGenus) {
  const ValidationReport r = validate_mesh(fixtures::grid(3, 4, 5, 0.2));
  EXPECT_TRUE(r.valid());
  EXPECT_TRUE(r.topology_checked);
  EXPECT_EQ(r.euler_volume, 1);    // a ball
  EXPECT_EQ(r.euler_boundary, 2);  // a sphere
  EXPECT_EQ(r.boundary_components, 1);
  EXPECT_EQ(r.genus, 0);
  EXPECT_TRUE(r.inverted_hexes.empty());
  EXPECT_TRUE(r.degenerate_hexes.empty());
}

// A 4 × 4 × 1 ring of hexes around a 2 × 2 hole: a solid torus (genus 1).
HexMesh ring() {
  const HexMesh g = fixtures::grid(4, 4, 1);
  std::vector<int64_t> hexes;
  for (int64_t h = 0; h < g.num_hexes(); ++h) {
    const int64_t i = h % 4, j = (h / 4) % 4;
    if (i >= 1 && i <= 2 && j >= 1 && j <= 2) continue;
    hexes.insert(hexes.end(), g.hexes().begin() + 8 * h, g.hexes().begin() + 8 * h + 8);
  }
  return HexMesh(g.coordinates(), hexes);
}

TEST(ValidateMesh, RingHasGenusOne) {
  const ValidationReport r = validate_mesh(ring());
  EXPECT_TRUE(r.valid());  // unreferenced vertices are reported, not invalid
  EXPECT_EQ(r.euler_boundary, 0);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.euler_volume, 0);  // a solid torus; unreferenced vertices do not count
  EXPECT_EQ(r.unreferenced_vertices.size(), 2u);  // the hole's axis
}

TEST(ValidateMesh, InvertedAndDegenerateHexes) {
  const ValidationReport inv = validate_mesh(fixtures::inverted_cube());
  EXPECT_FALSE(inv.valid());
  ASSERT_EQ(inv.inverted_hexes.size(), 1u);
  EXPECT_TRUE(inv.degenerate_hexes.empty());
  EXPECT_EQ(inv.inconsistent_quads.size(), 0u);

  const ValidationReport col = validate_mesh(fixtures::collapsed_cube());
  EXPECT_FALSE(col.valid());
  EXPECT_EQ(col.degenerate_hexes.size(), 1u);

  // A mild twist keeps every corner Jacobian positive.
  EXPECT_TRUE(validate_mesh(fixtures::twisted_cube(0.3)).valid());
}

TEST(ValidateMesh, RepeatedVertexSkipsTopology) {
  std::vector<double> xyz(24);
  for (int i = 0; i < 24; ++i) xyz[i] = i % 7;
  const ValidationReport r = validate_mesh(HexMesh(xyz, {0, 1, 2, 3, 4, 5, 6, 0}));
  EXPECT_FALSE(r.topology_checked);
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(r.degenerate_hexes.size(), 1u);
}

TEST(ValidateMesh, DuplicatesAndUnreferenced) {
  HexMesh g = fixtures::grid(2, 1, 1);
  std::vector<double> xyz = g.coordinates();
  xyz.insert(xyz.end(), {0.0, 0.0, 0.0});  // duplicate of vertex 0, unreferenced
  xyz.insert(xyz.end(), {9.0, 9.0, 9.0});  // unreferenced
  std::vector<int64_t> hexes = g.hexes();
  hexes.insert(hexes.end(), g.hexes().begin(), g.hexes().begin() + 8);  // duplicate hex 0
  const ValidationReport r = validate_mesh(HexMesh(xyz, hexes));
  ASSERT_EQ(r.duplicate_vertices.size(), 1u);
  EXPECT_EQ(r.duplicate_vertices[0], VertexId(12));
  EXPECT_EQ(r.unreferenced_vertices, (std::vector<VertexId>{VertexId(12), VertexId(13)}));
  ASSERT_EQ(r.duplicate_hexes.size(), 1u);
  EXPECT_EQ(r.duplicate_hexes[0], HexId(2));
  EXPECT_FALSE(r.valid());
}

TEST(ValidateMesh, InconsistentOrientationIsFound) {
  // Hex 1 listed with its corners mirrored (u reversed) so it is inverted and its shared
  // face is wound the same way as hex 0's.
  HexMesh g = fixtures::grid(2, 1, 1);
  std::vector<int64_t> hexes = g.hexes();
  std::swap(hexes[8 + 0], hexes[8 + 1]);
  std::swap(hexes[8 + 3], hexes[8 + 2]);
  std::swap(hexes[8 + 4], hexes[8 + 5]);
  std::swap(hexes[8 + 7], hexes[8 + 6]);
  const ValidationReport r = validate_mesh(HexMesh(g.coordinates(), hexes));
  EXPECT_EQ(r.inconsistent_quads.size(), 1u);
  EXPECT_EQ(r.inverted_hexes.size(), 1u);
}

TEST(ValidateMesh, VertexOnlyContactIsNonManifold) {
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 1, 1, 2, 2, 1, 1, 2, 1, 1, 1, 2, 2, 1, 2, 2, 2, 2, 1, 2, 2};
  // Second cube [1,2]^2 x [1,2] touches the first only at vertex 6 = (1,1,1).
  const HexMesh mesh(xyz, {0, 1, 2, 3, 4, 5, 6, 7, 6, 8, 9, 10, 11, 12, 13, 14});
  const ValidationReport r = validate_mesh(mesh);
  ASSERT_EQ(r.non_manifold_vertices.size(), 1u);
  EXPECT_EQ(r.non_manifold_vertices[0], VertexId(6));
  EXPECT_EQ(r.boundary_components, 1);  // joined at the vertex
  EXPECT_FALSE(r.valid());
}

TEST(ValidateMesh, EmptyMeshIsValidAndEmpty) {
  const ValidationReport r = validate_mesh(HexMesh());
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(r.num_hexes, 0);
  EXPECT_EQ(r.genus, 0);
}

}  // namespace
}  // namespace hxs

// ---- scale-free degeneracy (issue 14, defect 3) and the one "valid for structure" (defect 4)

namespace hxs {
namespace {

HexMesh mesh_of(const fixtures::BadMesh& m) { return HexMesh(m.xyz, m.hexes); }

TEST(ValidateMesh, DegeneracyDoesNotDependOnScale) {
  for (const char* name : {"huge_power_of_two", "huge_1e300", "tiny_1e-160"}) {
    const ValidationReport r = validate_mesh(mesh_of(fixtures::bad_mesh(name)));
    EXPECT_TRUE(r.degenerate_hexes.empty()) << name << ": " << r.degenerate_hexes.size() << " degenerate";
    EXPECT_TRUE(r.inverted_hexes.empty()) << name;
    EXPECT_TRUE(r.valid()) << name;
  }
  // Near the ends of the double range, still exact: a cube spanning -DBL_MAX/2 .. DBL_MAX/2.
  const double big = 0.5 * std::numeric_limits<double>::max();
  std::vector<double> xyz;
  for (int c = 0; c < 8; ++c) {
    const int x = c == 1 || c == 2 || c == 5 || c == 6, y = c == 2 || c == 3 || c == 6 || c == 7, z = c >= 4;
    xyz.insert(xyz.end(), {x ? big : -big, y ? big : -big, z ? big : -big});
  }
  EXPECT_TRUE(validate_mesh(HexMesh(xyz, {0, 1, 2, 3, 4, 5, 6, 7})).valid());
  // Denormal coordinates (1e-310) are exact multiples of the smallest step: still a cube.
  for (double& v : xyz) v = v > 0 ? 1e-310 : 0.0;
  EXPECT_TRUE(validate_mesh(HexMesh(xyz, {0, 1, 2, 3, 4, 5, 6, 7})).valid());
}

TEST(ValidateMesh, DegenerateAndInvertedFixturesAreStillFound) {
  EXPECT_FALSE(validate_mesh(mesh_of(fixtures::bad_mesh("collapsed_hex"))).degenerate_hexes.empty());
  EXPECT_FALSE(validate_mesh(mesh_of(fixtures::bad_mesh("zero_volume_hex"))).degenerate_hexes.empty());
  EXPECT_FALSE(validate_mesh(mesh_of(fixtures::bad_mesh("inverted_hex"))).inverted_hexes.empty());
}

TEST(ValidateMesh, ValidForStructureIsTheOneDefinitionOfEveryBadMesh) {
  for (const fixtures::BadMesh& m : fixtures::bad_meshes()) {
    const HexMesh mesh = mesh_of(m);
    const ValidationReport r = validate_mesh(mesh);
    EXPECT_EQ(r.valid_for_structure(), m.valid_for_structure) << m.name << ": " << structure_problem(mesh, r);
    const std::string problem = structure_problem(mesh, r);
    EXPECT_EQ(problem.empty(), m.valid_for_structure) << m.name;
    if (!m.valid_for_structure) EXPECT_NE(problem.find(m.problem), std::string::npos) << m.name << ": " << problem;
    if (!r.valid_for_structure()) EXPECT_FALSE(r.valid()) << m.name;
    // The cheaper structural validation decides the same.
    if (r.topology_checked) {
      const VertexEdges ve(mesh.topology());
      EXPECT_EQ(structure_problem(mesh, validate_for_structure(mesh, ve)), problem) << m.name;
      if (m.valid_for_structure) EXPECT_NO_THROW(require_valid_for_structure(mesh, ve)) << m.name;
      else EXPECT_THROW(require_valid_for_structure(mesh, ve), Error) << m.name;
    }
  }
}

TEST(ValidateMesh, TwoIdenticalHexesAreNotValidForStructure) {
  const HexMesh mesh = mesh_of(fixtures::bad_mesh("duplicate_hexes"));
  const ValidationReport r = validate_mesh(mesh);
  EXPECT_FALSE(r.valid());
  EXPECT_FALSE(r.valid_for_structure());
  EXPECT_EQ(r.duplicate_hexes, std::vector<HexId>{HexId(1)});
  EXPECT_EQ(structure_problem(mesh, r),
            "hex 1 has the same vertices as an earlier hex: the volume is covered twice (1 duplicate hexes)");
}

}  // namespace
}  // namespace hxs
