// SPDX-License-Identifier: BSD-3-Clause
// Block lattices as CGNS structured zones with 1-to-1 connections (see block_lattice_io.hpp).
#include <cgnslib.h>

#include <cstdlib>
#include <limits>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/block_lattice_io.hpp"
#include "core/io/cgns_hdf5_session.hpp"

namespace hxs {
namespace {

std::string zone_name(const BlockLatticeData& b, size_t index) {
  std::string n = b.name.empty() ? "block_" + std::to_string(index) : b.name;
  if (n.size() > 32) n.resize(32);
  for (char& c : n)
    if (c == '/') c = '_';
  return n;
}

}  // namespace

void write_block_lattices_cgns(const std::string& path, const HexMesh& mesh, const std::vector<BlockLatticeData>& blocks,
                               const std::vector<BlockConnectionData>& connections) {
  auto fail = [&](const std::string& what) -> void {
    const char* e = cg_get_error();
    throw Error(ErrorCode::Io, path + ": CGNS: cannot " + what + " (" + (e ? e : "") + ")");
  };
  for (const BlockLatticeData& b : blocks)
    if (static_cast<double>(b.vertices.size()) > static_cast<double>(std::numeric_limits<cgsize_t>::max()))
      throw Error(ErrorCode::Unsupported, path + ": a block too large for this CGNS library's 32-bit sizes");
  AtomicFileWriter temp(path);
  CgnsHdf5Session hdf5;
  if (cg_set_file_type(CG_FILE_HDF5) != CG_OK) fail("select HDF5 files");
  int fn = -1;
  if (cg_open(temp.temporary_path().c_str(), CG_MODE_WRITE, &fn) != CG_OK) {
    hdf5.close_files_left_open(temp.temporary_path());
    fail("create " + temp.temporary_path());
  }
  int B = 0;
  if (cg_base_write(fn, "hexstruct_blocks", 3, 3, &B) != CG_OK) {
    cg_close(fn);
    fail("write the base");
  }
  std::vector<std::string> names;
  for (size_t b = 0; b < blocks.size(); ++b) names.push_back(zone_name(blocks[b], b));
  for (size_t b = 0; b < blocks.size(); ++b) {
    const auto& d = blocks[b].dims;
    cgsize_t size[9] = {static_cast<cgsize_t>(d[0] + 1), static_cast<cgsize_t>(d[1] + 1), static_cast<cgsize_t>(d[2] + 1),
                        static_cast<cgsize_t>(d[0]), static_cast<cgsize_t>(d[1]), static_cast<cgsize_t>(d[2]), 0, 0, 0};
    int Z = 0, C = 0;
    if (cg_zone_write(fn, B, names[b].c_str(), size, CGNS_ENUMV(Structured), &Z) != CG_OK) {
      cg_close(fn);
      fail("write zone " + names[b]);
    }
    std::vector<double> c(blocks[b].vertices.size());
    const char* coord[3] = {"CoordinateX", "CoordinateY", "CoordinateZ"};
    for (int k = 0; k < 3; ++k) {
      for (size_t i = 0; i < c.size(); ++i) c[i] = mesh.point(VertexId(blocks[b].vertices[i]))[static_cast<size_t>(k)];
      if (cg_coord_write(fn, B, Z, CGNS_ENUMV(RealDouble), coord[k], c.data(), &C) != CG_OK) {
        cg_close(fn);
        fail("write coordinates of " + names[b]);
      }
    }
  }
  // Each connection on both zones (zone ids are 1-based in block order).
  for (size_t i = 0; i < connections.size(); ++i) {
    const BlockConnectionData& c = connections[i];
    for (int side = 0; side < 2; ++side) {
      const int other = 1 - side;
      cgsize_t range[6], donor[6];
      for (int k = 0; k < 3; ++k) {
        range[k] = static_cast<cgsize_t>(c.begin[static_cast<size_t>(side)][static_cast<size_t>(k)] + 1);
        range[k + 3] = static_cast<cgsize_t>(c.end[static_cast<size_t>(side)][static_cast<size_t>(k)] + 1);
        donor[k] = static_cast<cgsize_t>(c.begin[static_cast<size_t>(other)][static_cast<size_t>(k)] + 1);
        donor[k + 3] = static_cast<cgsize_t>(c.end[static_cast<size_t>(other)][static_cast<size_t>(k)] + 1);
      }
      int transform[3];
      if (side == 0) {
        for (int k = 0; k < 3; ++k) transform[k] = c.transform[static_cast<size_t>(k)];
      } else {  // the inverse signed permutation
        for (int k = 0; k < 3; ++k) {
          const int t = c.transform[static_cast<size_t>(k)];
          transform[std::abs(t) - 1] = (t > 0 ? 1 : -1) * (k + 1);
        }
      }
      const std::string name = "interface_" + std::to_string(i) + (side ? "b" : "a");
      int I = 0;
      const int Z = static_cast<int>(c.block[static_cast<size_t>(side)]) + 1;
      if (cg_1to1_write(fn, B, Z, name.c_str(), names[static_cast<size_t>(c.block[static_cast<size_t>(other)])].c_str(),
                        range, donor, transform, &I) != CG_OK) {
        cg_close(fn);
        fail("write connection " + name);
      }
    }
  }
  if (cg_close(fn) != CG_OK) fail("close the file");
  temp.commit_written_file();
}

}  // namespace hxs
