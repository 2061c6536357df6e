// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <string>
#include <vector>

#include "structure/singularity_graph.hpp"

namespace hxs {

/// Whether two singularity graphs are the same graph, as operations that must keep the
/// singularity structure (alignment, remeshing) need to check (dissertation ch. 5: "the
/// singularity graph unchanged"). Compares the singular edges by valence, kind (interior or
/// boundary) and closedness, the singular nodes by kind and degree, and the incidences between
/// them, by colour refinement: each node's label absorbs the sorted labels of its edges and each
/// edge's the labels of its end nodes, for as many rounds as the graph has elements (at most
/// 16), so graphs that differ in any incidence pattern a bounded refinement sees are told apart.
/// Lengths and positions are not compared (they change with the resolution). Returns one line
/// per difference found, empty when the graphs agree. O((#edges + #nodes) log · rounds).
std::vector<std::string> compare_singularity_graphs(const SingularityGraph& expected, const SingularityGraph& actual);

}  // namespace hxs
