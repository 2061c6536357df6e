// SPDX-License-Identifier: BSD-3-Clause
// CGNS round trips, and the written files read by VTK's own vtkCGNSReader (which we did not
// write) when the VTK IOCGNSReader module is there.
#include "core/io/cgns_mesh_io.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

#if HXS_TEST_VTK_SOLVER_READERS
#include <vtkCGNSReader.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#endif

namespace hxs {
namespace {

using io_test::ScratchDir;
using io_test::shared;

TEST(CgnsIo, RoundTripWithoutBlocksKeepsTheMeshExactly) {
  ScratchDir dir;
  const ReadResult a = read_hex_mesh(shared("hex/mfem/unstructured_hex.v22.msh"));
  write_hex_mesh(dir.file("m.cgns"), a.mesh, {});
  EXPECT_EQ(detect_mesh_format(dir.file("m.cgns")), MeshFormat::Cgns);
  const ReadResult b = read_hex_mesh(dir.file("m.cgns"));
  io_test::expect_same_mesh(a.mesh, b.mesh, "cgns");
  EXPECT_TRUE(b.sets.empty());
}

TEST(CgnsIo, BlocksAndBoundaryConditionsComeBack) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.1);
  WriteOptions o;
  o.sets.element_blocks = {{1, "solid", {0, 1, 2, 3, 4, 5}}, {2, "fluid", {6, 7, 8, 9, 10, 11}}};
  SideSet inlet{1, "inlet", {}};
  for (const HexFace& f : boundary_faces(mesh))
    if (f.face == 0) inlet.sides.push_back(f);
  o.sets.side_sets = {inlet};
  o.sets.node_sets = {{1, "corner", {0}}};
  write_hex_mesh(dir.file("b.cgns"), mesh, o);
  const ReadResult r = read_hex_mesh(dir.file("b.cgns"));
  io_test::expect_same_mesh(mesh, r.mesh, "blocks are contiguous here, so the order is kept");
  ASSERT_EQ(r.sets.element_blocks.size(), 2u);
  EXPECT_EQ(r.sets.element_blocks[1].name, "fluid");
  EXPECT_EQ(r.sets.element_blocks[1].hexes, o.sets.element_blocks[1].hexes);
  ASSERT_EQ(r.sets.side_sets.size(), 1u);
  EXPECT_EQ(r.sets.side_sets[0].name, "inlet");
  EXPECT_EQ(r.sets.side_sets[0].sides, inlet.sides);
  ASSERT_EQ(r.sets.node_sets.size(), 1u);
  EXPECT_EQ(r.sets.node_sets[0].vertices, std::vector<int64_t>{0});
}

TEST(CgnsIo, GarbageAndTruncatedFilesAreFormatErrors) {
  ScratchDir dir;
  write_hex_mesh(dir.file("good.cgns"), fixtures::grid(2, 2, 2), {});
  const std::string good = io_test::slurp(dir.file("good.cgns"));
  for (const size_t cut : {size_t(0), size_t(5), size_t(600), good.size() / 2}) {
    io_test::spit(dir.file("cut.cgns"), good.substr(0, cut));
    try {
      read_hex_mesh(dir.file("cut.cgns"));
      ADD_FAILURE() << "cut at " << cut << " read";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Format) << cut << ": " << e.what();
    }
  }
}

#if HXS_TEST_VTK_SOLVER_READERS
TEST(CgnsIo, VtkCgnsReaderReadsWhatWeWrite) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.1);
  write_hex_mesh(dir.file("v.cgns"), mesh, {});
  vtkNew<vtkCGNSReader> reader;
  reader->SetFileName(dir.file("v.cgns").c_str());
  reader->Update();
  int64_t hexes = 0, points = 0;
  vtkSmartPointer<vtkDataObjectTreeIterator> it = vtkSmartPointer<vtkDataObjectTreeIterator>::New();
  it->SetDataSet(vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0)));
  it->VisitOnlyLeavesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (!grid) continue;
    points += grid->GetNumberOfPoints();
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      if (grid->GetCellType(c) == VTK_HEXAHEDRON) ++hexes;
  }
  EXPECT_EQ(hexes, mesh.num_hexes());
  EXPECT_EQ(points, mesh.num_vertices());
}
#endif

}  // namespace
}  // namespace hxs
