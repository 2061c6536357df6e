// SPDX-License-Identifier: BSD-3-Clause
// Our own .vtu reader. The seed files in tests/fuzz/corpus/vtu were written by VTK 9.1's
// vtkXMLUnstructuredGridWriter in every encoding it has (ascii; inline base64; appended raw
// and base64; zlib or none; UInt32 and UInt64 headers): all must give the same mesh and
// arrays. The regression inputs of issue 14 (they crash or exhaust VTK's reader) must be
// refused with a message naming file, line and the byte of the appended block; mutated
// variants of every seed must read or throw Format/Unsupported, nothing else.
#include "core/io/read_vtu.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::slurp;
using io_test::next_random;
using io_test::test_data;

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(HXS_TEST_DATA_DIR) + "/../fuzz/corpus/vtu"))
    if (e.path().filename().string().find('_') != std::string::npos && e.path().filename() != "two_hexes_ascii.vtu")
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ReadVtu, EveryEncodingVtkWritesGivesTheSameMesh) {
  const std::vector<std::string> files = seeds();
  ASSERT_GE(files.size(), 13u);
  for (const std::string& path : files) {
    const ReadResult r = read_vtu(path, slurp(path), ReadOptions{});
    ASSERT_EQ(r.mesh.num_vertices(), 12) << path;
    ASSERT_EQ(r.mesh.num_hexes(), 2) << path;
    EXPECT_EQ(r.mesh.hexes(), (std::vector<int64_t>{0, 1, 4, 3, 6, 7, 10, 9, 1, 2, 5, 4, 7, 8, 11, 10})) << path;
    for (int64_t v = 0; v < 12; ++v) {
      const auto p = r.mesh.point(VertexId(v));
      EXPECT_EQ(p[0], static_cast<double>(v % 3)) << path;
      EXPECT_EQ(p[1], static_cast<double>((v / 3) % 2)) << path;
      EXPECT_EQ(p[2], static_cast<double>(v / 6)) << path;
    }
    ASSERT_EQ(r.arrays.size(), 1u) << path;
    EXPECT_EQ(r.arrays[0].name, "mat");
    EXPECT_TRUE(r.arrays[0].on_cells);
    EXPECT_EQ(r.arrays[0].type, DataType::Int32);
    EXPECT_EQ(r.arrays[0].values, (std::vector<double>{10, 11})) << path;  // the quad's 12 dropped
    EXPECT_TRUE(io_test::has_note(r, "skipped 1 cells of type 9 (quad)")) << path;
  }
}

// Big-endian files and several pieces, written by hand.
TEST(ReadVtu, BigEndianAndSeveralPieces) {
  std::string be = "<VTKFile type=\"UnstructuredGrid\" byte_order=\"BigEndian\"><UnstructuredGrid>"
                   "<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\"><Points>"
                   "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points>"
                   "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>"
                   "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">8</DataArray>"
                   "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray></Cells></Piece>"
                   "<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\"><Points>"
                   "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
                   "0 0 1 1 0 1 1 1 1 0 1 1 0 0 2 1 0 2 1 1 2 0 1 2</DataArray></Points>"
                   "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4 5 6 7</DataArray>"
                   "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">8</DataArray>"
                   "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">12</DataArray></Cells></Piece>"
                   "</UnstructuredGrid><AppendedData encoding=\"raw\">\n _";
  be += std::string("\0\0\0\x60", 4);  // 96 bytes, big-endian UInt32
  const float corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& c : corners)
    for (const float f : c) {
      uint32_t b;
      std::memcpy(&b, &f, 4);
      for (int i = 3; i >= 0; --i) be += static_cast<char>((b >> (8 * i)) & 0xff);
    }
  be += "\n</AppendedData></VTKFile>\n";
  const ReadResult r = read_vtu("be.vtu", be, ReadOptions{});
  ASSERT_EQ(r.mesh.num_vertices(), 16);
  ASSERT_EQ(r.mesh.num_hexes(), 2);
  EXPECT_EQ(r.mesh.hex_vertex(HexId(1), 0), VertexId(8));  // the second piece's ids are shifted
  EXPECT_EQ(r.mesh.point(VertexId(6))[2], 1.0);
  EXPECT_EQ(r.mesh.point(VertexId(15))[2], 2.0);
}

