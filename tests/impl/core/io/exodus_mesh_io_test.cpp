// SPDX-License-Identifier: BSD-3-Clause
// Exodus II round trips, and the written files read by VTK's own vtkExodusIIReader (which we
// did not write) when the VTK IOExodus module is there.
#include "core/io/exodus_mesh_io.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

#if HXS_TEST_VTK_SOLVER_READERS
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkExodusIIReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#endif

namespace hxs {
namespace {

using io_test::ScratchDir;
using io_test::shared;

TEST(ExodusIo, SideNumberingMatchesTheHex8Convention) {
  // Exodus HEX8 side s has these 1-based nodes (Exodus II manual, side set node ordering).
  const int exodus_nodes[6][4] = {{1, 2, 6, 5}, {2, 3, 7, 6}, {3, 4, 8, 7}, {1, 5, 8, 4}, {1, 4, 3, 2}, {5, 6, 7, 8}};
  for (int side = 1; side <= 6; ++side) {
    const int face = face_of_exodus_side(side);
    ASSERT_GE(face, 0);
    EXPECT_EQ(exodus_side_of_face(face), side);
    std::vector<int> ours, theirs;
    for (int k = 0; k < 4; ++k) {
      ours.push_back(hex_ref::kFaceCorners[static_cast<size_t>(face)][static_cast<size_t>(k)] + 1);
      theirs.push_back(exodus_nodes[side - 1][k]);
    }
    // Same cycle (orientation included), any start.
    bool same = false;
    for (int r = 0; r < 4 && !same; ++r) {
      std::rotate(ours.begin(), ours.begin() + 1, ours.end());
      same = ours == theirs;
    }
    EXPECT_TRUE(same) << "side " << side;
  }
  EXPECT_EQ(face_of_exodus_side(0), -1);
  EXPECT_EQ(face_of_exodus_side(7), -1);
}

MeshSets sets_of(const HexMesh& mesh) {
  MeshSets s;
  // Blocks not contiguous in hex order, so the number map matters.
  std::vector<int64_t> even, odd;
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) (h % 2 ? odd : even).push_back(h);
  s.element_blocks = {{10, "odd", odd}, {20, "even", even}};
  SideSet bottom{4, "bottom", {}};
  for (const HexFace& f : boundary_faces(mesh))
    if (f.face == 4) bottom.sides.push_back(f);
  s.side_sets = {bottom};
  s.node_sets = {{7, "first", {0, 1, 2}}};
  return s;
}

TEST(ExodusIo, RoundTripKeepsMeshOrderSetsAndVariables) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.2);
  WriteOptions o;
  o.sets = sets_of(mesh);
  DataArray q{"quality", true, 1, {}};
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) q.values.push_back(0.5 + 0.01 * static_cast<double>(h));
  DataArray u{"u", false, 1, {}};
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) u.values.push_back(mesh.point(VertexId(v))[0]);
  o.arrays = {q, u};
  write_hex_mesh(dir.file("m.exo"), mesh, o);
  EXPECT_EQ(detect_mesh_format(dir.file("m.exo")), MeshFormat::Exodus);
  const ReadResult r = read_hex_mesh(dir.file("m.exo"));
  io_test::expect_same_mesh(mesh, r.mesh, "exodus");
  ASSERT_EQ(r.sets.element_blocks.size(), 2u);
  EXPECT_EQ(r.sets.element_blocks[0].id, 10);
  EXPECT_EQ(r.sets.element_blocks[0].name, "odd");
  EXPECT_EQ(r.sets.element_blocks[0].hexes, o.sets.element_blocks[0].hexes);
  EXPECT_EQ(r.sets.element_blocks[1].hexes, o.sets.element_blocks[1].hexes);
  ASSERT_EQ(r.sets.side_sets.size(), 1u);
  EXPECT_EQ(r.sets.side_sets[0].name, "bottom");
  EXPECT_EQ(r.sets.side_sets[0].sides.size(), o.sets.side_sets[0].sides.size());
  for (const HexFace& f : r.sets.side_sets[0].sides) EXPECT_EQ(f.face, 4);
  ASSERT_EQ(r.sets.node_sets.size(), 1u);
  EXPECT_EQ(r.sets.node_sets[0].vertices, (std::vector<int64_t>{0, 1, 2}));
  ASSERT_EQ(r.arrays.size(), 2u);
  EXPECT_EQ(r.arrays[0].name, "quality");
  EXPECT_EQ(r.arrays[0].values, q.values);
  EXPECT_EQ(r.arrays[1].values, u.values);
}

