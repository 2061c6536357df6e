// SPDX-License-Identifier: BSD-3-Clause
// Block lattices: every hex of every non-degenerate component in exactly one lattice position,
// and its 8 corners at the lattice nodes its position says — on fixtures and on real meshes.
#include "structure/component_lattice.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

// Each hex's corner (u,v,w) of the reference hex must sit at lattice node
// (i,j,k) + offset, where the offsets of its 8 corners are the 8 distinct cube corners and
// neighbouring corners differ in exactly one axis.
void expect_consistent_lattices(const HexMesh& mesh, const std::string& name) {
  const Structure s = extract_structure(mesh);
  const BaseComplex& bc = s.base_complex;
  std::vector<int> seen(static_cast<size_t>(mesh.num_hexes()), 0);
  int64_t checked = 0;
  for (int64_t c = 0; c < bc.num_components(); ++c) {
    if (bc.is_degenerate(ComponentId(c))) continue;
    const ComponentLattice lattice = component_lattice(mesh, bc, ComponentId(c));
    const auto d = lattice.dims;
    ASSERT_EQ(static_cast<int64_t>(lattice.hexes.size()), int64_t(d[0]) * d[1] * d[2]) << name;
    std::set<int64_t> distinct_vertices(lattice.vertices.begin(), lattice.vertices.end());
    EXPECT_EQ(distinct_vertices.size(), lattice.vertices.size()) << name << ": component " << c << " repeats a vertex";
    for (int64_t k = 0; k < d[2]; ++k)
      for (int64_t j = 0; j < d[1]; ++j)
        for (int64_t i = 0; i < d[0]; ++i) {
          const int64_t h = lattice.hexes[static_cast<size_t>(i + d[0] * (j + d[1] * k))];
          ASSERT_GE(h, 0) << name << ": empty lattice position";
          ++seen[static_cast<size_t>(h)];
          // The hex's vertices are exactly the 8 lattice nodes of its cell.
          std::set<int64_t> cell, hex;
          for (int corner = 0; corner < 8; ++corner) {
            const auto& uvw = hex_ref::kCornerUvw[corner];
            cell.insert(lattice.vertices[static_cast<size_t>(lattice.vertex_index(i + uvw[0], j + uvw[1], k + uvw[2]))]);
            hex.insert(mesh.hex_vertex(HexId(h), corner).value());
          }
          EXPECT_EQ(cell, hex) << name << ": hex " << h;
          // Lattice neighbours along i are joined by the hex's edges: the nodes (i,j,k) and
          // (i+1,j,k) of the cell are the ends of one of the hex's 12 edges.
          const int64_t a = lattice.vertices[static_cast<size_t>(lattice.vertex_index(i, j, k))];
          const int64_t b = lattice.vertices[static_cast<size_t>(lattice.vertex_index(i + 1, j, k))];
          bool joined = false;
          for (const auto& e : hex_ref::kEdgeCorners) {
            const int64_t x = mesh.hex_vertex(HexId(h), e[0]).value(), y = mesh.hex_vertex(HexId(h), e[1]).value();
            joined = joined || (x == a && y == b) || (x == b && y == a);
          }
          EXPECT_TRUE(joined) << name << ": hex " << h;
          ++checked;
        }
  }
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    const bool degenerate = bc.is_degenerate(bc.component(HexId(h)));
    EXPECT_EQ(seen[static_cast<size_t>(h)], degenerate ? 0 : 1) << name << ": hex " << h;
  }
  EXPECT_GT(checked, 0) << name;
}

TEST(ComponentLattice, GridIsOneBlock) {
  const HexMesh mesh = fixtures::grid(3, 4, 5);
  const Structure s = extract_structure(mesh);
  ASSERT_EQ(s.base_complex.num_components(), 1);
  const ComponentLattice lattice = component_lattice(mesh, s.base_complex, ComponentId(0));
  std::multiset<int32_t> dims(lattice.dims.begin(), lattice.dims.end());
  EXPECT_EQ(dims, (std::multiset<int32_t>{3, 4, 5}));
  EXPECT_EQ(lattice.vertices.size(), 4u * 5u * 6u);
  expect_consistent_lattices(mesh, "grid");
}

TEST(ComponentLattice, Fixtures) {
  expect_consistent_lattices(fixtures::star_prism(5, 2, 3), "star_prism");
  expect_consistent_lattices(fixtures::pillowed_grid(2), "pillowed_grid");
  expect_consistent_lattices(fixtures::star_torus(2, 6), "star_torus");
}

TEST(ComponentLattice, RealMeshes) {
  for (const char* file : {"/hex/huang2014_l1polycube/rod.vtk", "/hex/cinolib/ellipsoid.mesh",
                           "/hex/gao2017_octree/bone_input_tri_hexa.vtk"}) {
    ReadOptions options;
    options.accept_hex_as_cell_type_10 = true;
    const std::string path = std::string(HXS_SHARED_DATA_DIR) + file;
    expect_consistent_lattices(read_hex_mesh(path, options).mesh, file);
  }
}

TEST(ComponentLattice, RefusesDegenerateAndOutOfRange) {
  const HexMesh mesh = fixtures::torus_shell(6, 8, 2);
  const Structure s = extract_structure(mesh);
  ASSERT_TRUE(s.base_complex.is_degenerate(ComponentId(0)));
  EXPECT_THROW(component_lattice(mesh, s.base_complex, ComponentId(0)), Error);
  EXPECT_THROW(component_lattice(mesh, s.base_complex, ComponentId(5)), Error);
}

}  // namespace
}  // namespace hxs
