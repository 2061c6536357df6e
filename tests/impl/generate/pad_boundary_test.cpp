// SPDX-License-Identifier: BSD-3-Clause
#include "generate/pad_boundary.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "generate/smooth_swept_mesh.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

TEST(PadBoundary, CubeBecomesTheSevenHexPillowWithRegularBoundaryEdges) {
  const HexMesh cube = fixtures::unit_cube();
  const PaddedMesh padded = pad_boundary(cube, 0.4);
  const HexMesh mesh(padded.coordinates, padded.hexes);
  EXPECT_EQ(mesh.num_hexes(), 7);      // the shrunk cube and one hex on each face
  EXPECT_EQ(mesh.num_vertices(), 16);  // 8 outer + 8 inner copies
  const ValidationReport v = validate_mesh(mesh);
  EXPECT_TRUE(v.valid());
  EXPECT_EQ(v.boundary_components, 1);
  // The cube's 12 valence-1 boundary edges now have two hexes each; the inner cube's 12 edges
  // and the 8 edges from each corner to its copy have three.
  const HexTopology& t = mesh.topology();
  for (EdgeId e : t.boundary_edges()) EXPECT_EQ(t.edge_valence(e), 2);
  int interior_valence3 = 0;
  for (int64_t e = 0; e < t.num_edges(); ++e)
    if (!t.is_boundary_edge(EdgeId(e)) && t.edge_valence(EdgeId(e)) == 3) ++interior_valence3;
  EXPECT_EQ(interior_valence3, 20);
  // A corner's normal is the diagonal and its reach the whole diagonal: the copy moves 0.4 of
  // the way to the centre, i.e. to 0.4 or 0.6 in each coordinate.
  for (size_t v = 8; v < padded.copy_of.size(); ++v) {
    ASSERT_GE(padded.copy_of[v], 0);
    for (int d = 0; d < 3; ++d) {
      const double outer = padded.coordinates[3 * padded.copy_of[v] + d];
      EXPECT_NEAR(padded.coordinates[3 * v + d], outer < 0.5 ? 0.4 : 0.6, 1e-12);
    }
  }
  for (size_t h = 0; h < padded.hexes.size() / 8; ++h) EXPECT_GT(min_corner_scaled_jacobian(padded.coordinates, &padded.hexes[8 * h]), 0.0);
  EXPECT_EQ(extract_structure(mesh).base_complex.num_components(), 7);
}

TEST(PadBoundary, GridKeepsItsInputAndAddsOneHexPerBoundaryQuad) {
  const HexMesh grid = fixtures::grid(3, 2, 2);
  const PaddedMesh padded = pad_boundary(grid, 0.3);
  const int64_t boundary_quads = static_cast<int64_t>(grid.topology().boundary_quads().size());
  EXPECT_EQ(static_cast<int64_t>(padded.hexes.size() / 8), grid.num_hexes() + boundary_quads);
  const HexMesh mesh(padded.coordinates, padded.hexes);
  EXPECT_TRUE(validate_mesh(mesh).valid());
  // Boundary vertices keep their coordinates (the input is not moved outwards); every copy
  // moves 0.3 cells inwards along each axis it is on the boundary of.
  for (int64_t v = 0; v < grid.num_vertices(); ++v)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(padded.coordinates[3 * v + d], grid.coordinates()[3 * v + d]);
  const double extent[3] = {3, 2, 2};
  for (size_t v = static_cast<size_t>(grid.num_vertices()); v < padded.copy_of.size(); ++v)
    for (int d = 0; d < 3; ++d) {
      const double outer = padded.coordinates[3 * padded.copy_of[v] + d];
      const double want = outer == 0 ? 0.3 : outer == extent[d] ? extent[d] - 0.3 : outer;
      EXPECT_NEAR(padded.coordinates[3 * v + d], want, 1e-12);
    }
  // The inner box and one padding component per face.
  EXPECT_EQ(extract_structure(mesh).base_complex.num_components(), 7);
}

TEST(PadBoundary, RejectsBadDepth) {
  EXPECT_THROW(pad_boundary(fixtures::unit_cube(), 0.0), Error);
  EXPECT_THROW(pad_boundary(fixtures::unit_cube(), 1.0), Error);
}

}  // namespace
}  // namespace hxs
