// SPDX-License-Identifier: BSD-3-Clause
// Thread safety as hexstruct.h promises it (issue 14, item 11): "per handle" calls on distinct
// handles run concurrently, const calls on one shared handle too, and the last error is
// per thread. Run under ThreadSanitizer by scripts/test (the robustness_tsan_tests target of
// a small TSan build); in the ordinary build it checks the results agree with one thread's.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "robustness_support.hpp"

namespace robustness {
namespace {

constexpr int kThreads = 8;

const hxs::fixtures::BadMesh& grid() { return hxs::fixtures::bad_mesh("huge_power_of_two"); }

// What one thread computes on a mesh through const calls: counts, validation, quality,
// structure, a file written and read back. Returned as one hash.
uint64_t work(const hxs_mesh_t* m, const std::string& file) {
  hxs_id edges = 0, boundary = 0;
  EXPECT_EQ(hxs_mesh_num_edges(m, &edges), HXS_OK);
  EXPECT_EQ(hxs_mesh_num_boundary_quads(m, &boundary), HXS_OK);
  hxs_validation_report v;
  hxs_validation_report_init(&v);
  EXPECT_EQ(hxs_mesh_validate(m, &v), HXS_OK);
  hxs_quality_options qo;
  hxs_quality_options_init(&qo);
  qo.threads = 2;  // internal threads inside a caller's thread
  hxs_quality_report q;
  hxs_quality_report_init(&q);
  EXPECT_EQ(hxs_quality_evaluate(m, &qo, &q), HXS_OK);
  hxs_structure_t* raw = nullptr;
  EXPECT_EQ(hxs_structure_extract(m, nullptr, &raw), HXS_OK) << hxs_last_error();
  const Structure s(raw);
  const std::vector<hxs_id> components = copy_all<hxs_id>(s.get(), hxs_structure_copy_hex_components);
  EXPECT_EQ(hxs_mesh_write(m, file.c_str(), nullptr), HXS_OK) << hxs_last_error();
  const Mesh back = read(file);
  EXPECT_TRUE(back);
  uint64_t h = hash_bytes(&edges, sizeof edges);
  h = hash_bytes(&boundary, sizeof boundary, h);
  h = hash_bytes(&v, sizeof v, h);
  h = hash_bytes(&q, sizeof q, h);
  h = hash_values(components, h);
  return back ? mesh_hash(back.get()) ^ h : 0;
}

std::string file_for(int t) { return std::string(HXS_TEST_OUTPUT_DIR) + "/threads_" + std::to_string(t) + ".vtk"; }

TEST(ThreadSafety, DistinctHandlesOnManyThreads) {
  const Mesh reference = create(grid());
  const uint64_t want = work(reference.get(), file_for(99));
  std::vector<uint64_t> got(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 3; ++round) {
        const Mesh mine = create(grid());  // created, used and destroyed on this thread
        got[static_cast<size_t>(t)] = work(mine.get(), file_for(t));
      }
    });
  for (std::thread& t : threads) t.join();
  for (uint64_t h : got) EXPECT_EQ(h, want);
}

TEST(ThreadSafety, ConstCallsOnOneSharedHandle) {
  const uint64_t want = work(create(grid()).get(), file_for(98));
  const Mesh shared = create(grid());  // fresh: the threads race to build its topology
  std::vector<uint64_t> got(kThreads, 0);
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      ++ready;
      while (ready.load() < kThreads) std::this_thread::yield();  // start together
      got[static_cast<size_t>(t)] = work(shared.get(), file_for(t));
    });
  for (std::thread& t : threads) t.join();
  for (uint64_t h : got) EXPECT_EQ(h, want);
}

TEST(ThreadSafety, ConstCallsOnOneSharedStructure) {
  const Mesh mesh = create(grid());
  hxs_structure_t* raw = nullptr;
  ASSERT_EQ(hxs_structure_extract(mesh.get(), nullptr, &raw), HXS_OK);
  const Structure s(raw);
  const std::vector<hxs_id> want = copy_all<hxs_id>(s.get(), hxs_structure_copy_edge_vertices);
  std::vector<std::thread> threads;
  std::vector<int> same(kThreads, 0);
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      hxs_structure_summary sum;
      hxs_structure_summary_init(&sum);
      EXPECT_EQ(hxs_structure_get_summary(s.get(), &sum), HXS_OK);
      same[static_cast<size_t>(t)] = copy_all<hxs_id>(s.get(), hxs_structure_copy_edge_vertices) == want;
    });
  for (std::thread& t : threads) t.join();
  for (int v : same) EXPECT_TRUE(v);
}

// Issue 14, defect 8: a failing topology (a hex repeating a vertex) on one shared handle hung
// the second caller under TSan; now every thread gets the same INVALID_MESH.
TEST(ThreadSafety, FailingTopologyOnOneSharedHandle) {
  const Mesh bad = create(hxs::fixtures::bad_mesh("repeated_vertex"));
  ASSERT_TRUE(bad);
  std::vector<std::string> messages(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int k = 0; k < 20; ++k) {
        hxs_id n = 0;
        if (hxs_mesh_num_edges(bad.get(), &n) == HXS_ERROR_INVALID_MESH) messages[static_cast<size_t>(t)] = hxs_last_error();
        hxs_structure_t* s = nullptr;
        EXPECT_EQ(hxs_structure_extract(bad.get(), nullptr, &s), HXS_ERROR_INVALID_MESH);
        EXPECT_EQ(s, nullptr);
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& m : messages) EXPECT_NE(m.find("twice"), std::string::npos) << m;
}

TEST(ThreadSafety, LastErrorIsPerThread) {
  std::vector<std::string> messages(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      const std::string path = "/nonexistent/folder_" + std::to_string(t) + "/x.vtk";
      for (int k = 0; k < 50; ++k) {
        hxs_mesh_t* m = nullptr;
        EXPECT_NE(hxs_mesh_read(path.c_str(), nullptr, &m), HXS_OK);
        messages[static_cast<size_t>(t)] = hxs_last_error();
      }
    });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t)
    EXPECT_NE(messages[static_cast<size_t>(t)].find("folder_" + std::to_string(t) + "/"), std::string::npos)
        << messages[static_cast<size_t>(t)];
}

}  // namespace
}  // namespace robustness
