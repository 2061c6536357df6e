// SPDX-License-Identifier: BSD-3-Clause
// VTU (our reader, VTK's writer), and VTK itself as the oracle for the hand-written legacy reader and
// writer: files we write are read by vtkUnstructuredGridReader, files VTK writes (4.2 and
// 5.1 layouts, ASCII and binary) are read by us, and nothing may differ.
#include "core/io/vtk_unstructured_grid_io.hpp"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/io/unstructured_cell_types.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::expect_same_mesh;
using io_test::has_note;
using io_test::ScratchDir;
using io_test::shared;
using io_test::test_data;

std::vector<DataArray> sample_arrays(const HexMesh& mesh) {
  DataArray quality{"scaled jacobian", true, 1, {}};
  DataArray frame{"frame", true, 3, {}};
  DataArray height{"height", false, 1, {}};
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    quality.values.push_back(1.0 / (3.0 + static_cast<double>(h)));
    for (int k = 0; k < 3; ++k) frame.values.push_back(std::sin(static_cast<double>(3 * h + k)));
  }
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) height.values.push_back(mesh.point(VertexId(v))[2] / 7.0);
  return {quality, frame, height};
}

// A VTK grid with the mesh's hexes, plus a quad and a tetra to be skipped, and arrays of
// several VTK types.
vtkSmartPointer<vtkUnstructuredGrid> vtk_grid(const HexMesh& mesh) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    const auto p = mesh.point(VertexId(v));
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  grid->SetPoints(points);
  vtkIdType quad[4] = {0, 1, 2, 3};
  grid->InsertNextCell(VTK_QUAD, 4, quad);
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    vtkIdType ids[8];
    for (int k = 0; k < 8; ++k) ids[k] = mesh.hex_vertex(HexId(h), k).value();
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, ids);
  }
  vtkIdType tet[4] = {0, 1, 3, 4};
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  vtkNew<vtkIntArray> material;
  material->SetName("material id");
  vtkNew<vtkFloatArray> density;
  density->SetName("density");
  density->SetNumberOfComponents(2);
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    material->InsertNextValue(static_cast<int>(100 + c));
    density->InsertNextTuple2(0.25 * static_cast<double>(c), -0.5);
  }
  grid->GetCellData()->AddArray(material);
  grid->GetCellData()->AddArray(density);
  vtkNew<vtkDoubleArray> temperature;
  temperature->SetName("temperature");
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) temperature->InsertNextValue(std::cos(static_cast<double>(v)) * 1e-7);
  grid->GetPointData()->SetScalars(temperature);
  return grid;
}

void expect_vtk_arrays_kept(const ReadResult& r, vtkUnstructuredGrid* grid, const std::string& what) {
  const DataArray* material = nullptr;
  const DataArray* density = nullptr;
  const DataArray* temperature = nullptr;
  for (const DataArray& a : r.arrays) {
    if (a.name == "material id") material = &a;
    if (a.name == "density") density = &a;
    if (a.name == "temperature") temperature = &a;
  }
  ASSERT_TRUE(material && density && temperature) << what;
  const int64_t nh = r.mesh.num_hexes();
  ASSERT_EQ(static_cast<int64_t>(material->values.size()), nh) << what;
  ASSERT_EQ(density->components, 2);
  for (int64_t h = 0; h < nh; ++h) {
    // Cell 0 is the quad: hex h was cell h + 1.
    EXPECT_EQ(material->values[static_cast<size_t>(h)], 101 + h) << what;
    EXPECT_EQ(density->values[static_cast<size_t>(2 * h)], 0.25 * static_cast<double>(h + 1)) << what;
  }
  vtkDataArray* t = grid->GetPointData()->GetArray("temperature");
  ASSERT_EQ(static_cast<vtkIdType>(temperature->values.size()), t->GetNumberOfTuples());
  for (vtkIdType v = 0; v < t->GetNumberOfTuples(); ++v)
    EXPECT_EQ(temperature->values[static_cast<size_t>(v)], t->GetComponent(v, 0)) << what;
}

