// SPDX-License-Identifier: BSD-3-Clause
// Known answers on constructed meshes (tests/fixtures/structure_fixtures.hpp derives them).
#include "structure/extract_structure.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure_invariants.hpp"

namespace hxs {
namespace {

struct Counts {
  int64_t nodes, edges, patches, components, sheets, chords;
};

void expect_counts(const Structure& s, const Counts& want) {
  EXPECT_EQ(s.base_complex.num_nodes(), want.nodes);
  EXPECT_EQ(s.base_complex.num_edges(), want.edges);
  EXPECT_EQ(s.base_complex.num_patches(), want.patches);
  EXPECT_EQ(s.base_complex.num_components(), want.components);
  EXPECT_EQ(static_cast<int64_t>(s.sheets.sheets.size()), want.sheets);
  EXPECT_EQ(static_cast<int64_t>(s.chords.chords.size()), want.chords);
  for (const std::string& p : s.base_complex.problems) ADD_FAILURE() << p;
}

int64_t euler(const BaseComplex& bc) {
  return bc.num_nodes() - bc.num_edges() + bc.num_patches() - bc.num_components();
}

TEST(ExtractStructure, StructuredGridIsOneCube) {
  const HexMesh mesh = fixtures::grid(3, 4, 5);
  const Structure s = extract_structure(mesh);
  // The box's 12 edges are valence-1 boundary singular edges meeting at its 8 corners.
  EXPECT_EQ(s.singularity.num_edges(), 12);
  EXPECT_EQ(s.singularity.num_nodes(), 8);
  EXPECT_EQ(s.singularity.count(1, true), 12);
  expect_counts(s, {8, 12, 6, 1, 3, 3});
  const BaseComplex& bc = s.base_complex;
  EXPECT_EQ(bc.component_dims[0], (std::array<int32_t, 3>{3, 4, 5}));
  // Block corner (u,v,w) is grid vertex (3u, 4v, 5w); hex (i,j,k) sits at block (i,j,k).
  for (int c = 0; c < 8; ++c) {
    const auto& uvw = hex_ref::kCornerUvw[c];
    const int64_t v = 3 * uvw[0] + 4 * (4 * uvw[1] + 5 * 5 * uvw[2]);
    EXPECT_EQ(bc.vertex(BaseNodeId(bc.component_corners[0][c])).value(), v) << "corner " << c;
  }
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    const auto ijk = bc.ijk(HexId(h));
    EXPECT_EQ(ijk[0] + 3 * (ijk[1] + 4 * ijk[2]), h);
  }
  for (const auto& sheet : s.sheets.sheets) {
    EXPECT_EQ(sheet.middle.size(), 4u);
    EXPECT_EQ(sheet.components, std::vector<int32_t>{0});
    EXPECT_FALSE(sheet.closed);
    EXPECT_TRUE(sheet.regular());
    EXPECT_EQ(subset_part(bc, sheet, SubsetPart::MiddleEdges), sheet.middle);
    EXPECT_EQ(subset_part(bc, sheet, SubsetPart::MiddlePatches).size(), 4u);
    EXPECT_EQ(subset_part(bc, sheet, SubsetPart::SidePatches).size(), 2u);
    EXPECT_EQ(subset_part(bc, sheet, SubsetPart::SideEdges).size(), 8u);
    EXPECT_EQ(subset_part(bc, sheet, SubsetPart::Nodes).size(), 8u);
  }
  for (const auto& chord : s.chords.chords) {
    EXPECT_EQ(chord.middle.size(), 2u);
    EXPECT_EQ(subset_part(bc, chord, SubsetPart::MiddleEdges).size(), 8u);
    EXPECT_EQ(subset_part(bc, chord, SubsetPart::SideEdges).size(), 4u);
    EXPECT_EQ(subset_part(bc, chord, SubsetPart::SidePatches).size(), 4u);
    EXPECT_FALSE(chord.closed);
    EXPECT_TRUE(chord.regular());
  }
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, SingleHex) {
  const HexMesh mesh = fixtures::unit_cube();
  const Structure s = extract_structure(mesh);
  expect_counts(s, {8, 12, 6, 1, 3, 3});
  EXPECT_EQ(s.base_complex.component_dims[0], (std::array<int32_t, 3>{1, 1, 1}));
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, Valence3Edge) {
  const HexMesh mesh = fixtures::star_prism(3, 2, 3);
  const Structure s = extract_structure(mesh);
  EXPECT_EQ(s.singularity.count(3, false), 1);
  EXPECT_EQ(s.singularity.count(1, true), 9);
  EXPECT_EQ(s.singularity.num_edges(), 10);
  EXPECT_EQ(s.singularity.num_nodes(), 8);
  expect_counts(s, {14, 25, 15, 3, 4, 6});
  for (int64_t c = 0; c < 3; ++c) EXPECT_EQ(s.base_complex.component_dims[c], (std::array<int32_t, 3>{2, 2, 3}));
  for (const auto& sheet : s.sheets.sheets) EXPECT_TRUE(sheet.regular());
  for (const auto& chord : s.chords.chords) EXPECT_TRUE(chord.regular());
  EXPECT_EQ(euler(s.base_complex), 1);
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, Valence5Edge) {
  const HexMesh mesh = fixtures::star_prism(5, 3, 2);
  const Structure s = extract_structure(mesh);
  EXPECT_EQ(s.singularity.count(5, false), 1);
  EXPECT_EQ(s.singularity.count(1, true), 15);
  EXPECT_EQ(s.singularity.num_nodes(), 12);
  expect_counts(s, {22, 41, 25, 5, 6, 10});
  EXPECT_EQ(euler(s.base_complex), 1);
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, TorusWithClosedBoundarySingularEdges) {
  const HexMesh mesh = fixtures::square_torus(2, 12, false);
  const Structure s = extract_structure(mesh);
  EXPECT_EQ(s.singularity.num_edges(), 4);
  EXPECT_EQ(s.singularity.num_nodes(), 0);
  for (int64_t e = 0; e < 4; ++e) {
    EXPECT_TRUE(s.singularity.edge(SingularEdgeId(e)).closed);
    EXPECT_EQ(s.singularity.edge_mesh_edges(SingularEdgeId(e)).size(), 12u);
  }
  expect_counts(s, {12, 24, 15, 3, 5, 7});
  EXPECT_EQ(euler(s.base_complex), 0);
  int closed_chords = 0;
  for (const auto& chord : s.chords.chords) closed_chords += chord.closed;
  EXPECT_EQ(closed_chords, 1);
  for (int64_t c = 0; c < 3; ++c) {
    auto d = s.base_complex.component_dims[c];
    std::sort(d.begin(), d.end());
    EXPECT_EQ(d, (std::array<int32_t, 3>{2, 2, 4}));
  }
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, TorusWithClosedInteriorSingularEdge) {
  const HexMesh mesh = fixtures::star_torus(2, 12);
  const Structure s = extract_structure(mesh);
  EXPECT_EQ(s.singularity.num_edges(), 4);
  EXPECT_EQ(s.singularity.count(3, false), 1);
  EXPECT_EQ(s.singularity.count(1, true), 3);
  expect_counts(s, {21, 48, 36, 9, 6, 12});
  EXPECT_EQ(euler(s.base_complex), 0);
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, TwistedTorusHasATangledSheet) {
  const HexMesh mesh = fixtures::square_torus(2, 12, true);
  const Structure s = extract_structure(mesh);
  ASSERT_EQ(s.singularity.num_edges(), 1);
  EXPECT_TRUE(s.singularity.edge(SingularEdgeId(0)).closed);
  EXPECT_EQ(s.singularity.edge_mesh_edges(SingularEdgeId(0)).size(), 48u);
  expect_counts(s, {12, 24, 15, 3, 4, 7});
  int tangled = 0;
  for (const auto& sheet : s.sheets.sheets) {
    if (sheet.tangled_components.empty()) continue;
    ++tangled;
    EXPECT_EQ(sheet.tangled_components, (std::vector<int32_t>{0, 1, 2}));
    EXPECT_EQ(sheet.middle.size(), 12u);
    EXPECT_FALSE(sheet.regular());
  }
  EXPECT_EQ(tangled, 1);
  for (const auto& chord : s.chords.chords) EXPECT_TRUE(chord.tangled_components.empty());
  testing::expect_structure_invariants(mesh, s);
}

TEST(ExtractStructure, PillowedBlockNeedsTJunctionResolution) {
  for (int k : {1, 2}) {
    const HexMesh mesh = fixtures::pillowed_grid(k);
    const Structure s = extract_structure(mesh);
    EXPECT_EQ(s.singularity.count(5, false), 12);
    EXPECT_EQ(s.singularity.count(3, false), 20);
    EXPECT_EQ(s.singularity.count(1, true), 12);
    EXPECT_EQ(s.singularity.num_nodes(), 24);
    expect_counts(s, {72, 164, 126, 33, 10, 30});
    // Regular base-complex edges (not on singular edges) are what T-junction resolution adds.
    int64_t regular = 0;
    for (int32_t se : s.base_complex.edge_singular) regular += se < 0;
    EXPECT_EQ(regular, 164 - 12 - 20 - 12 * 3);
    for (const auto& sheet : s.sheets.sheets) EXPECT_TRUE(sheet.regular());
    for (const auto& chord : s.chords.chords) EXPECT_TRUE(chord.regular());
    testing::expect_structure_invariants(mesh, s);
  }
}

TEST(ExtractStructure, RefinementKeepsTheStructure) {
  for (const HexMesh& mesh : {fixtures::star_torus(1, 6), fixtures::pillowed_grid(1), fixtures::square_torus(1, 3, true)}) {
    const Structure a = extract_structure(mesh);
    const HexMesh fine = fixtures::refine(mesh);
    ASSERT_EQ(fine.num_hexes(), 8 * mesh.num_hexes());
    const Structure b = extract_structure(fine);
    EXPECT_EQ(b.singularity.num_edges(), a.singularity.num_edges());
    EXPECT_EQ(b.singularity.num_nodes(), a.singularity.num_nodes());
    expect_counts(b, {a.base_complex.num_nodes(), a.base_complex.num_edges(), a.base_complex.num_patches(),
                      a.base_complex.num_components(), static_cast<int64_t>(a.sheets.sheets.size()),
                      static_cast<int64_t>(a.chords.chords.size())});
    // Components are numbered by their smallest hex, which refinement keeps in order.
    for (int64_t c = 0; c < a.base_complex.num_components(); ++c) {
      auto da = a.base_complex.component_dims[c], db = b.base_complex.component_dims[c];
      std::sort(da.begin(), da.end());
      std::sort(db.begin(), db.end());
      for (int k = 0; k < 3; ++k) EXPECT_EQ(db[k], 2 * da[k]);
    }
    testing::expect_structure_invariants(fine, b);
  }
}

TEST(ExtractStructure, RefusesNonManifoldMesh) {
  // Two cubes sharing only an edge.
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 1, 0, 2, 2, 0, 1, 2, 0, 2, 1, 1, 2, 2, 1, 1, 2, 1};
  std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7, 2, 8, 9, 10, 6, 11, 12, 13};
  const HexMesh mesh(std::move(xyz), std::move(hexes));
  try {
    extract_structure(mesh);
    FAIL() << "accepted a non-manifold mesh";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("manifold"), std::string::npos) << e.what();
  }
}

