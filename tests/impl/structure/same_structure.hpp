// SPDX-License-Identifier: BSD-3-Clause
// Whether two structures are identical in every array (ids included): for the tests that an
// extraction does not depend on the thread count or on being incremental.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "structure/structure.hpp"

namespace hxs::testing {

inline void expect_same_subsets(const std::vector<BaseComplexSubset>& a, const std::vector<BaseComplexSubset>& b,
                                const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].is_sheet, b[i].is_sheet) << what << " " << i;
    EXPECT_EQ(a[i].closed, b[i].closed) << what << " " << i;
    EXPECT_EQ(a[i].touches_degenerate, b[i].touches_degenerate) << what << " " << i;
    EXPECT_EQ(a[i].middle, b[i].middle) << what << " " << i;
    EXPECT_EQ(a[i].components, b[i].components) << what << " " << i;
    EXPECT_EQ(a[i].component_axes, b[i].component_axes) << what << " " << i;
    EXPECT_EQ(a[i].tangled_components, b[i].tangled_components) << what << " " << i;
    EXPECT_EQ(a[i].tangent_nodes, b[i].tangent_nodes) << what << " " << i;
    EXPECT_EQ(a[i].tangent_edges, b[i].tangent_edges) << what << " " << i;
    EXPECT_EQ(a[i].tangent_patches, b[i].tangent_patches) << what << " " << i;
  }
}

inline void expect_same_structure(const Structure& a, const Structure& b) {
  EXPECT_EQ(a.num_vertices, b.num_vertices);
  EXPECT_EQ(a.num_hexes, b.num_hexes);
  const SingularityGraph &ga = a.singularity, &gb = b.singularity;
  ASSERT_EQ(ga.edges.size(), gb.edges.size());
  for (size_t i = 0; i < ga.edges.size(); ++i) {
    EXPECT_EQ(ga.edges[i].valence, gb.edges[i].valence) << i;
    EXPECT_EQ(ga.edges[i].boundary, gb.edges[i].boundary) << i;
    EXPECT_EQ(ga.edges[i].closed, gb.edges[i].closed) << i;
    EXPECT_EQ(ga.edges[i].start_node, gb.edges[i].start_node) << i;
    EXPECT_EQ(ga.edges[i].end_node, gb.edges[i].end_node) << i;
  }
#define HXS_SAME(x) EXPECT_TRUE(a.x == b.x) << #x
  HXS_SAME(singularity.chain_offsets);
  HXS_SAME(singularity.chain_vertices);
  HXS_SAME(singularity.chain_edges);
  HXS_SAME(singularity.node_vertices);
  HXS_SAME(singularity.node_boundary);
  HXS_SAME(singularity.node_degree);
  HXS_SAME(base_complex.node_vertex);
  HXS_SAME(base_complex.node_singular);
  HXS_SAME(base_complex.edge_nodes);
  HXS_SAME(base_complex.edge_chain_offsets);
  HXS_SAME(base_complex.edge_chain_vertices);
  HXS_SAME(base_complex.edge_chain_edges);
  HXS_SAME(base_complex.edge_singular);
  HXS_SAME(base_complex.edge_boundary);
  HXS_SAME(base_complex.edge_patch_offsets);
  HXS_SAME(base_complex.edge_patches);
  HXS_SAME(base_complex.edge_component_offsets);
  HXS_SAME(base_complex.edge_components);
  HXS_SAME(base_complex.patch_quad_offsets);
  HXS_SAME(base_complex.patch_quads);
  HXS_SAME(base_complex.patch_edge_offsets);
  HXS_SAME(base_complex.patch_edges);
  HXS_SAME(base_complex.patch_nodes);
  HXS_SAME(base_complex.patch_components);
  HXS_SAME(base_complex.patch_degenerate);
  HXS_SAME(base_complex.hex_component);
  HXS_SAME(base_complex.hex_ijk);
  HXS_SAME(base_complex.hex_frame);
  HXS_SAME(base_complex.component_hex_offsets);
  HXS_SAME(base_complex.component_hexes);
  HXS_SAME(base_complex.component_patch_offsets);
  HXS_SAME(base_complex.component_patches);
  HXS_SAME(base_complex.component_dims);
  HXS_SAME(base_complex.component_corners);
  HXS_SAME(base_complex.component_edges);
  HXS_SAME(base_complex.component_sides);
  HXS_SAME(base_complex.component_degenerate);
  HXS_SAME(base_complex.problems);
  HXS_SAME(sheets.edge_sheet);
  HXS_SAME(chords.patch_chord);
#undef HXS_SAME
  expect_same_subsets(a.sheets.sheets, b.sheets.sheets, "sheet");
  expect_same_subsets(a.chords.chords, b.chords.chords, "chord");
}

}  // namespace hxs::testing
