// SPDX-License-Identifier: BSD-3-Clause
// The bad-input corpus in tests/data/bad: every file must be refused with the documented
// error code and a message naming the file (and, for the hand-written readers, the line).
// File names carry the expectation: "_L<n>" before the extension is the line the message
// must name; an "unsupported_" prefix expects Error(Unsupported) instead of Error(Format).
// Surfaces (.off .obj .stl .ply) go through read_triangle_surface. Binary data and the
// checks made after reading (STL, VTU cell checks) may name a byte or element, not a line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

struct Outcome {
  bool threw = false;
  ErrorCode code = ErrorCode::Internal;
  std::string message;
};

template <class F>
Outcome run(F&& f) {
  Outcome o;
  try {
    f();
  } catch (const Error& e) {
    o.threw = true;
    o.code = e.code();
    o.message = e.what();
  } catch (const std::exception& e) {
    o.threw = true;
    o.message = std::string("not an hxs::Error: ") + e.what();
  }
  return o;
}

TEST(BadInputCorpus, EveryFileIsRefusedNamingFileAndLine) {
  const std::filesystem::path dir = io_test::test_data("bad");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::map<std::string, int> per_extension;
  const std::regex line_tag("_L([0-9]+)$");
  for (const auto& file : files) {
    const std::string path = file.string();
    const std::string stem = file.stem().string();
    const std::string ext = file.extension().string();
    ++per_extension[ext];
    const bool surface = ext == ".off" || ext == ".obj" || ext == ".stl" || ext == ".ply";
    const bool vtu = ext == ".vtu";
    const bool solver = ext == ".exo" || ext == ".cgns";  // binary containers: no lines
    ErrorCode want = stem.rfind("unsupported_", 0) == 0 ? ErrorCode::Unsupported : ErrorCode::Format;
#if !HXS_HAVE_EXODUS
    if (ext == ".exo") want = ErrorCode::Unsupported;
#endif
#if !HXS_HAVE_CGNS
    if (ext == ".cgns") want = ErrorCode::Unsupported;
#endif
    const Outcome o = surface ? run([&] { read_triangle_surface(path); }) : run([&] { read_hex_mesh(path); });
    ASSERT_TRUE(o.threw) << path << " was accepted";
    EXPECT_EQ(static_cast<int>(o.code), static_cast<int>(want)) << path << ": " << o.message;
    EXPECT_EQ(o.message.rfind(path, 0), 0u) << "message does not start with the file: " << o.message;
    std::smatch m;
    if (std::regex_search(stem, m, line_tag)) {
      const std::string where = path + ":" + m[1].str() + ": ";
      EXPECT_EQ(o.message.rfind(where, 0), 0u) << "expected '" << where << "...', got: " << o.message;
    } else {
      // Only the formats with binary bodies may lack a line.
      EXPECT_TRUE(surface || vtu || solver) << path << " needs an _L<line> tag";
    }
  }
  // The corpus covers every hand-written format and the surfaces.
  EXPECT_GE(per_extension[".vtk"], 40);
  EXPECT_GE(per_extension[".mesh"], 15);
  EXPECT_GE(per_extension[".ovm"], 10);
  EXPECT_GE(per_extension[".off"] + per_extension[".obj"] + per_extension[".stl"] + per_extension[".ply"], 8);
  EXPECT_GE(per_extension[".vtu"], 3);
}

// A few messages in full, so their wording stays useful.
TEST(BadInputCorpus, MessagesSayWhatIsWrong) {
  const auto message = [](const std::string& name) {
    const std::string path = io_test::test_data("bad/" + name);
    return run([&] { read_hex_mesh(path); }).message;
  };
  EXPECT_NE(message("vtk_id_out_of_range_L20.vtk").find(": cell 1 uses vertex 90210 of 12"), std::string::npos);
  EXPECT_NE(message("medit_id_out_of_range_L20.mesh").find(": hexahedron 2 uses vertex 90210 of 12"), std::string::npos);
  EXPECT_NE(message("vtk_points_nan_L9.vtk").find("point 3 has a non-finite coordinate y"), std::string::npos);
  EXPECT_NE(message("vtk_absurd_points_L5.vtk").find("cannot fit"), std::string::npos);
  EXPECT_NE(message("vtk_binary_points_short_L5.vtk").find("cannot fit"), std::string::npos);
  EXPECT_NE(message("vtk_unknown_cell_type_L23.vtk").find("unknown cell type 99"), std::string::npos);
  EXPECT_NE(message("vtk_wrong_node_count_L22.vtk").find("type 12 (hexahedron) has 7 ids"), std::string::npos);
  EXPECT_NE(message("medit_missing_end_L20.mesh").find("missing End"), std::string::npos);
  EXPECT_NE(message("medit_unknown_section_L17.mesh").find("unknown MEDIT section 'Hexahedrons'"), std::string::npos);
}

}  // namespace
}  // namespace hxs
