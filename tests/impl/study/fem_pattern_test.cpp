// SPDX-License-Identifier: BSD-3-Clause
// FemPattern's assembly equals the plain triplet assembly of the same element matrices.
#include "study/fem_pattern.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "study/hex_fem_operators.hpp"

namespace hxs {
namespace {

template <int N, class Element>
FemMatrix by_triplets(const HexMesh& mesh, int components, const Element& element) {
  std::vector<Eigen::Triplet<double>> t;
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    const Eigen::Matrix<double, N, N> ke = element(h);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        t.emplace_back(components * mesh.hex_vertex(HexId(h), i / components).value() + i % components,
                       components * mesh.hex_vertex(HexId(h), j / components).value() + j % components, ke(i, j));
  }
  FemMatrix m(components * mesh.num_vertices(), components * mesh.num_vertices());
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

TEST(FemPattern, AssemblyEqualsTripletAssembly) {
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.15, 3);
  const LameParameters lame{0.7, 1.3};
  const auto elastic = [&](int64_t h) { return elasticity_element(mesh, h, lame); };
  const FemMatrix want = by_triplets<24>(mesh, 3, elastic);
  const FemMatrix got = FemPattern(mesh.hexes(), mesh.num_vertices(), 3).assemble(elastic);
  EXPECT_EQ(got.nonZeros(), want.nonZeros());
  EXPECT_LE((FemMatrix(got - want)).norm(), 1e-13 * want.norm());
  const auto laplace = [&](int64_t h) { return laplacian_element(mesh, h); };
  const FemMatrix l = by_triplets<8>(mesh, 1, laplace);
  EXPECT_LE((FemMatrix(FemPattern(mesh.hexes(), mesh.num_vertices(), 1).assemble(laplace) - l)).norm(), 1e-13 * l.norm());
  // The public assemblies use it.
  EXPECT_LE((FemMatrix(assemble_elasticity(mesh, lame) - want)).norm(), 1e-13 * want.norm());
}

TEST(FemPattern, BadInput) {
  EXPECT_THROW(FemPattern({0, 1, 2, 3, 4, 5, 6, 7}, 7, 1), Error);  // vertex 7 of 7
  EXPECT_THROW(FemPattern({0, 1, 2}, 8, 1), Error);
  EXPECT_THROW(FemPattern({0, 1, 2, 3, 4, 5, 6, 7}, 8, 4), Error);
}

}  // namespace
}  // namespace hxs
