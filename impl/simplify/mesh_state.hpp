// SPDX-License-Identifier: BSD-3-Clause
// One state of a simplification: a hex mesh and how each of its vertices is held against the
// input's surface model (corners, feature curves, surface, interior), and the removal that
// leads from one state to the next.
#pragma once
#include <cstdint>

#include "core/hex_mesh.hpp"
#include "optimize/optimize_mesh.hpp"

namespace hxs {

struct MeshState {
  HexMesh mesh;
  BoundaryConstraints constraints;  ///< per vertex of mesh, against the input's surface model
  size_t memory_bytes() const;
};

enum class RemovalKind : uint8_t { Sheet = 0, Chord = 1 };

/// A base-complex sheet or chord to collapse, by its id in the state's structure (ids are
/// deterministic, so a recorded removal replays exactly).
struct Removal {
  RemovalKind kind = RemovalKind::Sheet;
  int32_t id = 0;
  /// Chords: which diagonal of the cross-section collapses, in the frame of the chord's first
  /// component: 0 merges block corners (n,0) and (0,n), 1 merges (0,0) and (n,n).
  int diagonal = 0;
};

}  // namespace hxs
