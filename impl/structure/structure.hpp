// SPDX-License-Identifier: BSD-3-Clause
// Everything hexstruct knows about a mesh's global structure: its singularity graph, its
// base-complex (with every component's block parameterisation) and the base-complex sheets
// and chords. Built by extract_structure(); self-contained (it keeps no reference to the mesh).
#pragma once
#include <cstddef>
#include <cstdint>

#include "structure/base_complex.hpp"
#include "structure/base_complex_chords.hpp"
#include "structure/base_complex_sheets.hpp"
#include "structure/singularity_graph.hpp"

namespace hxs {

struct Structure {
  int64_t num_vertices = 0;  ///< of the mesh it was extracted from
  int64_t num_hexes = 0;
  SingularityGraph singularity;
  BaseComplex base_complex;
  BaseComplexSheets sheets;
  BaseComplexChords chords;

  size_t memory_bytes() const;
};

}  // namespace hxs