TEST(VtkOracle, LegacyFilesWrittenByVtkReadTheSame) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.25, 3);
  const auto grid = vtk_grid(mesh);
  for (const int version : {42, 51}) {
    for (const bool binary : {false, true}) {
      const std::string path = dir.file("vtk" + std::to_string(version) + (binary ? "b" : "a") + ".vtk");
      vtkNew<vtkUnstructuredGridWriter> writer;
      writer->SetFileName(path.c_str());
      writer->SetInputData(grid);
      writer->SetFileVersion(version);
      if (binary) writer->SetFileTypeToBinary();
      ASSERT_EQ(writer->Write(), 1);
      // VTK's ASCII writer rounds values, so the reference is what VTK reads back from the file.
      vtkNew<vtkUnstructuredGridReader> reader;
      reader->SetFileName(path.c_str());
      reader->Update();
      vtkUnstructuredGrid* reference = reader->GetOutput();
      ASSERT_EQ(reference->GetNumberOfCells(), grid->GetNumberOfCells());
      const ReadResult r = read_hex_mesh(path);
      ASSERT_EQ(r.mesh.num_vertices(), reference->GetNumberOfPoints());
      for (vtkIdType v = 0; v < reference->GetNumberOfPoints(); ++v) {
        double p[3];
        reference->GetPoint(v, p);
        for (int k = 0; k < 3; ++k) ASSERT_EQ(r.mesh.point(VertexId(v))[static_cast<size_t>(k)], p[k]) << path;
      }
      if (binary) expect_same_mesh(mesh, r.mesh, path);
      EXPECT_EQ(r.mesh.hexes(), mesh.hexes()) << path;
      EXPECT_TRUE(has_note(r, "skipped 1 cells of type 9 (quad)")) << path;
      EXPECT_TRUE(has_note(r, "skipped 1 cells of type 10 (tetra)")) << path;
      expect_vtk_arrays_kept(r, reference, path);
    }
  }
}

TEST(VtkOracle, LegacyFilesWeWriteReadTheSameInVtk) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 3, 2, 0.3, 11);
  WriteOptions w;
  w.arrays = sample_arrays(mesh);
  for (const bool binary : {false, true}) {
    w.binary = binary;
    const std::string path = dir.file(binary ? "ours_b.vtk" : "ours_a.vtk");
    write_hex_mesh(path, mesh, w);
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->ReadAllScalarsOn();
    reader->ReadAllFieldsOn();
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_EQ(grid->GetNumberOfPoints(), mesh.num_vertices()) << path;
    ASSERT_EQ(grid->GetNumberOfCells(), mesh.num_hexes()) << path;
    for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
      double p[3];
      grid->GetPoint(v, p);
      const auto q = mesh.point(VertexId(v));
      for (int k = 0; k < 3; ++k) ASSERT_EQ(p[k], q[static_cast<size_t>(k)]) << path << " vertex " << v;
    }
    vtkNew<vtkIdList> ids;
    for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
      ASSERT_EQ(grid->GetCellType(h), VTK_HEXAHEDRON);
      grid->GetCellPoints(h, ids);
      ASSERT_EQ(ids->GetNumberOfIds(), 8);
      for (int k = 0; k < 8; ++k) EXPECT_EQ(ids->GetId(k), mesh.hex_vertex(HexId(h), k).value());
    }
    for (const DataArray& a : w.arrays) {
      vtkDataArray* got = a.on_cells ? grid->GetCellData()->GetArray(a.name.c_str())
                                     : grid->GetPointData()->GetArray(a.name.c_str());
      ASSERT_NE(got, nullptr) << path << ": " << a.name;
      ASSERT_EQ(got->GetNumberOfComponents(), a.components);
      for (size_t i = 0; i < a.values.size(); ++i)
        EXPECT_EQ(got->GetComponent(static_cast<vtkIdType>(i) / a.components, static_cast<int>(i) % a.components),
                  a.values[i])
            << a.name;
    }
  }
}

