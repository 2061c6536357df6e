// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.hpp"
#include "structure/structure.hpp"

namespace hxs {

/// Where a re-sampled vertex lies on the input's base-complex.
enum class BaseComplexEntity : uint8_t { Component = 0, Patch = 1, Edge = 2, Node = 3 };

struct ResampledMesh {
  HexMesh mesh;
  std::vector<BaseComplexEntity> vertex_entity;  ///< per new vertex
  std::vector<int64_t> vertex_entity_id;         ///< component, patch, base-complex edge or node id
};

/// Lays a new hex mesh over the base-complex of `mesh` with `layers[s]` hex layers across sheet
/// s (sheet_layer_counts()): each component becomes an n_i × n_j × n_k block whose vertices are
/// the inverse images of a uniform lattice under the component's own block parameterisation
/// (the old lattice's index space scaled to the unit cube, trilinear inside each old hex), so a
/// vertex on a patch, edge or node depends on that entity's old vertices only and neighbouring
/// components produce the same point. Shared vertices are created once, keyed by entity and a
/// canonical index frame read off the old vertex ids, so the result is conforming. New hexes
/// keep the old blocks' orientation (positive where the old mesh is). Components in id order,
/// lattice order inside: deterministic. O(new hexes + old hexes).
ResampledMesh resample_base_complex(const HexMesh& mesh, const Structure& structure, const std::vector<int64_t>& layers);

}  // namespace hxs
