// SPDX-License-Identifier: BSD-3-Clause
// The viewing files read back with VTK's own legacy reader.
#include "structure/write_structure_polylines.hpp"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>

#include <cstdio>

#include "core/error.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

namespace hxs {
namespace {

vtkSmartPointer<vtkPolyData> read_back(const std::string& path) {
  vtkNew<vtkPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

TEST(WriteStructurePolylines, ParaViewReadsThem) {
  const HexMesh mesh = fixtures::star_torus(1, 6);
  const Structure s = extract_structure(mesh);
  const std::string dir = ::testing::TempDir();
  const std::string singular = dir + "/hxs_singular.vtk", wireframe = dir + "/hxs_wireframe.vtk";
  write_singular_edges_vtk(singular, mesh, s);
  write_base_complex_wireframe_vtk(wireframe, mesh, s);

  auto lines = read_back(singular);
  ASSERT_EQ(lines->GetNumberOfLines(), s.singularity.num_edges());
  vtkDataArray* valence = lines->GetCellData()->GetArray("valence");
  ASSERT_NE(valence, nullptr);
  for (int64_t e = 0; e < s.singularity.num_edges(); ++e) {
    EXPECT_EQ(valence->GetTuple1(e), s.singularity.edge(SingularEdgeId(e)).valence);
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    lines->GetLines()->GetCellAtId(e, n, ids);
    EXPECT_EQ(static_cast<size_t>(n), s.singularity.edge_vertices(SingularEdgeId(e)).size());
    EXPECT_EQ(ids[0], ids[n - 1]);  // closed loops repeat their first point
    const auto p = lines->GetPoint(ids[0]);
    const auto q = mesh.point(s.singularity.edge_vertices(SingularEdgeId(e))[0]);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(p[k], q[k]);
  }

  auto frame = read_back(wireframe);
  ASSERT_EQ(frame->GetNumberOfLines(), s.base_complex.num_edges());
  for (const char* name : {"valence", "singular_valence", "sheet", "boundary", "edge"})
    EXPECT_NE(frame->GetCellData()->GetArray(name), nullptr) << name;
  vtkDataArray* sheet = frame->GetCellData()->GetArray("sheet");
  for (int64_t b = 0; b < s.base_complex.num_edges(); ++b) EXPECT_EQ(sheet->GetTuple1(b), s.sheets.edge_sheet[b]);
  std::remove(singular.c_str());
  std::remove(wireframe.c_str());
}

TEST(WriteStructurePolylines, RefusesAnotherMeshAndBadFolders) {
  const HexMesh mesh = fixtures::star_prism(3, 1, 1);
  const Structure s = extract_structure(mesh);
  const HexMesh other = fixtures::star_prism(5, 1, 1);
  try {
    write_singular_edges_vtk(::testing::TempDir() + "/x.vtk", other, s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
  try {
    write_base_complex_wireframe_vtk("/nonexistent-folder/x.vtk", mesh, s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
  }
}

}  // namespace
}  // namespace hxs
