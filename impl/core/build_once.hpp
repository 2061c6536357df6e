// SPDX-License-Identifier: BSD-3-Clause
// A value built once on first use, safe to request from many threads, whose failure is kept
// too. Nothing is thrown through std::call_once: libstdc++ leaves the flag unusable when the
// callable throws under some thread libraries, and the second caller then hangs (seen under
// ThreadSanitizer with a hex that repeats a vertex). So the build runs under a mutex, the
// value is published through an atomic pointer (later calls take no lock), and a failure
// that depends only on the input (hxs::Error other than Cancelled) is kept and reported to
// every later call. A cancellation or std::bad_alloc is passed on and not kept: the next call
// builds again.
#pragma once
#include <atomic>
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
  /// The value `build()` returned (a std::unique_ptr<T>), built on the first successful call;
  /// a kept failure is rethrown as hxs::Error with its code and message (any exception other
  /// than hxs::Error and std::bad_alloc is kept as Error(Internal)).
  template <class Build>
  const T& get(Build&& build) const {
    if (const T* ready = ready_.load(std::memory_order_acquire)) return *ready;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!value_ && !failed_) {
      try {
        value_ = build();
        ready_.store(value_.get(), std::memory_order_release);
      } catch (const Error& e) {
        if (e.code() == ErrorCode::Cancelled) throw;
        keep(e.code(), e.what());
      } catch (const std::bad_alloc&) {
        throw;
      } catch (const std::exception& e) {
        keep(ErrorCode::Internal, e.what());
      }
    }
    if (value_) return *value_;
    throw Error(code_, message_);
  }

 private:
  void keep(ErrorCode code, const std::string& message) const {
    failed_ = true;
    code_ = code;
    message_ = message;
  }
  mutable std::mutex mutex_;
  mutable std::atomic<const T*> ready_{nullptr};
  mutable std::unique_ptr<T> value_;
  mutable bool failed_ = false;
  mutable ErrorCode code_ = ErrorCode::Internal;
  mutable std::string message_;
};

}  // namespace hxs
