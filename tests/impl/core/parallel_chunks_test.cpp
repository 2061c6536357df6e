// SPDX-License-Identifier: BSD-3-Clause
#include "core/parallel_chunks.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"

namespace hxs {
namespace {

TEST(ParallelChunks, RunsEveryChunkOnceForAnyThreadCount) {
  for (int threads : {0, 1, 2, 5, 64}) {
    std::vector<std::atomic<int>> runs(1000);
    parallel_chunks(1000, threads, {}, "test", [&](int64_t c) { runs[static_cast<size_t>(c)]++; });
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads;
  }
  parallel_chunks(0, 4, {}, "empty", [](int64_t) { FAIL(); });
}

TEST(ParallelChunks, ResolvesThreadCounts) {
  EXPECT_EQ(resolve_thread_count(3, 100), 3);
  EXPECT_EQ(resolve_thread_count(8, 2), 2);
  EXPECT_EQ(resolve_thread_count(5, 0), 1);
  EXPECT_GE(resolve_thread_count(0, 1000), 1);
}

TEST(ParallelChunks, ProgressIsMonotoneAndEndsAtOne) {
  std::vector<double> seen;
  Progress progress([&](double f, const char*) {
    seen.push_back(f);
    return false;
  });
  parallel_chunks(500, 2, progress, "test", [](int64_t) {});
  ASSERT_GE(seen.size(), 2u);  // at least the start and the end (helpers may do all the chunks)
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_LE(seen[i - 1], seen[i]);
}

TEST(ParallelChunks, CancellingStopsEarlyAndThrowsCancelled) {
  for (int threads : {1, 2}) {
    std::atomic<int> ran{0};
    int calls = 0;
    // With helpers the chunks may all be done before the calling thread reports a second
    // time (on a loaded machine), so there the very first report cancels.
    const int cancel_at = threads == 1 ? 3 : 1;
    Progress progress([&](double, const char*) { return ++calls >= cancel_at; });
    try {
      parallel_chunks(100000, threads, progress, "test", [&](int64_t) { ran++; });
      FAIL() << "not cancelled";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Cancelled);
    }
    // On one thread the third report (at 2%) stops the run.
    if (threads == 1) EXPECT_EQ(ran.load(), 2000);
  }
}

TEST(ParallelChunks, WorkExceptionsReachTheCaller) {
  EXPECT_THROW(parallel_chunks(100, 3, {}, "test",
                               [](int64_t c) {
                                 if (c == 42) throw std::runtime_error("chunk 42");
                               }),
               std::runtime_error);
}

}  // namespace
}  // namespace hxs
