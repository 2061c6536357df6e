// SPDX-License-Identifier: BSD-3-Clause
// read_hex_mesh / write_hex_mesh on the real meshes of ../shared/data and on fixtures:
// counts against MANIFEST.md, exact round trips in every format, data arrays, notes,
// detection, cell type 10, atomic writes.
#include "core/io/mesh_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::expect_same_mesh;
using io_test::has_note;
using io_test::ScratchDir;
using io_test::shared;
using io_test::slurp;
using io_test::spit;
using io_test::test_data;

ErrorCode code_of(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  return ErrorCode::Internal;  // "did not throw" never equals an expected code below
}

// Every hex file listed in MANIFEST.md reads with the published vertex and hex counts.
TEST(MeshIo, CountsOfEveryManifestMeshMatch) {
  const auto rows = io_test::read_manifest();
  ASSERT_GT(rows.size(), 100u) << "shared data: " << HXS_SHARED_DATA_DIR;
  int checked_vtk = 0, checked_medit = 0, checked_ovm = 0, checked_gmsh = 0, refused = 0;
  for (const auto& row : rows) {
    if (row.file.rfind("hex/", 0) != 0) continue;
    const std::string path = shared(row.file);
    if (row.format == "vtk" || row.format == "medit" || row.format == "ovm") {
      ReadOptions options;
      if (row.tets > 0) {
        // These files store 8-node hexes under VTK type 10: refused by default, read on request.
        std::string message;
        EXPECT_EQ(code_of([&] { read_hex_mesh(path); }, &message), ErrorCode::Format) << path;
        EXPECT_NE(message.find("accept_hex_as_cell_type_10"), std::string::npos) << message;
        options.accept_hex_as_cell_type_10 = true;
      }
      const ReadResult r = read_hex_mesh(path, options);
      EXPECT_EQ(r.mesh.num_vertices(), row.vertices) << path;
      EXPECT_EQ(r.mesh.num_hexes(), row.hexes + row.tets) << path;
      if (row.quads > 0) {
        // Boundary quads with a reference become side sets; those with reference 0 are skipped.
        int64_t sides = 0;
        for (const SideSet& s : r.sets.side_sets) sides += static_cast<int64_t>(s.sides.size());
        const int64_t skipped = row.quads - sides;
        if (skipped > 0)
          EXPECT_TRUE(has_note(r, "skipped " + std::to_string(skipped) + " Quad")) << path;
        else
          EXPECT_EQ(sides, row.quads) << path;
      }
      const MeshFormat want = row.format == "vtk" ? MeshFormat::VtkLegacy
                              : row.format == "medit" ? MeshFormat::Medit
                                                      : MeshFormat::Ovm;
      EXPECT_EQ(r.format, want) << path;
      (row.format == "vtk" ? checked_vtk : row.format == "medit" ? checked_medit : checked_ovm)++;
    } else if (row.format == "gmsh2.2") {
      const ReadResult r = read_hex_mesh(path);
      EXPECT_EQ(r.format, MeshFormat::Gmsh) << path;
      EXPECT_EQ(r.mesh.num_vertices(), row.vertices) << path;
      EXPECT_EQ(r.mesh.num_hexes(), row.hexes) << path;
      ++checked_gmsh;
    } else if (row.format == "mfem") {
      std::string message;
      EXPECT_EQ(code_of([&] { read_hex_mesh(path); }, &message), ErrorCode::Unsupported) << path;
      EXPECT_NE(message.find(path), std::string::npos) << message;
      ++refused;
    }
  }
  EXPECT_GE(checked_vtk, 20);
  EXPECT_GE(checked_medit, 20);
  EXPECT_EQ(checked_ovm, 1);
  EXPECT_GE(refused, 4);
  EXPECT_GE(checked_gmsh, 1);
}

