// SPDX-License-Identifier: BSD-3-Clause
// The sweep as a graph of level-set components (§4.1.2, §4.3): components of consecutive levels
// are linked when the volume between the two levels joins them (tets crossing the slab, joined
// across shared faces). Chains of one-to-one links are tubes; where one component meets two
// at the next level the sweep splits (a bifurcation at a saddle of u), where two meet one it
// merges. Each junction is a 2-way split or merge; n-way ones must come as sequences of 2-way
// ones over distinct slabs (more slices separate saddles that lie close together).
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "generate/slice.hpp"
#include "generate/tet_mesh.hpp"

namespace hxs {

/// A level set component: levels[level][component].
using SliceRef = std::pair<int64_t, int64_t>;

struct SweepTube {
  std::vector<SliceRef> slices;  ///< in increasing u
  int64_t start_junction = -1;   ///< -1: starts at an end: the u = 0 region (level 0) or where a
                                 ///< component is born (a local minimum of u on the surface)
  int64_t end_junction = -1;     ///< -1: ends at the u = 1 region (last level) or where the
                                 ///< component vanishes (a local maximum of u on the surface)
};

struct SweepJunction {
  bool split = true;                    ///< one tube below, two above; false: two below, one above
  int64_t whole = -1;                   ///< the single tube
  std::array<int64_t, 2> parts{{-1, -1}};  ///< the two tubes on the other side
  int64_t level = 0;                    ///< the slab between levels `level` and `level + 1`
};

struct SweepGraph {
  std::vector<SweepTube> tubes;
  std::vector<SweepJunction> junctions;
};

/// levels[i]: the components at `values[i]` (increasing; the first and last are the end
/// regions). Every component's `tet` must be set. A component that appears or vanishes inside
/// the sweep (at a local extremum of u on the surface, e.g. the tip of a side branch) starts or
/// ends a tube; its end is capped like the Dirichlet regions. Throws Error(Unsupported) for an
/// n-way junction (the message suggests more slices).
SweepGraph build_sweep_graph(const TetMesh& mesh, const std::vector<double>& u,
                             const std::vector<std::vector<Slice>>& levels, const std::vector<double>& values);

}  // namespace hxs
