// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <stdexcept>
#include <string>

namespace hxs {

/// Failure kinds; the numeric values equal the C ABI's pinned HXS_ERROR_* codes.
enum class ErrorCode : int {
  InvalidArgument = 1,
  InvalidHandle = 2,
  OutOfRange = 3,
  BufferTooSmall = 4,
  OutOfMemory = 5,
  InvalidMesh = 6,
  Format = 7,
  Io = 8,
  NotConverged = 9,
  Unsupported = 10,
  VersionMismatch = 11,
  Cancelled = 12,
  Internal = 13,
};

/// The one exception type impl/ throws for caller-visible failures. The message names the
/// problem precisely ("a.vtk:1042: hex 17 uses vertex 90210 of 4096").
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace hxs
