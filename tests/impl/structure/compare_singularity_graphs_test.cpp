// SPDX-License-Identifier: BSD-3-Clause
// The singularity-graph comparison: equal for the same structure at another resolution,
// different for other valences, counts or incidences.
#include "structure/compare_singularity_graphs.hpp"

#include <gtest/gtest.h>

#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

TEST(CompareSingularityGraphs, RefinementKeepsTheGraph) {
  const HexMesh m = fixtures::pillowed_grid(1);
  const Structure a = extract_structure(m), b = extract_structure(fixtures::refine(m));
  EXPECT_TRUE(compare_singularity_graphs(a.singularity, b.singularity).empty());
}

TEST(CompareSingularityGraphs, OtherValencesDiffer) {
  const Structure three = extract_structure(fixtures::star_prism(3, 2, 2));
  const Structure five = extract_structure(fixtures::star_prism(5, 2, 2));
  const auto d = compare_singularity_graphs(three.singularity, five.singularity);
  ASSERT_FALSE(d.empty());
  EXPECT_NE(d.front().find("singular"), std::string::npos) << d.front();
}

TEST(CompareSingularityGraphs, SameCountsOtherIncidencesDiffer) {
  // Two graphs with one interior valence-3 and one valence-5 edge and two boundary nodes each,
  // wired differently: a path 5-3 between two nodes versus two separate edges.
  SingularityGraph a, b;
  a.edges = {{3, false, false, 0, 1}, {5, false, false, 1, 2}};
  a.node_vertices = {0, 1, 2};
  a.node_boundary = {1, 1, 1};
  a.node_degree = {1, 2, 1};
  b = a;
  b.edges = {{3, false, false, 0, 1}, {5, false, false, 2, 1}};
  EXPECT_TRUE(compare_singularity_graphs(a, b).empty());  // the same graph, edge reversed
  b.edges = {{3, false, false, 1, 0}, {5, false, false, 0, 2}};
  b.node_degree = {2, 1, 1};
  EXPECT_TRUE(compare_singularity_graphs(a, b).empty());  // relabelled nodes
  b.node_boundary = {0, 1, 1};  // the shared node now interior: another graph
  EXPECT_FALSE(compare_singularity_graphs(a, b).empty());
}

}  // namespace
}  // namespace hxs
