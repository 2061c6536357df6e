// SPDX-License-Identifier: BSD-3-Clause
#include "core/parallel_chunks.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hxs {

int resolve_thread_count(int requested, int64_t num_chunks) {
  int64_t n = requested > 0 ? requested : static_cast<int64_t>(std::thread::hardware_concurrency());
  n = std::min<int64_t>(std::max<int64_t>(n, 1), std::max<int64_t>(num_chunks, 1));
  return static_cast<int>(n);
}

void parallel_chunks(int64_t num_chunks, int threads, const Progress& progress, const char* stage,
                     const std::function<void(int64_t chunk)>& work) {
  progress.report(0.0, stage);
  if (num_chunks <= 0) {
    progress.report(1.0, stage);
    return;
  }
  std::atomic<int64_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  // Takes and runs the next chunk; false when none is left or the work stopped. The first
  // failure is kept and stops everyone.
  auto run_next_chunk = [&]() -> bool {
    if (stop.load(std::memory_order_relaxed)) return false;
    const int64_t chunk = next.fetch_add(1, std::memory_order_relaxed);
    if (chunk >= num_chunks) return false;
    try {
      work(chunk);
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
      return false;
    }
    return true;
  };
  auto run = [&] {
    while (run_next_chunk()) done.fetch_add(1, std::memory_order_relaxed);
  };

  const int count = resolve_thread_count(threads, num_chunks);
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<size_t>(count - 1));
  try {
    for (int t = 1; t < count; ++t) helpers.emplace_back(run);
  } catch (...) {
    // Could not start a thread: run with those that did start.
  }

  // The calling thread works too, and between its chunks reports progress about once per
  // percent (the callback may be slow, e.g. in Python).
  int64_t reported_percent = 0;
  std::exception_ptr cancelled;
  while (run_next_chunk()) {
    const int64_t finished = done.fetch_add(1, std::memory_order_relaxed) + 1;
    const int64_t percent = finished * 100 / num_chunks;
    if (percent > reported_percent) {
      reported_percent = percent;
      try {
        progress.report(static_cast<double>(finished) / static_cast<double>(num_chunks), stage);
      } catch (...) {
        cancelled = std::current_exception();
        stop = true;
        break;
      }
    }
  }
  for (std::thread& t : helpers) t.join();
  if (failure) std::rethrow_exception(failure);
  if (cancelled) std::rethrow_exception(cancelled);
  progress.report(1.0, stage);
}

void parallel_ranges(int64_t n, int64_t grain, int threads, const Progress& progress, const char* stage,
                     const std::function<void(int64_t begin, int64_t end)>& work) {
  grain = std::max<int64_t>(grain, 1);
  const int64_t pieces = n > 0 ? (n + grain - 1) / grain : 0;
  parallel_chunks(pieces, threads, progress, stage,
                  [&](int64_t piece) { work(piece * grain, std::min(n, (piece + 1) * grain)); });
}

}  // namespace hxs
