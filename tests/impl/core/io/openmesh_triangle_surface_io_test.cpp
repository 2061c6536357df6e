// SPDX-License-Identifier: BSD-3-Clause
// read_triangle_surface: the closed surfaces of ../shared/data (counts from MANIFEST.md) and
// one cube in every format OpenMesh reads. Without OpenMesh every call is Unsupported.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::shared;
using io_test::test_data;

#if HXS_HAVE_OPENMESH

TEST(TriangleSurfaceIo, CountsOfEveryManifestSurfaceMatch) {
  int checked = 0;
  for (const auto& row : io_test::read_manifest()) {
    if (row.file.rfind("surf/", 0) != 0) continue;
    const TriangleSurface s = read_triangle_surface(shared(row.file));
    EXPECT_EQ(s.num_vertices(), row.vertices) << row.file;
    EXPECT_EQ(s.num_triangles(), row.triangles) << row.file;
    ++checked;
  }
  EXPECT_GE(checked, 8);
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
  // STL stores triangle corners; OpenMesh merges equal points, so the vertex numbering is
  // the order of first appearance. Compare triangles by their corner positions instead.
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

TEST(TriangleSurfaceIo, OpenMeshPrintsNothing) {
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

#else

TEST(TriangleSurfaceIo, UnsupportedWithoutOpenMesh) {
  try {
    read_triangle_surface(test_data("cube.off"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Unsupported);
  }
}

#endif

}  // namespace
}  // namespace hxs
