// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/progress.hpp"
#include "structure/component_grid.hpp"
#include "structure/base_complex.hpp"
#include "structure/singularity_graph.hpp"
#include "core/vertex_edges.hpp"

namespace hxs {

/// Extracts the base-complex of a manifold hex mesh (dissertation Algorithm 1): nodes on
/// closed singular edges (place_loop_nodes), base-complex nodes and edges
/// (trace_base_complex_edges), patches (extract_patches), components (extract_components) and
/// their block parameterisation (parameterise_components). The counts follow the reference
/// implementation's rules (Gao et al. 2017), whose output the published counts are. Degenerate
/// patches and components are marked and described in BaseComplex::problems, never fatal. Linear time.
/// Throws Error(Cancelled) when the progress callback asks to; progress runs from 0 to 1.
/// Parallel parts run on `threads` threads (0 = all); the result does not depend on it.
/// `known` (may be null) supplies block parameterisations of an earlier extraction
/// (component_grid.hpp); the result is the same with or without it.
BaseComplex extract_base_complex(const HexMesh& mesh, const HexTopology& topology, const VertexEdges& vertex_edges,
                                 const SingularityGraph& graph, const Progress& progress, int threads = 0,
                                 const KnownBlocks* known = nullptr);

}  // namespace hxs
