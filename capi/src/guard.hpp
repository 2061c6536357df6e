// SPDX-License-Identifier: BSD-3-Clause
// The C boundary's guard: argument checks, error mapping and the thread-local last error.
#pragma once
#include <algorithm>
#include <cstring>
#include <new>
#include <string>
#include <type_traits>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "api_structs.hpp"
#include "hexstruct/hexstruct.h"

namespace hxs::capi {

void set_last_error(const std::string& message) noexcept;

/// Runs f, mapping every exception to a status and recording its message. Nothing unwinds.
template <class F>
hxs_status guarded(F&& f) noexcept {
  try {
    f();
    return HXS_OK;
  } catch (const hxs::Error& e) {
    set_last_error(e.what());
    return static_cast<hxs_status>(e.code());
  } catch (const std::bad_alloc&) {
    set_last_error("out of memory");
    return HXS_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    set_last_error(std::string("internal error: ") + e.what());
    return HXS_ERROR_INTERNAL;
  } catch (...) {
    set_last_error("internal error: unknown exception");
    return HXS_ERROR_INTERNAL;
  }
}

[[noreturn]] void fail(hxs::ErrorCode code, const std::string& message);

inline void require(const void* pointer, const char* name) {
  if (!pointer) fail(hxs::ErrorCode::InvalidArgument, std::string(name) + " is NULL");
}

/// Checks a handle's magic tag (cleared on destroy), so NULL, stale and foreign pointers give
/// HXS_ERROR_INVALID_HANDLE (best effort).
template <class Handle>
const Handle& deref(const Handle* handle) {
  if (!handle) fail(hxs::ErrorCode::InvalidHandle, std::string(Handle::kTypeName) + " handle is NULL");
  if (handle->magic != Handle::kMagic)
    fail(hxs::ErrorCode::InvalidHandle, std::string(Handle::kTypeName) + " handle is stale or not a " +
                                            Handle::kTypeName);
  return *handle;
}

/// The size-query-then-copy protocol: out == NULL reports the size only; a capacity below the
/// size returns HXS_ERROR_BUFFER_TOO_SMALL, sets *out_required and writes nothing.
template <class T, class U>
void copy_out(const U* source, size_t count, T* out, hxs_id capacity, hxs_id* out_required) {
  if (!out && !out_required) fail(hxs::ErrorCode::InvalidArgument, "both the output buffer and out_required are NULL");
  if (out_required) *out_required = static_cast<hxs_id>(count);
  if (!out) return;
  if (capacity < 0 || static_cast<size_t>(capacity) < count)
    fail(hxs::ErrorCode::BufferTooSmall, "buffer holds " + std::to_string(capacity) + " values, " +
                                             std::to_string(count) + " needed");
  std::copy(source, source + count, out);
}

/// Copies a string into a caller buffer by the same protocol (the size includes the NUL).
void copy_string(const std::string& text, char* out, size_t capacity, size_t* out_required);

/// The sizes of T this library accepts: every size a release has shipped (api_structs.hpp).
/// Anything else is HXS_ERROR_VERSION_MISMATCH, with the sizes known.
template <class T>
void check_struct_size(const T* given, const char* name) {
  size_t count = 0;
  const ShippedSize* sizes = shipped_sizes(given, &count);
  for (size_t i = 0; i < count; ++i)
    if (given->struct_size == sizes[i].size) return;
  std::string known;
  for (size_t i = 0; i < count; ++i)
    known += (i ? ", " : "") + std::to_string(sizes[i].size) + " (" + sizes[i].version + ")";
  fail(hxs::ErrorCode::VersionMismatch, std::string(name) + "->struct_size is " + std::to_string(given->struct_size) +
                                            "; this library accepts " + known + " (call the _init function first)");
}

/// The release whose size the caller's struct has ("0.1", "0.2", ...); nullptr for NULL or
/// a size no release shipped.
template <class T>
const char* shipped_version(const T* given) {
  if (!given) return nullptr;
  size_t count = 0;
  const ShippedSize* sizes = shipped_sizes(given, &count);
  for (size_t i = 0; i < count; ++i)
    if (given->struct_size == sizes[i].size) return sizes[i].version;
  return nullptr;
}

/// Options structs: the caller's fields inside struct_size over the defaults of the matching
/// _init function, so an older caller's shorter struct gets defaults for the newer fields.
/// NULL = all defaults.
template <class Options>
Options read_options(const Options* given, void (*init)(Options*), const char* name) {
  Options result;
  init(&result);
  if (!given) return result;
  check_struct_size(given, name);
  std::memcpy(static_cast<void*>(&result), given, given->struct_size);
  result.struct_size = sizeof(Options);
  return result;
}

/// Report structs: checks the caller's struct_size before anything is computed or written.
template <class Report>
void check_report(const Report* report, const char* name) {
  require(report, name);
  check_struct_size(report, name);
}

/// Reports whose older layouts are all prefixes of today's have no translation
/// (api_structs.hpp declares the ones that do).
template <class Report>
bool write_older_layout(Report*, const Report&) {
  return false;
}

/// Writes `full` into the caller's report, only its struct_size bytes (an older caller's
/// shorter struct gets the fields it knows; one whose arrays were shorter gets them cut, by
/// write_older_layout); struct_size itself is left as the caller set it.
template <class Report>
void write_report(Report* report, const Report& full) {
  if (write_older_layout(report, full)) return;
  const size_t size = report->struct_size;
  std::memcpy(static_cast<void*>(report), &full, size);
  report->struct_size = size;
}

/// The one adaptor from a C progress callback (hxs_progress_fn + user_data) to hxs::Progress:
/// a non-zero return cancels. A NULL callback gives an empty Progress.
inline hxs::Progress to_progress(hxs_progress_fn callback, void* user_data) {
  if (!callback) return hxs::Progress();
  return hxs::Progress([callback, user_data](double fraction, const char* stage) {
    return callback(fraction, stage, user_data) != 0;
  });
}

/// Converts a caller count, refusing negatives.
inline size_t checked_count(hxs_id count, const char* name) {
  if (count < 0) fail(hxs::ErrorCode::InvalidArgument, std::string(name) + " is negative (" + std::to_string(count) + ")");
  return static_cast<size_t>(count);
}

}  // namespace hxs::capi
