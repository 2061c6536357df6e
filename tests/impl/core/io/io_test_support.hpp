// SPDX-License-Identifier: BSD-3-Clause
// Shared by the io tests: a scratch folder per test, the MANIFEST of the shared data, and
// exact mesh comparison.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/io/mesh_io.hpp"

namespace hxs::io_test {

inline std::string shared(const std::string& relative) { return std::string(HXS_SHARED_DATA_DIR) + "/" + relative; }
inline std::string test_data(const std::string& relative) { return std::string(HXS_TEST_DATA_DIR) + "/" + relative; }

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// SplitMix64: a deterministic stream of pseudo-random numbers for the mutation tests.
inline uint64_t next_random(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

inline void spit(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

/// A fresh folder for one test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("hxs_io_" + std::to_string(::getpid()) + "_" + (info ? std::string(info->test_suite_name()) + "_" + info->name() : "x"));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  /// Names of the entries in the folder (to check that no temporary file was left behind).
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) out.push_back(e.path().filename().string());
    return out;
  }

 private:
  std::filesystem::path path_;
};

/// One row of ../shared/data/MANIFEST.md.
struct ManifestRow {
  std::string file;
  std::string format;
  int64_t vertices = -1;
  int64_t hexes = 0;   // "hex:N"
  int64_t tets = 0;    // "tet:N" (8-node cells stored as type 10 in the files concerned)
  int64_t quads = 0;   // "quad(bnd):N"
  int64_t triangles = 0;  // "tri:N"
};

inline std::vector<ManifestRow> read_manifest() {
  std::ifstream in(shared("MANIFEST.md"));
  std::vector<ManifestRow> rows;
  std::string line;
  auto count = [](const std::string& cells, const char* key) -> int64_t {
    std::smatch m;
    if (std::regex_search(cells, m, std::regex(std::string(key) + ":(\\d+)"))) return std::stoll(m[1]);
    return 0;
  };
  while (std::getline(in, line)) {
    if (line.rfind("| hex/", 0) != 0 && line.rfind("| surf/", 0) != 0) continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    std::string col;
    while (std::getline(ss, col, '|')) {
      const size_t a = col.find_first_not_of(' ');
      const size_t b = col.find_last_not_of(' ');
      cols.push_back(a == std::string::npos ? "" : col.substr(a, b - a + 1));
    }
    if (cols.size() < 9) continue;
    ManifestRow r;
    r.file = cols[1];
    r.format = cols[2];
    if (cols[7] != "-") r.vertices = std::stoll(cols[7]);
    r.hexes = count(cols[8], "hex");
    r.tets = count(cols[8], "tet");
    r.quads = count(cols[8], "quad\\(bnd\\)");
    r.triangles = count(cols[8], "tri");
    rows.push_back(r);
  }
  return rows;
}

inline void expect_same_mesh(const HexMesh& a, const HexMesh& b, const std::string& what) {
  ASSERT_EQ(a.num_vertices(), b.num_vertices()) << what;
  ASSERT_EQ(a.num_hexes(), b.num_hexes()) << what;
  // Exact: writers use %.17g (or binary doubles), so every coordinate must come back bit-equal.
  for (size_t i = 0; i < a.coordinates().size(); ++i)
    ASSERT_EQ(a.coordinates()[i], b.coordinates()[i]) << what << ": coordinate " << i;
  EXPECT_EQ(a.hexes(), b.hexes()) << what;
}

inline bool has_note(const ReadResult& r, const std::string& text) {
  for (const std::string& n : r.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace hxs::io_test
