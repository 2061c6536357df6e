// SPDX-License-Identifier: BSD-3-Clause
// read_triangle_surface (our own OFF/OBJ/STL/PLY readers): the closed surfaces of
// ../shared/data (counts from MANIFEST.md, and OpenMesh's readers as an oracle when built
// with it), one cube in every format, the variants writers produce, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/io/surface_readers.hpp"
#include "io_test_support.hpp"

#if HXS_HAVE_OPENMESH
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#endif

namespace hxs {
namespace {

using io_test::shared;
using io_test::test_data;
using io_test::next_random;

TEST(TriangleSurfaceIo, CountsOfEveryManifestSurfaceMatch) {
  int checked = 0;
  for (const auto& row : io_test::read_manifest()) {
    if (row.file.rfind("surf/", 0) != 0) continue;
    const TriangleSurface s = read_triangle_surface(shared(row.file));
    EXPECT_EQ(s.num_vertices(), row.vertices) << row.file;
    EXPECT_EQ(s.num_triangles(), row.triangles) << row.file;
    ++checked;
  }
  EXPECT_GE(checked, 8) << "shared data: " << HXS_SHARED_DATA_DIR;
}

// Every edge of a closed, consistently oriented triangle surface is used once in each
// direction; this holds for the published surfaces, so faces were neither lost nor altered.
TEST(TriangleSurfaceIo, SharedSurfacesAreClosedAndOriented) {
  for (const char* name : {"surf/cgal_joint.off", "surf/cinolib_torus.obj", "surf/libigl_bunny.off"}) {
    const TriangleSurface s = read_triangle_surface(shared(name));
    std::multiset<std::pair<int64_t, int64_t>> directed;
    for (size_t i = 0; i < s.triangles.size(); i += 3)
      for (int k = 0; k < 3; ++k) directed.insert({s.triangles[i + static_cast<size_t>(k)], s.triangles[i + static_cast<size_t>((k + 1) % 3)]});
    for (const auto& e : directed) {
      EXPECT_EQ(directed.count(e), 1u) << name;
      EXPECT_EQ(directed.count({e.second, e.first}), 1u) << name;
    }
  }
}

TEST(TriangleSurfaceIo, EveryFormatGivesTheSameCube) {
  const TriangleSurface off = read_triangle_surface(test_data("cube.off"));
  ASSERT_EQ(off.num_vertices(), 8);
  ASSERT_EQ(off.num_triangles(), 12);
  for (const char* name : {"cube.obj", "cube_ascii.ply", "cube_binary.ply"}) {
    const TriangleSurface s = read_triangle_surface(test_data(name));
    EXPECT_EQ(s.coordinates, off.coordinates) << name;
    EXPECT_EQ(s.triangles, off.triangles) << name;
  }
  // STL stores triangle corners; equal points are merged, so the vertex numbering is the
  // order of first appearance. Compare triangles by their corner positions instead.
  auto corner_sets = [](const TriangleSurface& s) {
    std::multiset<std::vector<double>> out;
    for (size_t i = 0; i < s.triangles.size(); i += 3) {
      std::vector<double> t;
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) t.push_back(s.coordinates[static_cast<size_t>(3 * s.triangles[i + static_cast<size_t>(k)] + c)]);
      out.insert(t);
    }
    return out;
  };
  for (const char* name : {"cube_ascii.stl", "cube_binary.stl"}) {
    const TriangleSurface s = read_triangle_surface(test_data(name));
    EXPECT_EQ(s.num_vertices(), 8) << name;
    EXPECT_EQ(s.num_triangles(), 12) << name;
    // Same triangles, each up to a rotation of its corners.
    std::set<std::vector<double>> got_rotated, want_rotated;
    auto canonical = [](std::vector<double> t) {
      std::vector<double> best = t;
      for (int r = 1; r < 3; ++r) {
        std::rotate(t.begin(), t.begin() + 3, t.end());
        best = std::min(best, t);
      }
      return best;
    };
    for (const auto& t : corner_sets(s)) got_rotated.insert(canonical(t));
    for (const auto& t : corner_sets(off)) want_rotated.insert(canonical(t));
    EXPECT_EQ(got_rotated, want_rotated) << name;
  }
}

TEST(TriangleSurfaceIo, ReadersPrintNothing) {
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  for (const char* bad : {"bad/surf_obj_quad.obj", "bad/surf_stl_garbage.stl", "bad/surf_ply_truncated.ply"}) {
    try {
      read_triangle_surface(test_data(bad));
    } catch (const Error&) {
    }
  }
  read_triangle_surface(test_data("cube.obj"));
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(TriangleSurfaceIo, UnknownExtensionAndMissingFile) {
  try {
    read_triangle_surface(test_data("mixed_cells.vtk"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
  try {
    read_triangle_surface(test_data("no_such_surface.off"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("no_such_surface.off"), std::string::npos);
  }
}

// Files as other writers write them: colours, normals, texture corners, comments, negative
// OBJ indices, PLY in big-endian binary with extra properties and elements, STL with two
// solids and -0: each must give the same 2-triangle square.
TriangleSurface square() {
  TriangleSurface s;
  s.coordinates = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  s.triangles = {0, 1, 2, 0, 2, 3};
  return s;
}

void expect_square(const TriangleSurface& got, const std::string& what) {
  const TriangleSurface want = square();
  EXPECT_EQ(got.coordinates, want.coordinates) << what;
  EXPECT_EQ(got.triangles, want.triangles) << what;
}

std::string big_endian_float(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  std::string out;
  for (int i = 3; i >= 0; --i) out += static_cast<char>((b >> (8 * i)) & 0xff);
  return out;
}

TEST(SurfaceReaders, VariantsWritersProduce) {
  expect_square(read_off("a.off", "COFF # coloured\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                  "1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n3 0 1 2 1 0 0\n3 0 2 3\n"),
                "COFF");
  expect_square(read_obj("a.obj", "# comment\nmtllib x.mtl\no square\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\n"
                                  "vt 0 0\nvn 0 0 1\nv 0 1 0\ng all\ns off\nf 1/1/1 2/1/1 3//1\nf -4 -2 -1\n"),
                "OBJ");
  expect_square(read_ply("a.ply", "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\n"
                                  "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                                  "element face 2\nproperty list uchar int vertex_indices\nproperty int flags\n"
                                  "end_header\n0 0 0 1\n1 0 0 2\n1 1 0 3\n0 1 0 4\n3 0 1 2 7\n3 0 2 3 7\n"),
                "ASCII PLY");
  std::string ply = "ply\r\nformat binary_big_endian 1.0\r\nelement vertex 4\r\nproperty float x\r\n"
                    "property float y\r\nproperty float z\r\nelement face 2\r\nproperty list uchar uint vertex_index\r\n"
                    "element edge 1\r\nproperty int a\r\nproperty int b\r\nend_header\n";
  const float xyz[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  for (const float f : xyz) ply += big_endian_float(f);
  for (const int face : {0, 1}) {
    ply += '\3';
    for (const int id : {0, 1 + face, 2 + face}) ply += std::string("\0\0\0", 3) + static_cast<char>(id);
  }
  ply += std::string(8, '\0');
  expect_square(read_ply("a.ply", ply), "binary PLY");
  expect_square(read_stl("a.stl", "solid one\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                  "vertex 1 1 0\nendloop\nendfacet\nendsolid one\nsolid two\n"
                                  "  FACET NORMAL 0 0 1\n  OUTER LOOP\n  VERTEX -0 0 0\n  VERTEX 1 1 0\n"
                                  "  VERTEX 0 1 -0\n  ENDLOOP\n  ENDFACET\nendsolid\n"),
                "ASCII STL");
}

// Bad input refused with Format (or Unsupported) and a position, never an allocation of
// what a header merely declares.
TEST(SurfaceReaders, BadInputIsRefusedWithAPosition) {
  const auto refuse = [](auto reader, const std::string& bytes, const std::string& want, ErrorCode code) {
    try {
      reader("x", bytes);
      ADD_FAILURE() << "accepted: " << want;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  const auto off = [](const std::string& f, std::string_view b) { return read_off(f, b); };
  const auto obj = [](const std::string& f, std::string_view b) { return read_obj(f, b); };
  const auto stl = [](const std::string& f, std::string_view b) { return read_stl(f, b); };
  const auto ply = [](const std::string& f, std::string_view b) { return read_ply(f, b); };
  refuse(off, "OFF\n4000000000000 1 0\n0 0 0\n", "x:2: declared vertex count", ErrorCode::Format);
  refuse(off, "OFF BINARY\n", "binary OFF", ErrorCode::Unsupported);
  refuse(off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\nstray\n", "x:7: unexpected 'stray'", ErrorCode::Format);
  refuse(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "x:4: face 1 has corner '0'", ErrorCode::Format);
  refuse(obj, "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n", "x:3: face 1 uses vertex -3 of 2", ErrorCode::Format);
  refuse(obj, "v 0 0\n", "x:1: vertex 1 needs 3 numbers", ErrorCode::Format);
  refuse(obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "x: triangle 0 uses vertex 8 of 3", ErrorCode::Format);
  refuse(stl, "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n",
         "x:7: facet 0 has more than 3 vertices", ErrorCode::Format);
  refuse(stl, "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
              "endsolid\n",
         "x: triangle 0 repeats a vertex", ErrorCode::Format);
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n";
  const std::string vertices(36, '\0');
  refuse(ply, header + "property list uint int vertex_indices\nend_header\n" + vertices + "\xff\xff\xff\x7f",
         "x: byte 208: face 0 has 2147483647 vertices", ErrorCode::Format);
  refuse(ply, header + "property list uchar int vertex_indices\nend_header\n" + vertices + "\3",
         "x: byte 206: declared list entry count 3 cannot fit in the 0 bytes left", ErrorCode::Format);
  refuse(ply, "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n0\n",
         "x:5: declared 'vertex' element count 99999999999 cannot fit", ErrorCode::Format);
  refuse(ply, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
         "lacks property x, y or z", ErrorCode::Format);
  refuse(ply, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 5\n",
         "x:13: unexpected '5'", ErrorCode::Format);
}

// Mutated cubes in every format: each reads or throws Format/Unsupported naming the file.
TEST(SurfaceReaders, MutatedFilesReadOrThrowFormat) {
  uint64_t state = 77;
  int rejected = 0;
  for (const char* name : {"cube.off", "cube.obj", "cube_ascii.ply", "cube_binary.ply", "cube_ascii.stl", "cube_binary.stl"}) {
    const std::string original = io_test::slurp(test_data(name));
    const std::string ext = std::string(name).substr(std::string(name).find_last_of('.') + 1);
    for (int i = 0; i < 300; ++i) {
      std::string b = original;
      for (int e = 0; e < 1 + static_cast<int>(next_random(state) % 3) && !b.empty(); ++e) {
        const size_t at = next_random(state) % b.size();
        switch (next_random(state) % 4) {
          case 0:
            b.resize(at);
            break;
          case 1:
            b.insert(at, 1, "0123456789-.e \n#/"[next_random(state) % 17]);
            break;
          default:
            b[at] = static_cast<char>(b[at] ^ (1 << (next_random(state) % 8)));
        }
      }
      try {
        if (ext == "off") read_off("m", b);
        if (ext == "obj") read_obj("m", b);
        if (ext == "ply") read_ply("m", b);
        if (ext == "stl") read_stl("m", b);
      } catch (const Error& e) {
        ++rejected;
        ASSERT_TRUE(e.code() == ErrorCode::Format || e.code() == ErrorCode::Unsupported) << e.what();
        ASSERT_EQ(std::string(e.what()).rfind("m:", 0), 0u) << e.what();
      } catch (const std::exception& e) {
        FAIL() << name << " mutation " << i << ": escaped " << e.what();
      }
    }
  }
  EXPECT_GT(rejected, 600);
}

#if HXS_HAVE_OPENMESH
// OpenMesh's readers (float coordinates) as the oracle on the published surfaces: same
// vertices in the same order within float rounding, same triangles up to a rotation.
TEST(SurfaceReaders, OpenMeshReadsTheSameSharedSurfaces) {
  int checked = 0;
  for (const auto& row : io_test::read_manifest()) {
    if (row.file.rfind("surf/", 0) != 0) continue;
    const TriangleSurface ours = read_triangle_surface(shared(row.file));
    OpenMesh::PolyMesh_ArrayKernelT<> theirs;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(theirs, shared(row.file))) << row.file;
    ASSERT_EQ(static_cast<int64_t>(theirs.n_vertices()), ours.num_vertices()) << row.file;
    ASSERT_EQ(static_cast<int64_t>(theirs.n_faces()), ours.num_triangles()) << row.file;
    for (const auto v : theirs.vertices())
      for (int k = 0; k < 3; ++k) {
        const double want = theirs.point(v)[k];
        const double got = ours.coordinates[static_cast<size_t>(3 * v.idx() + k)];
        ASSERT_NEAR(got, want, 1e-6 * std::max(1.0, std::abs(want))) << row.file << " vertex " << v.idx();
      }
    for (const auto f : theirs.faces()) {
      std::vector<int64_t> want;
      for (const auto v : theirs.fv_range(f)) want.push_back(v.idx());
      std::vector<int64_t> got(ours.triangles.begin() + 3 * f.idx(), ours.triangles.begin() + 3 * f.idx() + 3);
      ASSERT_EQ(want.size(), 3u);
      std::rotate(got.begin(), std::find(got.begin(), got.end(), want[0]), got.end());
      ASSERT_EQ(got, want) << row.file << " face " << f.idx();
    }
    ++checked;
  }
  EXPECT_GE(checked, 8) << "shared data: " << HXS_SHARED_DATA_DIR;
}
#endif

}  // namespace
}  // namespace hxs