TEST(Vtu, RoundTripIsExactWithArrays) {
  ScratchDir dir;
  const ReadResult real = read_hex_mesh(shared("hex/openvolumemesh/Cylinder.ovm"));
  for (const HexMesh* mesh : {&real.mesh}) {
    WriteOptions w;
    w.arrays = sample_arrays(*mesh);
    write_hex_mesh(dir.file("c.vtu"), *mesh, w);
    const ReadResult r = read_hex_mesh(dir.file("c.vtu"));
    EXPECT_EQ(r.format, MeshFormat::Vtu);
    expect_same_mesh(*mesh, r.mesh, "c.vtu");
    ASSERT_EQ(r.arrays.size(), w.arrays.size());
    for (const DataArray& want : w.arrays) {
      bool found = false;
      for (const DataArray& got : r.arrays)
        if (got.name == want.name && got.on_cells == want.on_cells) {
          found = true;
          EXPECT_EQ(got.components, want.components);
          EXPECT_EQ(got.values, want.values) << want.name;
        }
      EXPECT_TRUE(found) << want.name;
    }
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"c.vtu"});
}

// VTK's XML reader as the oracle of ours: a real mesh with mixed cells and arrays of several
// types, written by VTK in every data mode, encoding, compressor and header type, and
// Float32 points; we must read exactly what vtkXMLUnstructuredGridReader reads.
TEST(Vtu, OurReaderAgreesWithVtkInEveryEncoding) {
  ScratchDir dir;
  const ReadResult real = read_hex_mesh(shared("hex/pz_hexalab_copies/bunny.vtk"));
  const auto grid = vtk_grid(real.mesh);
  int files = 0;
  for (const int mode : {0, 1, 2})  // ascii, binary, appended
    for (const bool base64 : {false, true})
      for (const bool zlib : {false, true})
        for (const bool uint64 : {false, true})
          for (const bool float32 : {false, true}) {
            if ((mode == 0 && (zlib || uint64 || !base64)) || (mode == 1 && !base64)) continue;
            const std::string path = dir.file("e" + std::to_string(files++) + ".vtu");
            vtkNew<vtkXMLUnstructuredGridWriter> writer;
            writer->SetFileName(path.c_str());
            if (float32) {
              auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
              copy->DeepCopy(grid);
              vtkNew<vtkPoints> single;
              single->SetDataTypeToFloat();
              for (vtkIdType v = 0; v < grid->GetNumberOfPoints(); ++v) single->InsertNextPoint(grid->GetPoint(v));
              copy->SetPoints(single);
              writer->SetInputData(copy);
            } else {
              writer->SetInputData(grid);
            }
            if (mode == 0) writer->SetDataModeToAscii();
            if (mode == 1) writer->SetDataModeToBinary();
            if (mode == 2) writer->SetDataModeToAppended();
            writer->SetEncodeAppendedData(base64);
            if (zlib)
              writer->SetCompressorTypeToZLib();
            else
              writer->SetCompressorTypeToNone();
            if (uint64)
              writer->SetHeaderTypeToUInt64();
            else
              writer->SetHeaderTypeToUInt32();
            ASSERT_EQ(writer->Write(), 1) << path;
            vtkNew<vtkXMLUnstructuredGridReader> reader;
            reader->SetFileName(path.c_str());
            reader->Update();
            vtkUnstructuredGrid* reference = reader->GetOutput();
            const ReadResult r = read_hex_mesh(path);
            ASSERT_EQ(r.mesh.num_vertices(), reference->GetNumberOfPoints()) << path;
            for (vtkIdType v = 0; v < reference->GetNumberOfPoints(); ++v) {
              double p[3];
              reference->GetPoint(v, p);
              for (int k = 0; k < 3; ++k) ASSERT_EQ(r.mesh.point(VertexId(v))[static_cast<size_t>(k)], p[k]) << path;
            }
            EXPECT_EQ(r.mesh.hexes(), real.mesh.hexes()) << path;
            EXPECT_TRUE(has_note(r, "skipped 1 cells of type 9 (quad)")) << path;
            expect_vtk_arrays_kept(r, reference, path);
          }
  EXPECT_EQ(files, 2 + 8 + 16);  // ascii; inline base64 x zlib x header; appended x encoding x zlib x header
}