TEST(MeshIo, OvmHalfFacesAreOutwardSoCylinderHexesArePositive) {
  const ReadResult r = read_hex_mesh(shared("hex/openvolumemesh/Cylinder.ovm"));
  ASSERT_EQ(r.mesh.num_hexes(), 288);
  const ValidationReport v = validate_mesh(r.mesh);
  EXPECT_TRUE(v.inverted_hexes.empty()) << v.inverted_hexes.size() << " inverted";
  EXPECT_TRUE(v.degenerate_hexes.empty());
  EXPECT_TRUE(v.inconsistent_quads.empty());
  EXPECT_TRUE(v.non_manifold_quads.empty());
}

TEST(MeshIo, VtkPointDataOfRealFileIsReturned) {
  // The Xu et al. 2019 outputs carry "SCALARS fixed int" point data.
  const ReadResult r = read_hex_mesh(shared("hex/xu2019_weighted_ranking_simplified/octree__block_input_tri_hexa_simplified_opt.vtk"));
  ASSERT_EQ(r.arrays.size(), 1u);
  EXPECT_EQ(r.arrays[0].name, "fixed");
  EXPECT_FALSE(r.arrays[0].on_cells);
  EXPECT_EQ(r.arrays[0].components, 1);
  EXPECT_EQ(static_cast<int64_t>(r.arrays[0].values.size()), r.mesh.num_vertices());
  for (const double v : r.arrays[0].values) EXPECT_EQ(v, std::floor(v));
}

TEST(MeshIo, VtkCellDataOfRealFileIsReturned) {
  const ReadResult r = read_hex_mesh(shared("hex/mfem/beam-hex.vtk"));
  ASSERT_EQ(r.arrays.size(), 1u);
  EXPECT_EQ(r.arrays[0].name, "material");
  EXPECT_TRUE(r.arrays[0].on_cells);
  EXPECT_EQ(static_cast<int64_t>(r.arrays[0].values.size()), r.mesh.num_hexes());
}

TEST(MeshIo, MeditRefsBecomeArrays) {
  // Livesu et al. files give every vertex reference -1.
  const ReadResult r = read_hex_mesh(shared("hex/livesu2015_edgecone/block_in.mesh"));
  bool found = false;
  for (const DataArray& a : r.arrays)
    if (a.name == "ref" && !a.on_cells) {
      found = true;
      EXPECT_EQ(static_cast<int64_t>(a.values.size()), r.mesh.num_vertices());
      EXPECT_EQ(a.values[0], -1);
      EXPECT_EQ(a.type, DataType::Int32) << "references are integers and stay so in VTK files";
    }
  EXPECT_TRUE(found);
}

struct RoundTripCase {
  const char* source;      // relative to the shared data
  const char* extension;   // written as
  bool binary;
};

class RealMeshRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(RealMeshRoundTrip, WritesAndReadsBackExactly) {
  const RoundTripCase& c = GetParam();
  ScratchDir dir;
  const ReadResult in = read_hex_mesh(shared(c.source));
  ASSERT_GT(in.mesh.num_hexes(), 0);
  WriteOptions w;
  w.binary = c.binary;
  w.arrays = in.arrays;
  const std::string out = dir.file(std::string("out.") + c.extension);
  write_hex_mesh(out, in.mesh, w);
  const ReadResult back = read_hex_mesh(out);
  expect_same_mesh(in.mesh, back.mesh, out);
  EXPECT_EQ(back.format, mesh_format_from_extension(out));
  if (std::string(c.extension) == "vtk") {
    ASSERT_EQ(back.arrays.size(), in.arrays.size());
    for (size_t i = 0; i < in.arrays.size(); ++i) {
      EXPECT_EQ(back.arrays[i].name, in.arrays[i].name);
      EXPECT_EQ(back.arrays[i].on_cells, in.arrays[i].on_cells);
      EXPECT_EQ(back.arrays[i].values, in.arrays[i].values);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, RealMeshRoundTrip,
    ::testing::Values(
        RoundTripCase{"hex/pz_hexalab_copies/sing3.vtk", "vtk", false},
        RoundTripCase{"hex/pz_hexalab_copies/sing3.vtk", "vtk", true},
        RoundTripCase{"hex/mfem/beam-hex.vtk", "vtk", true},
        RoundTripCase{"hex/pz_hexalab_copies/Cpadded.vtk", "mesh", false},
        RoundTripCase{"hex/pz_hexalab_copies/Cpadded.vtk", "ovm", false},
        RoundTripCase{"hex/xu2019_weighted_ranking_simplified/octree__block_input_tri_hexa_simplified_opt.vtk", "vtk", false},
        RoundTripCase{"hex/xu2019_weighted_ranking_simplified/octree__block_input_tri_hexa_simplified_opt.vtk", "vtk", true},
        RoundTripCase{"hex/pz_hexalab_copies/cube_minus_sphere.mesh", "mesh", false},
        RoundTripCase{"hex/pz_hexalab_copies/cube_minus_sphere.mesh", "vtk", true},
        RoundTripCase{"hex/pz_hexalab_copies/trebol.mesh", "ovm", false},
        RoundTripCase{"hex/livesu2015_edgecone/block_in.mesh", "mesh", false},
        RoundTripCase{"hex/openvolumemesh/Cylinder.ovm", "ovm", false},
        RoundTripCase{"hex/openvolumemesh/Cylinder.ovm", "vtk", false},
        RoundTripCase{"hex/openvolumemesh/Cylinder.ovm", "mesh", false}));

// The OVM file as OpenVolumeMesh wrote it keeps its corner numbering through our writer.
TEST(MeshIo, OvmRewriteKeepsEdgesFacesAndCellsOfTheOriginal) {
  ScratchDir dir;
  const ReadResult in = read_hex_mesh(shared("hex/openvolumemesh/Cylinder.ovm"));
  write_hex_mesh(dir.file("c.ovm"), in.mesh);
  const std::string text = slurp(dir.file("c.ovm"));
  EXPECT_NE(text.find("\nEdges\n1070\n"), std::string::npos);
  EXPECT_NE(text.find("\nFaces\n960\n"), std::string::npos);
  EXPECT_NE(text.find("\nPolyhedra\n288\n"), std::string::npos);
}

TEST(MeshIo, FixtureRoundTripsWithArraysInEveryTextAndBinaryFormat) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(3, 2, 2, 0.3, 7);  // jittered: coordinates with 17 digits
  WriteOptions w;
  DataArray quality{"quality", true, 1, {}};
  DataArray component{"component id", true, 1, {}};
  DataArray displacement{"displacement", false, 3, {}};
  DataArray tensor{"stress", true, 9, {}};
  for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
    quality.values.push_back(std::sqrt(2.0) * static_cast<double>(h) / 3.0);
    component.values.push_back(static_cast<double>(h % 3));
    for (int k = 0; k < 9; ++k) tensor.values.push_back(1.0 / (1.0 + static_cast<double>(h + k)));
  }
  for (int64_t v = 0; v < mesh.num_vertices(); ++v)
    for (int k = 0; k < 3; ++k) displacement.values.push_back(std::exp(-static_cast<double>(v + k)));
  w.arrays = {quality, component, displacement, tensor};
  for (const bool binary : {false, true}) {
    w.binary = binary;
    const std::string path = dir.file(binary ? "b.vtk" : "a.vtk");
    write_hex_mesh(path, mesh, w);
    const ReadResult r = read_hex_mesh(path);
    expect_same_mesh(mesh, r.mesh, path);
    ASSERT_EQ(r.arrays.size(), 4u) << path;
    // Point arrays are written before cell arrays, one-component arrays as SCALARS first.
    for (const DataArray& want : w.arrays) {
      bool found = false;
      for (const DataArray& got : r.arrays)
        if (got.name == want.name && got.on_cells == want.on_cells) {
          found = true;
          EXPECT_EQ(got.components, want.components) << want.name;
          EXPECT_EQ(got.values, want.values) << want.name;
        }
      EXPECT_TRUE(found) << want.name << " in " << path;
    }
  }
  for (const char* ext : {"mesh", "ovm"}) {
    const std::string path = dir.file(std::string("c.") + ext);
    write_hex_mesh(path, mesh, w);  // arrays are not stored in these formats
    const ReadResult r = read_hex_mesh(path);
    expect_same_mesh(mesh, r.mesh, path);
    EXPECT_TRUE(r.arrays.empty()) << path;
  }
}

