// SPDX-License-Identifier: BSD-3-Clause
// Gmsh .msh ASCII, versions 2.2 and 4.1 (Gmsh reference manual, "MSH file format"). Hand-written,
// strict and bounded like the other text readers: $MeshFormat, $PhysicalNames, $Entities
// (4.1), $Nodes, $Elements; other sections ($Periodic, $NodeData, ...) are skipped to their
// $End line with a note. Node tags may be sparse; 8-node hexahedra (type 5, the
// VTK_HEXAHEDRON corner order) become the mesh in element tag order; other element types are
// skipped and counted.
// Physical groups become sets: physical volumes → element blocks (a hex in several physical
// volumes joins the first, with a note), physical surfaces on 4-node quads → side sets (each
// quad must be a face of a hex), physical points and curves → node sets (their nodes).
// Names come from $PhysicalNames. Binary files and version 4.0 throw Error(Unsupported).
//
// Writing: 4.1 (one volume entity per element block plus one for unblocked hexes, one surface
// entity per side set, one point entity per node set holding its nodes as point elements)
// or 2.2 (physical tag first, elementary tag second). Hexes are elements 1..#hexes.
#pragma once
#include <string>
#include <string_view>

#include "core/io/mesh_io_types.hpp"

namespace hxs {

ReadResult read_gmsh(const std::string& file, std::string_view bytes);
void write_gmsh(const std::string& path, const HexMesh& mesh, const MeshSets& sets, int version);

}  // namespace hxs
