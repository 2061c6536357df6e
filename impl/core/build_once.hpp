// SPDX-License-Identifier: BSD-3-Clause
// A value built once on first use, safe to request from many threads, whose failure is kept
// too. Nothing may throw through std::call_once: libstdc++ leaves the flag unusable when the
// callable throws under some thread libraries, and the second caller then hangs (seen under
// ThreadSanitizer with a hex that repeats a vertex). So the build runs inside a noexcept
// callable that catches its failure, and every later call reports the same failure again.
#pragma once
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <string>

#include "core/error.hpp"

namespace hxs {

template <class T>
class BuildOnce {
 public:
  /// The value `build()` returned (a std::unique_ptr<T>), built on the first call;
  /// rethrows that call's failure on every call: hxs::Error with its code and message,
  /// std::bad_alloc, and any other exception as Error(Internal).
  template <class Build>
  const T& get(Build&& build) const {
    std::call_once(once_, [&]() noexcept {
      try {
        value_ = build();
      } catch (const Error& e) {
        code_ = e.code();
        message_ = e.what();
      } catch (const std::bad_alloc&) {
        out_of_memory_ = true;
      } catch (const std::exception& e) {
        message_ = e.what();
      } catch (...) {
        message_ = "unknown exception";
      }
    });
    if (value_) return *value_;
    if (out_of_memory_) throw std::bad_alloc();
    throw Error(code_, message_);
  }

 private:
  mutable std::once_flag once_;
  mutable std::unique_ptr<T> value_;
  mutable ErrorCode code_ = ErrorCode::Internal;
  mutable std::string message_;
  mutable bool out_of_memory_ = false;
};

}  // namespace hxs
