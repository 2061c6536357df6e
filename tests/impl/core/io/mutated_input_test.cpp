// SPDX-License-Identifier: BSD-3-Clause
// Deterministic mutation testing of the hand-written readers: small valid files with bytes
// flipped, inserted, deleted or the file cut short must either read or throw hxs::Error with
// a message naming the file and line; nothing else may escape (run under the sanitizers, nothing may
// crash or read out of bounds either).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "core/io/read_legacy_vtk.hpp"
#include "core/io/read_medit.hpp"
#include "core/io/read_ovm.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "io_test_support.hpp"

namespace hxs {
namespace {

using io_test::ScratchDir;
using io_test::slurp;
using io_test::next_random;

std::string mutate(const std::string& in, uint64_t& state) {
  std::string s = in;
  const int edits = 1 + static_cast<int>(next_random(state) % 3);
  static const char kInteresting[] = "0123456789-+.eE \n\t#nanifNAN%\xff";
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const size_t at = next_random(state) % s.size();
    switch (next_random(state) % 5) {
      case 0:
        s[at] = static_cast<char>(next_random(state) & 0xff);
        break;
      case 1:
        s[at] = kInteresting[next_random(state) % (sizeof kInteresting - 1)];
        break;
      case 2:
        s.insert(at, 1, kInteresting[next_random(state) % (sizeof kInteresting - 1)]);
        break;
      case 3:
        s.erase(at, 1 + next_random(state) % 8);
        break;
      default:
        s.resize(at);
        break;
    }
  }
  return s;
}

TEST(MutatedInput, ReadersNeverFailOtherwiseThanWithAnError) {
  ScratchDir dir;
  const HexMesh mesh = fixtures::grid(2, 1, 1, 0.2, 9);
  WriteOptions w;
  w.arrays = {DataArray{"q", true, 1, {0.5, 1.5}}, DataArray{"d", false, 3, std::vector<double>(36, 0.25)}};
  std::vector<std::string> seeds;
  for (const char* name : {"a.vtk", "b.vtk", "c.mesh", "d.ovm"}) {
    w.binary = std::string(name) == "b.vtk";
    write_hex_mesh(dir.file(name), mesh, w);
    seeds.push_back(dir.file(name));
  }
  for (const char* name : {"two_hexes_v51_binary.vtk", "two_hexes_v51_ascii.vtk", "mixed_cells.vtk", "variants.mesh"})
    seeds.push_back(io_test::test_data(name));
  uint64_t state = 12345;
  int rejected = 0, accepted = 0;
  for (const std::string& seed : seeds) {
    const std::string original = slurp(seed);
    const std::string ext = seed.substr(seed.find_last_of('.'));
    const std::string label = "mutant" + ext;
    // The parsers work on bytes in memory: no disk traffic for thousands of variants.
    const auto parse = [&](const std::string& bytes) {
      if (ext == ".vtk") return read_legacy_vtk(label, bytes, ReadOptions{});
      if (ext == ".mesh") return read_medit(label, bytes);
      return read_ovm(label, bytes);
    };
    for (int i = 0; i < 400; ++i) {
      const std::string bytes = mutate(original, state);
      try {
        const ReadResult r = parse(bytes);
        EXPECT_LE(r.mesh.num_hexes(), 3) << seed;
        ++accepted;
      } catch (const Error& e) {
        ++rejected;
        const std::string what = e.what();
        ASSERT_EQ(what.rfind(label + ":", 0), 0u) << what;
        ASSERT_TRUE(what.size() > label.size() + 1 && std::isdigit(static_cast<unsigned char>(what[label.size() + 1])))
            << "no line number: " << what;
        ASSERT_TRUE(e.code() == ErrorCode::Format || e.code() == ErrorCode::Unsupported) << e.what();
      } catch (const std::exception& e) {
        FAIL() << seed << " mutation " << i << ": escaped " << e.what();
      }
    }
  }
  // Most mutations break something and a few are harmless (a changed digit).
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(accepted, 50);
}

}  // namespace
}  // namespace hxs
