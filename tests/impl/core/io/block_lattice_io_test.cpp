// SPDX-License-Identifier: BSD-3-Clause
// Block lattice files read back by what we did not write: VTK's vtkXMLMultiBlockDataReader
// (.vtm + .vts) and, for CGNS, vtkCGNSReader and the CGNS library's own 1-to-1 reader.
#include "core/io/block_lattice_io.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

#if HXS_HAVE_CGNS
#include <cgnslib.h>
#endif
#if HXS_HAVE_VTK
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>
#endif
#if HXS_TEST_VTK_SOLVER_READERS
#include <vtkCGNSReader.h>
#endif

namespace hxs {
namespace {

// grid(4,2,2): vertex (i,j,k) = i + 5(j + 3k), hex (i,j,k) = i + 4(j + 2k). Block 0 holds
// i < 2 in grid order; block 1 holds i >= 2 with its own i axis reversed (i = 4 - i').
void two_blocks(std::vector<BlockLatticeData>& blocks, std::vector<BlockConnectionData>& connections) {
  blocks.assign(2, {});
  for (int b = 0; b < 2; ++b) {
    blocks[static_cast<size_t>(b)].name = "component_" + std::to_string(b);
    blocks[static_cast<size_t>(b)].dims = {2, 2, 2};
    for (int k = 0; k <= 2; ++k)
      for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 2; ++i) blocks[static_cast<size_t>(b)].vertices.push_back((b ? 4 - i : i) + 5 * (j + 3 * k));
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) blocks[static_cast<size_t>(b)].hexes.push_back((b ? 3 - i : i) + 4 * (j + 2 * k));
  }
  BlockConnectionData c;
  c.block = {0, 1};
  c.begin = {{{2, 0, 0}, {2, 0, 0}}};
  c.end = {{{2, 2, 2}, {2, 2, 2}}};
  c.transform = {-1, 2, 3};
  connections = {c};
}

TEST(BlockLatticeIo, BadInputIsRefused) {
  const HexMesh mesh = fixtures::grid(4, 2, 2);
  std::vector<BlockLatticeData> blocks;
  std::vector<BlockConnectionData> connections;
  two_blocks(blocks, connections);
  io_test::ScratchDir dir;
  EXPECT_THROW(write_block_lattices(dir.file("x.vtk"), mesh, blocks, connections), Error);
  blocks[1].vertices[3] = 999;
  EXPECT_THROW(write_block_lattices(dir.file("x.vtm"), mesh, blocks, connections), Error);
}

#if HXS_HAVE_VTK
TEST(BlockLatticeIo, VtmOpensInVtk) {
  const HexMesh mesh = fixtures::grid(4, 2, 2);
  std::vector<BlockLatticeData> blocks;
  std::vector<BlockConnectionData> connections;
  two_blocks(blocks, connections);
  io_test::ScratchDir dir;
  write_block_lattices(dir.file("b.vtm"), mesh, blocks, connections);
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(dir.file("b.vtm").c_str());
  reader->Update();
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  ASSERT_NE(mb, nullptr);
  ASSERT_EQ(mb->GetNumberOfBlocks(), 2u);
  for (unsigned b = 0; b < 2; ++b) {
    auto* g = vtkStructuredGrid::SafeDownCast(mb->GetBlock(b));
    ASSERT_NE(g, nullptr);
    int dims[3];
    g->GetDimensions(dims);
    EXPECT_EQ(dims[0], 3);
    EXPECT_EQ(g->GetNumberOfCells(), 8);
    double p[3];
    g->GetPoint(0, p);
    EXPECT_EQ(p[0], b ? 4.0 : 0.0);  // block 1's lattice origin is the grid's x = 4 end
    vtkDataArray* hex = g->GetCellData()->GetArray("hex_id");
    ASSERT_NE(hex, nullptr);
    EXPECT_EQ(hex->GetComponent(0, 0), b ? 3.0 : 0.0);
  }
}
#endif

#if HXS_HAVE_CGNS
TEST(BlockLatticeIo, CgnsZonesAndOneToOneConnections) {
  const HexMesh mesh = fixtures::grid(4, 2, 2);
  std::vector<BlockLatticeData> blocks;
  std::vector<BlockConnectionData> connections;
  two_blocks(blocks, connections);
  io_test::ScratchDir dir;
  write_block_lattices(dir.file("b.cgns"), mesh, blocks, connections);
  int fn = -1, nzones = 0, n = 0;
  ASSERT_EQ(cg_open(dir.file("b.cgns").c_str(), CG_MODE_READ, &fn), CG_OK);
  ASSERT_EQ(cg_nzones(fn, 1, &nzones), CG_OK);
  EXPECT_EQ(nzones, 2);
  ASSERT_EQ(cg_n1to1(fn, 1, 2, &n), CG_OK);
  ASSERT_EQ(n, 1);
  char name[33], donor[33];
  cgsize_t range[6], donor_range[6];
  int transform[3];
  ASSERT_EQ(cg_1to1_read(fn, 1, 2, 1, name, donor, range, donor_range, transform), CG_OK);
  EXPECT_EQ(std::string(donor), "component_0");
  EXPECT_EQ(transform[0], -1);
  EXPECT_EQ(range[0], 3);  // 1-based i = 3 on both
  EXPECT_EQ(donor_range[3], 3);
  cg_close(fn);
#if HXS_TEST_VTK_SOLVER_READERS
  vtkNew<vtkCGNSReader> reader;
  reader->SetFileName(dir.file("b.cgns").c_str());
  reader->Update();
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(mb, nullptr);
  int64_t cells = 0;
  for (unsigned i = 0; i < mb->GetNumberOfBlocks(); ++i) {
    auto* base = vtkMultiBlockDataSet::SafeDownCast(mb->GetBlock(i));
    if (!base) continue;
    for (unsigned z = 0; z < base->GetNumberOfBlocks(); ++z)
      if (auto* g = vtkStructuredGrid::SafeDownCast(base->GetBlock(z))) cells += g->GetNumberOfCells();
  }
  EXPECT_EQ(cells, 16);
#endif
}
#endif

}  // namespace
}  // namespace hxs