TEST(MeshIo, WriteRefusesArraysOfTheWrongLength) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 1, 1);
  WriteOptions w;
  w.arrays = {DataArray{"q", true, 1, {1.0}}};  // 2 hexes, 1 value
  for (const char* ext : {"vtk", "mesh", "ovm"}) {
    std::string message;
    EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file(std::string("x.") + ext), mesh, w); }, &message),
              ErrorCode::InvalidArgument);
    EXPECT_NE(message.find("'q'"), std::string::npos) << message;
  }
  w.arrays = {DataArray{"", false, 1, std::vector<double>(12, 0.0)}};
  EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file("y.vtk"), mesh, w); }), ErrorCode::InvalidArgument);
  w.arrays = {DataArray{"a", false, 1, std::vector<double>(12, 0.0)}, DataArray{"a", false, 1, std::vector<double>(12, 0.0)}};
  EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file("z.vtk"), mesh, w); }), ErrorCode::InvalidArgument);
  w.arrays = {DataArray{"a", false, 0, {}}};
  EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file("w.vtk"), mesh, w); }), ErrorCode::InvalidArgument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(MeshIo, WriteNeedsAKnownExtensionOrFormat) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::unit_cube();
  EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file("cube.xyz"), mesh); }), ErrorCode::InvalidArgument);
  WriteOptions w;
  w.format = MeshFormat::Medit;
  write_hex_mesh(dir.file("cube.xyz"), mesh, w);
  expect_same_mesh(mesh, read_hex_mesh(dir.file("cube.xyz")).mesh, "cube.xyz");  // detected by content
  w.format = static_cast<MeshFormat>(99);
  EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file("cube.vtk"), mesh, w); }), ErrorCode::InvalidArgument);
}

