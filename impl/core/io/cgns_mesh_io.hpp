// SPDX-License-Identifier: BSD-3-Clause
// CGNS through the CGNS mid-level library (Debian libcgns-dev; HDF5 files). Built only when
// the library is found (HXS_HAVE_CGNS).
//
// Writing: one base ("hexstruct", 3-D), one unstructured zone; coordinates as RealDouble
// CoordinateX/Y/Z; hexes in their order, element h+1 being hex h: when every element block
// is one run of consecutive hexes, one HEXA_8 section per run (named after its block,
// "unblocked" for hexes in none); otherwise one "hexes" section and per block a
// ZoneSubRegion_t (3-D, CellCenter, PointList of its element numbers, named after it);
// per side set a QUAD_4 section of its faces (counter-clockwise seen from
// outside the owning hex) and a BC_t (BCTypeUserDefined, FaceCenter, PointRange over those
// face elements); per node set a BC_t at Vertex with a PointList.
//
// Reading: the first unstructured zone of the first base: coordinates, HEXA_8 sections
// (hexes in section order; each section becomes an element block, ids 1, 2, ... in section
// order, named after the section, unless the zone has cell ZoneSubRegion_t nodes, which then
// are the blocks, ids 1, 2, ... in their order; other element types are skipped with a
// note), BCs at Vertex → node sets, BCs over QUAD_4
// face elements → side sets (each face must be a face of a hex), ids 1, 2, ... in BC order.
// Files that are not CGNS, truncated, or whose counts or ids do not fit throw
// Error(Format, "file: CGNS: problem"). Structured zones are not read (Error(Unsupported)).
#pragma once
#include <string>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

ReadResult read_cgns(const std::string& file, std::string_view bytes);
void write_cgns(const std::string& path, const HexMesh& mesh, const MeshSets& sets);

}  // namespace hxs
