// SPDX-License-Identifier: BSD-3-Clause
// The whole content of a file in one read, for the in-memory readers.
#pragma once
#include <string>

namespace hxs {

/// The bytes of `path`. Throws Error(Io, "path: cannot open: <errno text>") if it cannot be
/// opened or read (also for a directory).
std::string read_file_bytes(const std::string& path);

}  // namespace hxs