TEST(ExodusIo, SharedMeshRoundTripsWithComponentLikeBlocks) {
  ScratchDir dir;
  const ReadResult a = read_hex_mesh(shared("hex/pz_hexalab_copies/knob.mesh"));
  WriteOptions o;
  o.sets = a.sets;
  std::vector<int64_t> labels;
  for (int64_t h = 0; h < a.mesh.num_hexes(); ++h) labels.push_back(h % 3);
  o.sets.element_blocks = blocks_from_labels(a.mesh, labels, 1, "part_");
  write_hex_mesh(dir.file("knob.e"), a.mesh, o);
  const ReadResult b = read_hex_mesh(dir.file("knob.e"));
  io_test::expect_same_mesh(a.mesh, b.mesh, "knob");
  EXPECT_EQ(b.sets.element_blocks.size(), 3u);
  ASSERT_EQ(b.sets.side_sets.size(), a.sets.side_sets.size());
  for (size_t i = 0; i < a.sets.side_sets.size(); ++i)
    EXPECT_EQ(b.sets.side_sets[i].sides.size(), a.sets.side_sets[i].sides.size());
}

TEST(ExodusIo, GarbageAndTruncatedFilesAreFormatErrors) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 2, 2);
  WriteOptions o;
  o.sets = sets_of(mesh);
  write_hex_mesh(dir.file("good.exo"), mesh, o);
  const std::string good = io_test::slurp(dir.file("good.exo"));
  for (const size_t cut : {size_t(0), size_t(3), size_t(100), good.size() / 2, good.size() - 8}) {
    io_test::spit(dir.file("cut.exo"), good.substr(0, cut));
    try {
      read_hex_mesh(dir.file("cut.exo"));
      ADD_FAILURE() << "cut at " << cut << " read";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Format) << cut << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("cut.exo"), std::string::npos);
    }
  }
  io_test::spit(dir.file("text.exo"), "this is not netcdf at all\n");
  EXPECT_THROW(read_hex_mesh(dir.file("text.exo")), Error);
}

#if HXS_TEST_VTK_SOLVER_READERS
TEST(ExodusIo, VtkExodusReaderReadsWhatWeWrite) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.2);
  WriteOptions o;
  o.sets = sets_of(mesh);
  DataArray q{"quality", true, 1, {}};
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) q.values.push_back(static_cast<double>(h));
  o.arrays = {q};
  write_hex_mesh(dir.file("v.exo"), mesh, o);
  vtkNew<vtkExodusIIReader> reader;
  reader->SetFileName(dir.file("v.exo").c_str());
  reader->UpdateInformation();
  EXPECT_EQ(reader->GetNumberOfObjects(vtkExodusIIReader::ELEM_BLOCK), 2);
  EXPECT_EQ(reader->GetNumberOfObjects(vtkExodusIIReader::SIDE_SET), 1);
  EXPECT_EQ(reader->GetNumberOfObjects(vtkExodusIIReader::NODE_SET), 1);
  EXPECT_EQ(std::string(reader->GetObjectName(vtkExodusIIReader::ELEM_BLOCK, 0)).find("odd"), 0u);
  EXPECT_EQ(reader->GetObjectId(vtkExodusIIReader::SIDE_SET, 0), 4);
  reader->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK_ELEM_CONN, 1);
  reader->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
  reader->SetAllArrayStatus(vtkExodusIIReader::SIDE_SET_CONN, 1);
  reader->Update();
  vtkMultiBlockDataSet* out = reader->GetOutput();
  int64_t hexes = 0, side_quads = 0;
  double quality_sum = 0;
  vtkSmartPointer<vtkDataObjectTreeIterator> it = vtkSmartPointer<vtkDataObjectTreeIterator>::New();
  it->SetDataSet(out);
  it->VisitOnlyLeavesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(it->GetCurrentDataObject());
    if (!grid) continue;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
      if (grid->GetCellType(c) == VTK_HEXAHEDRON) ++hexes;
      if (grid->GetCellType(c) == VTK_QUAD) ++side_quads;
    }
    if (vtkDataArray* a = grid->GetCellData()->GetArray("quality"))
      for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c) quality_sum += a->GetComponent(c, 0);
  }
  EXPECT_EQ(hexes, mesh.num_hexes());
  EXPECT_EQ(side_quads, 6);  // the bottom of a 3x2 grid
  EXPECT_DOUBLE_EQ(quality_sum, 66.0);  // 0 + 1 + ... + 11
}
#endif

}  // namespace
}  // namespace hxs
