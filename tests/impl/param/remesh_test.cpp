// SPDX-License-Identifier: BSD-3-Clause
// Remeshing keeps the base-complex: per-sheet layer counts in closed form on grids, conforming
// and valid re-sampling on fixtures and real meshes at ×0.5 and ×2, refusal of degenerate
// components.
#include "param/remesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "param/resample_base_complex.hpp"
#include "param/sheet_layer_counts.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

HexMesh read_shared(const std::string& file) {
  ReadOptions o;
  o.accept_hex_as_cell_type_10 = true;
  return read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + file, o).mesh;
}

// The same base-complex counts, a valid manifold mesh, the same Euler characteristics.
void expect_same_structure(const HexMesh& in, const HexMesh& out, const std::string& what) {
  const Structure a = extract_structure(in), b = extract_structure(out);
  EXPECT_EQ(a.base_complex.num_components(), b.base_complex.num_components()) << what;
  EXPECT_EQ(a.base_complex.num_patches(), b.base_complex.num_patches()) << what;
  EXPECT_EQ(a.base_complex.num_edges(), b.base_complex.num_edges()) << what;
  EXPECT_EQ(a.base_complex.num_nodes(), b.base_complex.num_nodes()) << what;
  EXPECT_EQ(a.singularity.num_edges(), b.singularity.num_edges()) << what;
  const ValidationReport va = validate_mesh(in), vb = validate_mesh(out);
  EXPECT_TRUE(vb.non_manifold_quads.empty() && vb.non_manifold_edges.empty() && vb.non_manifold_vertices.empty()) << what;
  EXPECT_TRUE(vb.open_boundary_edges.empty() && vb.inconsistent_quads.empty()) << what;
  EXPECT_EQ(va.euler_volume, vb.euler_volume) << what;
  EXPECT_EQ(va.euler_boundary, vb.euler_boundary) << what;
}

TEST(SheetLayerCounts, GridScalesEveryAxisByTheCubeRoot) {
  const HexMesh g = fixtures::grid(2, 4, 8);
  const Structure s = extract_structure(g);
  const std::vector<int64_t> layers = sheet_layer_counts(g, s, 8 * 64);
  const auto axes = component_axis_sheets(s, 0);
  std::vector<int64_t> got = {layers[axes[0]], layers[axes[1]], layers[axes[2]]};
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<int64_t>{4, 8, 16}));  // w = ∛(512 / 64) = 2 (Eq. 5.4)
  EXPECT_THROW(sheet_layer_counts(g, s, 0), Error);
}

TEST(Remesh, GridDoublesToTheExactCount) {
  const HexMesh g = fixtures::grid(3, 3, 3);
  RemeshOptions o;
  o.target_hexes = 216;
  const RemeshResult r = remesh(g, o);
  EXPECT_EQ(r.mesh.num_hexes(), 216);
  EXPECT_EQ(r.report.components_before, 1);
  EXPECT_EQ(r.report.components_after, 1);
  EXPECT_GT(r.report.quality.min_scaled_jacobian, 0.999);
  EXPECT_LT(r.report.quality.hausdorff_relative, 1e-9);
  expect_same_structure(g, r.mesh, "grid");
}

TEST(Remesh, FixturesKeepTheirBaseComplex) {
  for (const auto& [name, mesh] : {std::make_pair("star_prism", fixtures::star_prism(5, 2, 3)),
                                   std::make_pair("pillowed_grid", fixtures::pillowed_grid(2)),
                                   std::make_pair("star_torus", fixtures::star_torus(2, 6))}) {
    for (double factor : {0.5, 2.0}) {
      RemeshOptions o;
      o.target_hexes = static_cast<int64_t>(factor * static_cast<double>(mesh.num_hexes()));
      const RemeshResult r = remesh(mesh, o);
      EXPECT_EQ(r.report.quality.inverted, 0) << name;
      EXPECT_GT(r.report.quality.min_scaled_jacobian, 0.0) << name;
      expect_same_structure(mesh, r.mesh, std::string(name) + " ×" + std::to_string(factor));
    }
  }
}

TEST(Remesh, RealPolycubeMeshesAtHalfAndDouble) {
  // rod.vtk: Huang et al. 2014's polycube mesh, 122 components (dissertation); re-sampled only,
  // so the base-complex, counts and validity are checked without the optimiser's time.
  const HexMesh rod = read_shared("/hex/huang2014_l1polycube/rod.vtk");
  for (double factor : {0.5, 2.0}) {
    RemeshOptions o;
    o.optimize = false;
    o.target_hexes = static_cast<int64_t>(factor * static_cast<double>(rod.num_hexes()));
    const RemeshResult r = remesh(rod, o);
    EXPECT_EQ(r.report.components_after, 122);
    EXPECT_NEAR(static_cast<double>(r.mesh.num_hexes()), static_cast<double>(o.target_hexes), 0.1 * o.target_hexes);
    EXPECT_EQ(r.report.quality.inverted, 0);
    expect_same_structure(rod, r.mesh, "rod");
  }
  // A closed-form polycube ring (Xu et al. 2019's output), optimised: the quality bar.
  const HexMesh ring = read_shared("/hex/xu2019_weighted_ranking_simplified/polycube-closed_form2016__fancy_ring-hex_simplified_opt.vtk");
  RemeshOptions o;
  o.target_hexes = ring.num_hexes() / 2;
  const RemeshResult r = remesh(ring, o);
  EXPECT_EQ(r.report.components_after, r.report.components_before);
  EXPECT_NEAR(static_cast<double>(r.mesh.num_hexes()), static_cast<double>(o.target_hexes), 0.1 * o.target_hexes);
  EXPECT_GT(r.report.quality.min_scaled_jacobian, 0.2);
  EXPECT_LT(r.report.quality.hausdorff_relative, 0.005);
}

TEST(Remesh, RefusesComponentsThatAreNotCubes) {
  try {
    remesh(fixtures::torus_shell(6, 8, 2));
    FAIL() << "accepted a degenerate component";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidMesh);
    EXPECT_NE(std::string(e.what()).find("component 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(remesh(HexMesh()), Error);
}

TEST(Remesh, SameResultForAnyThreadCount) {
  RemeshOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.target_hexes = two.target_hexes = 300;
  const HexMesh m = fixtures::star_prism(3, 2, 2);
  EXPECT_EQ(remesh(m, one).mesh.coordinates(), remesh(m, two).mesh.coordinates());
}

}  // namespace
}  // namespace hxs
