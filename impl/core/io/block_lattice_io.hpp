// SPDX-License-Identifier: BSD-3-Clause
// Writing block lattices (structured blocks of a hex mesh, e.g. its base-complex components)
// as multi-block files for structured-grid tools and multi-block solvers:
//   .vtm   a VTK XML multiblock file plus one .vts structured grid per block in the folder
//          "<OUT without .vtm>_blocks/" (ASCII; point data vertex_id, cell data hex_id, both
//          Int64, the mesh's ids); ParaView and vtkXMLMultiBlockDataReader open it. Block
//          interfaces are not representable there and are not written.
//   .cgns  one structured zone per block (needs libcgns) with its coordinates, and every
//          interface as a 1-to-1 connection on both zones (cg_1to1_write: vertex ranges and
//          the index transform), as multi-block CFD solvers read them.
// Every file is written atomically.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"

namespace hxs {

struct BlockLatticeData {
  std::string name;
  std::array<int64_t, 3> dims{};   ///< hexes along i, j, k (each >= 1)
  std::vector<int64_t> vertices;   ///< (ni+1)(nj+1)(nk+1) mesh vertex ids, i fastest
  std::vector<int64_t> hexes;      ///< ni·nj·nk mesh hex ids, i fastest
};

/// A shared face between blocks a = block[0] and b = block[1], in the CGNS 1-to-1
/// convention: 0-based vertex index ranges (inclusive) on each, and the transform
/// (a's axis d runs along b's axis |t[d]| - 1, sign = direction).
struct BlockConnectionData {
  std::array<int64_t, 2> block{};
  std::array<std::array<int64_t, 3>, 2> begin{};
  std::array<std::array<int64_t, 3>, 2> end{};
  std::array<int32_t, 3> transform{};
};

/// By extension (.vtm or .cgns). Error(InvalidArgument) for another extension, sizes that do
/// not match dims or ids out of range; Error(Unsupported) for .cgns without libcgns;
/// Error(Io) on write failures.
void write_block_lattices(const std::string& path, const HexMesh& mesh, const std::vector<BlockLatticeData>& blocks,
                          const std::vector<BlockConnectionData>& connections);

#if HXS_HAVE_CGNS
/// The .cgns writer (cgns_block_lattice_io.cpp).
void write_block_lattices_cgns(const std::string& path, const HexMesh& mesh, const std::vector<BlockLatticeData>& blocks,
                               const std::vector<BlockConnectionData>& connections);
#endif

}  // namespace hxs
