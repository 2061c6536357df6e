// SPDX-License-Identifier: BSD-3-Clause
// Block interfaces: on every shared-face patch the transform maps each face vertex of block a
// onto the same mesh vertex of block b, every interior patch between proper blocks has its
// interface, and the count matches a hand count on fixtures.
#include "structure/block_interfaces.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

int64_t vertex(const ComponentLattice& l, const std::array<int64_t, 3>& x) {
  return l.vertices[static_cast<size_t>(l.vertex_index(x[0], x[1], x[2]))];
}

// Returns the number of interfaces after checking each vertex by vertex.
size_t check_interfaces(const HexMesh& mesh, const std::string& name) {
  const Structure s = extract_structure(mesh);
  const BaseComplex& bc = s.base_complex;
  const std::vector<ComponentLattice> lattices = component_lattices(mesh, bc);
  const std::vector<BlockInterface> faces = block_interfaces(bc, lattices);
  size_t interior = 0;
  for (size_t p = 0; p < bc.patch_components.size() / 2; ++p) {
    const int64_t a = bc.patch_components[2 * p], b = bc.patch_components[2 * p + 1];
    if (a >= 0 && b >= 0 && !bc.is_degenerate(ComponentId(a)) && !bc.is_degenerate(ComponentId(b))) ++interior;
  }
  EXPECT_EQ(faces.size(), interior) << name << ": every patch between two blocks is an interface";
  for (const BlockInterface& f : faces) {
    const ComponentLattice& la = lattices[static_cast<size_t>(f.component[0])];
    const ComponentLattice& lb = lattices[static_cast<size_t>(f.component[1])];
    // The transform is a signed permutation.
    int used = 0;
    for (const int t : f.transform) used |= 1 << (std::abs(t) - 1);
    EXPECT_EQ(used, 7) << name;
    const int na = f.side[0] / 2;
    EXPECT_EQ(f.begin[0][static_cast<size_t>(na)], f.end[0][static_cast<size_t>(na)]) << name;
    int64_t count = 0;
    for (int64_t k = f.begin[0][2]; k <= f.end[0][2]; ++k)
      for (int64_t j = f.begin[0][1]; j <= f.end[0][1]; ++j)
        for (int64_t i = f.begin[0][0]; i <= f.end[0][0]; ++i) {
          EXPECT_EQ(vertex(lb, map_to_b(f, {i, j, k})), vertex(la, {i, j, k})) << name << ": patch " << f.patch;
          ++count;
        }
    // The face's cells are the patch's quads.
    int64_t cells = 1;
    for (int d = 0; d < 3; ++d)
      if (d != na) cells *= f.end[0][static_cast<size_t>(d)] - f.begin[0][static_cast<size_t>(d)];
    EXPECT_EQ(cells, static_cast<int64_t>(bc.patch_quad_offsets[static_cast<size_t>(f.patch) + 1] -
                                          bc.patch_quad_offsets[static_cast<size_t>(f.patch)]))
        << name << ": patch " << f.patch;
    EXPECT_GT(count, 0);
  }
  return faces.size();
}

TEST(BlockInterfaces, GridHasNone) { EXPECT_EQ(check_interfaces(fixtures::grid(3, 2, 2), "grid"), 0u); }

TEST(BlockInterfaces, StarPrismAndPillowedGrid) {
  EXPECT_GT(check_interfaces(fixtures::star_prism(5, 2, 2), "star prism"), 0u);
  EXPECT_GT(check_interfaces(fixtures::pillowed_grid(2), "pillowed grid"), 0u);
}

TEST(BlockInterfaces, SharedMeshes) {
  for (const char* name : {"hex/cinolib/ellipsoid.mesh", "hex/pz_hexalab_copies/sphere_small_inner.vtk",
                           "hex/pz_hexalab_copies/sing3.vtk", "hex/mfem/unstructured_hex.v22.msh"}) {
    const ReadResult r = read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + "/" + name);
    check_interfaces(r.mesh, name);
  }
}

}  // namespace
}  // namespace hxs
