// SPDX-License-Identifier: BSD-3-Clause
// Runs independent chunks of work on a few std::threads. Which thread runs which chunk is not
// fixed, so callers write each chunk's result to its own slot and combine the slots in chunk
// order afterwards: the outcome then does not depend on the number of threads.
#pragma once
#include <cstdint>
#include <functional>

#include "core/progress.hpp"

namespace hxs {

/// The number of threads `requested` means (0 = all hardware threads), at most `num_chunks`
/// and at least 1.
int resolve_thread_count(int requested, int64_t num_chunks);

/// Calls work(c) once for every chunk c in [0, num_chunks), on resolve_thread_count(threads,
/// num_chunks) threads including the calling one. `progress` is called on the calling thread
/// only, with the fraction of chunks done and `stage`; when it cancels, the remaining chunks are
/// skipped and Error(Cancelled) is thrown after all threads have stopped. An exception from
/// work() stops the run likewise and is rethrown.
void parallel_chunks(int64_t num_chunks, int threads, const Progress& progress, const char* stage,
                     const std::function<void(int64_t chunk)>& work);

/// parallel_chunks() over the index range [0, n) cut into pieces of `grain` indices:
/// work(begin, end) once per piece.
void parallel_ranges(int64_t n, int64_t grain, int threads, const Progress& progress, const char* stage,
                     const std::function<void(int64_t begin, int64_t end)>& work);

}  // namespace hxs