TEST(ExtractStructure, RefusesCubesTouchingAtAVertex) {
  // Vertex 6 of the first cube is vertex 0 of the second: the edges and quads are manifold,
  // the vertex is not (two half-balls).
  std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                             2, 1, 1, 2, 2, 1, 1, 2, 1, 1, 1, 2, 2, 1, 2, 2, 2, 2, 1, 2, 2};
  std::vector<int64_t> hexes = {0, 1, 2, 3, 4, 5, 6, 7, 6, 8, 9, 10, 11, 12, 13, 14};
  const HexMesh mesh(std::move(xyz), std::move(hexes));
  try {
    extract_structure(mesh);
    FAIL() << "accepted a non-manifold vertex";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("vertex 6"), std::string::npos) << e.what();
  }
}

TEST(ExtractStructure, CancelsFromTheProgressCallback) {
  const HexMesh mesh = fixtures::pillowed_grid(2);
  int calls = 0;
  const Progress cancel_at_third([&](double, const char*) { return ++calls == 3; });
  try {
    extract_structure(mesh, cancel_at_third);
    FAIL() << "not cancelled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Cancelled);
  }
  double last = -1;
  bool monotone = true;
  const Progress watch([&](double f, const char*) {
    monotone &= f >= last;
    last = f;
    return false;
  });
  extract_structure(mesh, watch);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

TEST(ExtractStructure, IsDeterministic) {
  const HexMesh mesh = fixtures::star_torus(1, 6);
  const Structure a = extract_structure(mesh), b = extract_structure(mesh);
  EXPECT_EQ(a.base_complex.node_vertex, b.base_complex.node_vertex);
  EXPECT_EQ(a.base_complex.edge_chain_vertices, b.base_complex.edge_chain_vertices);
  EXPECT_EQ(a.base_complex.patch_quads, b.base_complex.patch_quads);
  EXPECT_EQ(a.base_complex.hex_ijk, b.base_complex.hex_ijk);
}

}  // namespace
}  // namespace hxs