TEST(MeshIo, OvmWriterRefusesRepeatedVertices) {
  ScratchDir dir;
  const HexMesh bad({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1}, {0, 1, 2, 3, 4, 5, 6, 6});
  EXPECT_EQ(code_of([&] { write_hex_mesh(dir.file("bad.ovm"), bad); }), ErrorCode::InvalidMesh);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(MeshIo, EmptyMeshRoundTripsWithANote) {
  ScratchDir dir;
  const HexMesh empty;
  for (const char* ext : {"vtk", "mesh", "ovm"}) {
    const std::string path = dir.file(std::string("e.") + ext);
    write_hex_mesh(path, empty);
    const ReadResult r = read_hex_mesh(path);
    EXPECT_EQ(r.mesh.num_vertices(), 0) << path;
    EXPECT_EQ(r.mesh.num_hexes(), 0) << path;
    EXPECT_TRUE(has_note(r, "no hexahedra")) << path;
  }
  WriteOptions w;
  w.binary = true;
  write_hex_mesh(dir.file("e.vtk"), empty, w);
  EXPECT_EQ(read_hex_mesh(dir.file("e.vtk")).mesh.num_hexes(), 0);
}

TEST(MeshIo, DetectsByContentBeforeExtension) {
  ScratchDir dir;
  const HexMesh cube = fixtures::unit_cube();
  WriteOptions w;
  w.format = MeshFormat::VtkLegacy;
  write_hex_mesh(dir.file("really_vtk.mesh"), cube, w);
  EXPECT_EQ(detect_mesh_format(dir.file("really_vtk.mesh")), MeshFormat::VtkLegacy);
  w.format = MeshFormat::Ovm;
  write_hex_mesh(dir.file("really_ovm.vtk"), cube, w);
  EXPECT_EQ(detect_mesh_format(dir.file("really_ovm.vtk")), MeshFormat::Ovm);
  EXPECT_EQ(read_hex_mesh(dir.file("really_ovm.vtk")).format, MeshFormat::Ovm);
  w.format = MeshFormat::Medit;
  write_hex_mesh(dir.file("medit.dat"), cube, w);
  EXPECT_EQ(detect_mesh_format(dir.file("medit.dat")), MeshFormat::Medit);
  spit(dir.file("comment_first.mesh"), "# made by hand\nMeshVersionFormatted 1\n");
  EXPECT_EQ(detect_mesh_format(dir.file("comment_first.mesh")), MeshFormat::Medit);
  spit(dir.file("x.vtu"), "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">");
  EXPECT_EQ(detect_mesh_format(dir.file("x.vtu")), MeshFormat::Vtu);
  // Content does not tell: the extension decides; neither: Format.
  spit(dir.file("blank.ovm"), "\n\n");
  EXPECT_EQ(detect_mesh_format(dir.file("blank.ovm")), MeshFormat::Ovm);
  spit(dir.file("blank.txt"), "\n\n");
  std::string message;
  EXPECT_EQ(code_of([&] { detect_mesh_format(dir.file("blank.txt")); }, &message), ErrorCode::Format);
  EXPECT_NE(message.find("blank.txt"), std::string::npos);
  EXPECT_EQ(code_of([&] { detect_mesh_format(shared("hex/mfem/ref-cube.mesh")); }), ErrorCode::Unsupported);
  EXPECT_EQ(detect_mesh_format(shared("hex/mfem/unstructured_hex.v22.msh")), MeshFormat::Gmsh);
  EXPECT_EQ(code_of([&] { detect_mesh_format(dir.file("missing.vtk")); }), ErrorCode::Io);
}

TEST(MeshIo, ExtensionsAndNames) {
  EXPECT_EQ(mesh_format_from_extension("a/b.VTK"), MeshFormat::VtkLegacy);
  EXPECT_EQ(mesh_format_from_extension("b.vtu"), MeshFormat::Vtu);
  EXPECT_EQ(mesh_format_from_extension("b.Mesh"), MeshFormat::Medit);
  EXPECT_EQ(mesh_format_from_extension("b.ovm"), MeshFormat::Ovm);
  EXPECT_EQ(mesh_format_from_extension("dir.vtk/b"), MeshFormat::Auto);
  EXPECT_EQ(mesh_format_from_extension("b"), MeshFormat::Auto);
  EXPECT_STREQ(mesh_format_name(MeshFormat::VtkLegacy), "vtk");
  EXPECT_STREQ(mesh_format_name(MeshFormat::Vtu), "vtu");
  EXPECT_STREQ(mesh_format_name(MeshFormat::Medit), "medit");
  EXPECT_STREQ(mesh_format_name(MeshFormat::Ovm), "ovm");
  EXPECT_STREQ(mesh_format_name(MeshFormat::Auto), "auto");
  EXPECT_STREQ(mesh_format_name(static_cast<MeshFormat>(42)), "unknown");
}

TEST(MeshIo, ForcedFormatOverridesDetection) {
  ScratchDir dir;
  write_hex_mesh(dir.file("c.mesh"), fixtures::unit_cube());
  ReadOptions o;
  o.format = MeshFormat::VtkLegacy;
  std::string message;
  EXPECT_EQ(code_of([&] { read_hex_mesh(dir.file("c.mesh"), o); }, &message), ErrorCode::Format);
  EXPECT_NE(message.find("c.mesh:1:"), std::string::npos) << message;
  o.format = static_cast<MeshFormat>(-3);
  EXPECT_EQ(code_of([&] { read_hex_mesh(dir.file("c.mesh"), o); }), ErrorCode::InvalidArgument);
}

TEST(MeshIo, UnreadableFileIsAnIoErrorNamingPathAndReason) {
  ScratchDir dir;
  std::string message;
  EXPECT_EQ(code_of([&] { read_hex_mesh(dir.file("nope.vtk")); }, &message), ErrorCode::Io);
  EXPECT_NE(message.find(dir.file("nope.vtk")), std::string::npos);
  EXPECT_NE(message.find("No such file"), std::string::npos) << message;
  EXPECT_EQ(code_of([&] { read_hex_mesh(dir.path().string()); }, &message), ErrorCode::Io);
  EXPECT_NE(message.find("directory"), std::string::npos) << message;
}

TEST(MeshIo, CellType10IsRefusedWithTheOptionNamedAndAcceptedWithIt) {
  const std::string path = test_data("type10_hexes.vtk");
  std::string message;
  EXPECT_EQ(code_of([&] { read_hex_mesh(path); }, &message), ErrorCode::Format);
  EXPECT_NE(message.find("type10_hexes.vtk:"), std::string::npos) << message;
  EXPECT_NE(message.find("cell type 10"), std::string::npos) << message;
  EXPECT_NE(message.find("ReadOptions::accept_hex_as_cell_type_10"), std::string::npos) << message;
  EXPECT_NE(message.find("--accept-cell-type-10"), std::string::npos) << message;
  ReadOptions o;
  o.accept_hex_as_cell_type_10 = true;
  const ReadResult r = read_hex_mesh(path, o);
  EXPECT_EQ(r.mesh.num_hexes(), 2);
  EXPECT_TRUE(has_note(r, "type 10"));
  // A real tetra (4 ids) is still a tetra: skipped, also with the option.
  EXPECT_TRUE(has_note(r, "skipped 1 cells of type 10 (tetra)"));
}

TEST(MeshIo, MixedCellsAreSkippedWithNotesAndCellDataFollowsTheHexes) {
  const ReadResult r = read_hex_mesh(test_data("mixed_cells.vtk"));
  EXPECT_EQ(r.mesh.num_hexes(), 2);  // one hexahedron and one voxel
  EXPECT_TRUE(has_note(r, "skipped 1 cells of type 9 (quad)"));
  EXPECT_TRUE(has_note(r, "skipped 2 cells of type 3 (line)"));
  EXPECT_TRUE(has_note(r, "type 11 (voxel)"));
  ASSERT_EQ(r.arrays.size(), 2u);
  const DataArray& id = r.arrays[1];
  EXPECT_EQ(id.name, "cell id");  // %20 decoded
  EXPECT_EQ(id.values, (std::vector<double>{1, 4}));
  // The voxel's corners were reordered into a positive hexahedron.
  const ValidationReport v = validate_mesh(r.mesh);
  EXPECT_TRUE(v.inverted_hexes.empty());
  EXPECT_TRUE(v.degenerate_hexes.empty());
}

TEST(MeshIo, Vtk51LayoutAsciiAndBinaryRead) {
  const ReadResult a = read_hex_mesh(test_data("two_hexes_v51_ascii.vtk"));
  const ReadResult b = read_hex_mesh(test_data("two_hexes_v51_binary.vtk"));
  EXPECT_EQ(a.mesh.num_hexes(), 2);
  expect_same_mesh(a.mesh, b.mesh, "5.1 ascii vs binary");
  ASSERT_EQ(a.arrays.size(), b.arrays.size());
  for (size_t i = 0; i < a.arrays.size(); ++i) EXPECT_EQ(a.arrays[i].values, b.arrays[i].values) << a.arrays[i].name;
}

TEST(MeshIo, MeditVariantsRead) {
  // Case-variant keywords, counts on the next line, comments, skipped sections.
  const ReadResult r = read_hex_mesh(test_data("variants.mesh"));
  EXPECT_EQ(r.mesh.num_vertices(), 12);
  EXPECT_EQ(r.mesh.num_hexes(), 2);
  EXPECT_TRUE(has_note(r, "skipped 2 Quadrilaterals"));
  EXPECT_TRUE(has_note(r, "skipped 1 Edges"));
  EXPECT_TRUE(has_note(r, "skipped 3 Corners"));
  EXPECT_EQ(r.mesh.hex_vertex(HexId(1), 7), VertexId(10));
}

}  // namespace
}  // namespace hxs