TEST(Vtu, RealMeshesConvertBothWays) {
  ScratchDir dir;
  for (const char* source : {"hex/pz_hexalab_copies/bunny.vtk", "hex/gao2019_octree/screw2_2699.mesh"}) {
    const ReadResult in = read_hex_mesh(shared(source));
    write_hex_mesh(dir.file("x.vtu"), in.mesh);
    const ReadResult back = read_hex_mesh(dir.file("x.vtu"));
    expect_same_mesh(in.mesh, back.mesh, source);
  }
}

TEST(Vtu, ReadsHandWrittenAsciiFile) {
  const ReadResult r = read_hex_mesh(test_data("two_hexes_ascii.vtu"));
  EXPECT_EQ(r.mesh.num_vertices(), 12);
  EXPECT_EQ(r.mesh.num_hexes(), 2);
  EXPECT_EQ(r.mesh.hex_vertex(HexId(1), 7), VertexId(10));
  ASSERT_EQ(r.arrays.size(), 2u);
  EXPECT_EQ(r.arrays[0].name, "height");
  EXPECT_FALSE(r.arrays[0].on_cells);
  EXPECT_EQ(r.arrays[0].values[3], 1.5);
  EXPECT_EQ(r.arrays[1].name, "material");
  EXPECT_TRUE(r.arrays[1].on_cells);
  EXPECT_EQ(r.arrays[1].values, (std::vector<double>{3, 4}));
  // Same mesh as the hand-written legacy file.
  expect_same_mesh(read_hex_mesh(test_data("two_hexes_v51_ascii.vtk")).mesh, r.mesh, "vtu vs vtk");
}

TEST(Vtu, CellType10FollowsTheOption) {
  const std::string path = test_data("bad/vtu_type10.vtu");
  try {
    read_hex_mesh(path);
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Format);
    EXPECT_NE(std::string(e.what()).find("accept_hex_as_cell_type_10"), std::string::npos);
  }
  ReadOptions o;
  o.accept_hex_as_cell_type_10 = true;
  EXPECT_EQ(read_hex_mesh(path, o).mesh.num_hexes(), 2);
}

TEST(Vtu, MixedCellsFromVtkAreSkippedWithNotes) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 2, 1, 0.0);
  auto grid = vtk_grid(mesh);
  // A voxel over the first hex's corners (pixel order), read back as that hexahedron.
  vtkIdType voxel[8];
  for (int k = 0; k < 8; ++k) voxel[k] = mesh.hex_vertex(HexId(0), vtk_cell::kVoxelToHex[k]).value();
  grid->InsertNextCell(VTK_VOXEL, 8, voxel);
  for (const char* name : {"material id", "density"}) {
    vtkDataArray* a = grid->GetCellData()->GetArray(name);
    a->InsertNextTuple(a->GetTuple(0));
  }
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(dir.file("mixed.vtu").c_str());
  writer->SetInputData(grid);
  ASSERT_EQ(writer->Write(), 1);
  const ReadResult r = read_hex_mesh(dir.file("mixed.vtu"));
  EXPECT_EQ(r.mesh.num_hexes(), mesh.num_hexes() + 1);
  EXPECT_TRUE(has_note(r, "skipped 1 cells of type 9 (quad)"));
  EXPECT_TRUE(has_note(r, "skipped 1 cells of type 10 (tetra)"));
  EXPECT_TRUE(has_note(r, "type 11 (voxel)"));
  for (int k = 0; k < 8; ++k) EXPECT_EQ(r.mesh.hex_vertex(HexId(mesh.num_hexes()), k), mesh.hex_vertex(HexId(0), k));
}

TEST(Vtu, VtkPrintsNothingOnBadInput) {
  const std::filesystem::path dir = test_data("bad");
  int tried = 0;
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".vtu") continue;
    ++tried;
    try {
      read_hex_mesh(e.path().string());
    } catch (const Error&) {
    }
  }
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_GE(tried, 5);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

}  // namespace
}  // namespace hxs