// Each of these made VTK 9.1's reader crash (SIGSEGV, SIGFPE), abort on a 2^63-byte
// allocation, or report INTERNAL; we refuse each with Format and say where.
TEST(ReadVtu, CorruptedBlocksAreRefusedNamingThePlace) {
  const auto message = [](const std::string& name) {
    const std::string path = test_data("bad/" + name);
    try {
      read_vtu(path, slurp(path), ReadOptions{});
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), name.rfind("unsupported_", 0) == 0 ? ErrorCode::Unsupported : ErrorCode::Format) << e.what();
      return std::string(e.what()).substr(path.size());
    }
    ADD_FAILURE() << name << " was accepted";
    return std::string();
  };
  EXPECT_NE(message("vtu_offset_plus_one.vtu").find(":11: Points DataArray 'Points': the last block (3386706919782612993 bytes) is larger"), std::string::npos);
  EXPECT_NE(message("vtu_block_size_zero.vtu").find(":7: CellData DataArray 'mat': the compression header declares blocks of 0 bytes (appended data at byte 1585)"), std::string::npos);
  EXPECT_NE(message("vtu_block_count_absurd.vtu").find("4611686018427387904 blocks, more than the file can hold"),
            std::string::npos);
  EXPECT_NE(message("vtu_block_size_2e63.vtu").find("header declares 9223372036854775808 bytes but 3 Int32"),
            std::string::npos);
  EXPECT_NE(message("vtu_header_type_bit_flipped.vtu").find(":1: header_type='UInt65' must be UInt32 or UInt64"),
            std::string::npos);
  EXPECT_NE(message("vtu_zlib_corrupt.vtu").find("compressed block 0: corrupt data"), std::string::npos);
  EXPECT_NE(message("vtu_raw_size_too_big.vtu").find("header declares 2147483632 bytes but 3 Int32"), std::string::npos);
  EXPECT_NE(message("vtu_appended_truncated.vtu").find("does not end with </AppendedData>"), std::string::npos);
  EXPECT_NE(message("vtu_base64_bad_character.vtu").find("not base64"), std::string::npos);
  EXPECT_NE(message("vtu_entity_expansion.vtu").find(":2: a DOCTYPE declaration"), std::string::npos);
  EXPECT_NE(message("vtu_offset_past_end.vtu").find("offset 99999999999 lies past the end"), std::string::npos);
  EXPECT_NE(message("vtu_offsets_decreasing.vtu").find("offset 1 (4) is smaller than the one before (8)"),
            std::string::npos);
  EXPECT_NE(message("vtu_too_many_values.vtu").find("more values than the 36 expected"), std::string::npos);
  EXPECT_NE(message("vtu_absurd_points.vtu").find("cannot fit"), std::string::npos);
  EXPECT_NE(message("unsupported_vtu_lz4.vtu").find("vtkLZ4DataCompressor"), std::string::npos);
}

TEST(ReadVtu, MutatedFilesReadOrThrowFormat) {
  uint64_t state = 2024;
  int rejected = 0;
  for (const std::string& path : seeds()) {
    const std::string original = slurp(path);
    for (int i = 0; i < 150; ++i) {
      std::string s = original;
      for (int e = 0; e < 1 + static_cast<int>(next_random(state) % 3); ++e) {
        const size_t at = next_random(state) % s.size();
        if (next_random(state) % 4 == 0)
          s.resize(at);
        else if (!s.empty())
          s[at] = static_cast<char>(s[at] ^ (1 << (next_random(state) % 8)));
        if (s.empty()) break;
      }
      try {
        read_vtu("m.vtu", s, ReadOptions{});
      } catch (const Error& e) {
        ++rejected;
        ASSERT_TRUE(e.code() == ErrorCode::Format || e.code() == ErrorCode::Unsupported) << e.what();
        ASSERT_EQ(std::string(e.what()).rfind("m.vtu:", 0), 0u) << e.what();
      } catch (const std::exception& e) {
        FAIL() << path << " mutation " << i << ": escaped " << e.what();
      }
    }
  }
  EXPECT_GT(rejected, 1000);
}

}  // namespace
}  // namespace hxs
