// SPDX-License-Identifier: BSD-3-Clause
// One zlib stream (as VTK's vtkZLibDataCompressor writes each block) decompressed through
// Debian's zlib, with the output bounded by what the caller expects.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace hxs {

/// deflate expands at most about 1032:1, so a block that claims more cannot be genuine;
/// readers refuse such headers before reading anything.
inline constexpr size_t kZlibMaxExpansion = 1032;

/// Decompresses the zlib stream `in`, which must hold exactly one complete stream producing
/// exactly `expected` bytes, appended to `out`. Memory grows with the output actually
/// produced (never beyond `expected`). Returns "" on success, else what went wrong
/// ("corrupt data: invalid distance too far back", "it holds 12 bytes, not 4096", ...).
std::string zlib_inflate(std::string_view in, size_t expected, std::string& out);

}  // namespace hxs
