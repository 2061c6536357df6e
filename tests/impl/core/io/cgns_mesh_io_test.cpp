// SPDX-License-Identifier: BSD-3-Clause
// CGNS round trips, and the written files read by VTK's own vtkCGNSReader (which we did not
// write) when the VTK IOCGNSReader module is there.
#include "core/io/cgns_mesh_io.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

#if HXS_TEST_HDF5
#include <hdf5.h>
#endif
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

TEST(CgnsIo, InterleavedAndReorderedBlocksKeepTheHexOrder) {
  // Component ids as blocks interleave in hex order; CGNS used to write block by block, so
  // hex h came back under another number and every hex-indexed array with it.
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.1);
  const std::vector<std::vector<ElementBlock>> cases = {
      {{1, "even", {0, 2, 4, 6, 8, 10}}, {2, "odd", {1, 3, 5, 7, 9}}},  // hex 11 in none
      {{4, "late", {6, 7, 8, 9, 10, 11}}, {9, "early", {0, 1, 2, 3, 4, 5}}},
  };
  for (const std::vector<ElementBlock>& blocks : cases) {
    ScratchDir dir;
    WriteOptions o;
    o.sets.element_blocks = blocks;
    write_hex_mesh(dir.file("i.cgns"), mesh, o);
    const ReadResult r = read_hex_mesh(dir.file("i.cgns"));
    io_test::expect_same_mesh(mesh, r.mesh, blocks[0].name);
    ASSERT_EQ(r.sets.element_blocks.size(), blocks.size());
    for (const ElementBlock& want : blocks) {
      const auto got = std::find_if(r.sets.element_blocks.begin(), r.sets.element_blocks.end(),
                                    [&](const ElementBlock& b) { return b.name == want.name; });
      ASSERT_NE(got, r.sets.element_blocks.end()) << want.name;
      EXPECT_EQ(got->hexes, want.hexes) << want.name;
    }
  }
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

int64_t open_descriptors() {
  int64_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

/// Corrupt copies of a written file, some of which fail inside cg_open itself (where libcgns
/// used to leave the HDF5 file open) and some later.
std::vector<std::string> corrupt_copies(ScratchDir& dir) {
  write_hex_mesh(dir.file("good.cgns"), read_hex_mesh(shared("hex/mfem/unstructured_hex.v22.msh")).mesh, {});
  const std::string good = io_test::slurp(dir.file("good.cgns"));
  std::vector<std::string> paths;
  for (const size_t from : {size_t(2000), size_t(800), size_t(4000), good.size() / 3}) {
    std::string bad = good;
    for (size_t i = from; i < std::min(bad.size(), from + 4000); ++i) bad[i] = static_cast<char>(bad[i] ^ 0x5a);
    paths.push_back(dir.file("bad" + std::to_string(from) + ".cgns"));
    io_test::spit(paths.back(), bad);
  }
  return paths;
}

TEST(CgnsIo, CorruptFilesPrintNothingAndLeaveNoFileOpen) {
  ScratchDir dir;
  const std::vector<std::string> bad = corrupt_copies(dir);
  const std::string captured = dir.file("stderr.txt");
  for (const std::string& path : bad) {
    const int64_t before = open_descriptors();
    // stderr goes to a file during the read: a library must not write there.
    fflush(stderr);
    const int saved = dup(2);
    const int sink = open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ASSERT_GE(sink, 0);
    dup2(sink, 2);
    close(sink);
    bool failed = false;
    try {
      read_hex_mesh(path);
    } catch (const Error& e) {
      failed = true;
      EXPECT_EQ(e.code(), ErrorCode::Format) << path << ": " << e.what();
    }
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    EXPECT_TRUE(failed) << path;
    EXPECT_EQ(io_test::slurp(captured), "") << path;
    EXPECT_EQ(open_descriptors(), before) << path << ": the failed read left a file open";
#if HXS_TEST_HDF5
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << path;
#endif
  }
}

#if HXS_TEST_HDF5
herr_t count_reports(hid_t, void* data) {
  ++*static_cast<int*>(data);
  return 0;
}

TEST(CgnsIo, TheCallersHdf5ErrorHandlerSurvivesReadsAndWrites) {
  // libcgns switches HDF5's error printing off for the whole process; a solver that uses
  // HDF5 itself must find its own handler in place after our calls.
  ScratchDir dir;
  int reports = 0;
  H5E_auto2_t before_function = nullptr;
  void* before_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &before_function, &before_data);
  H5Eset_auto2(H5E_DEFAULT, count_reports, &reports);
  const std::vector<std::string> bad = corrupt_copies(dir);
  read_hex_mesh(dir.file("good.cgns"));
  for (const std::string& path : bad) EXPECT_THROW(read_hex_mesh(path), Error);
  H5E_auto2_t function = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &function, &data);
  EXPECT_EQ(function, &count_reports);
  EXPECT_EQ(data, &reports);
  EXPECT_EQ(reports, 0) << "our handler saw HDF5 errors raised inside the CGNS reader";
  H5Eset_auto2(H5E_DEFAULT, before_function, before_data);
}
#endif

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
