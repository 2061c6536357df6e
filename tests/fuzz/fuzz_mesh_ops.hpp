// SPDX-License-Identifier: BSD-3-Clause
// What the fuzz targets do with a mesh that was accepted: validation, and for small meshes
// topology, structure extraction and quality, all of which must end normally or with an
// hxs::Error of a caller-visible kind (never Internal, never another exception).
#pragma once
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"
#include "core/hex_mesh.hpp"

namespace hxs::fuzz {

/// Aborts (so libFuzzer records the input) unless `e` is a kind bad input may produce.
inline void expect_input_error(const Error& e) {
  switch (e.code()) {
    case ErrorCode::Format:
    case ErrorCode::Unsupported:
    case ErrorCode::InvalidMesh:
    case ErrorCode::InvalidArgument:
    case ErrorCode::OutOfRange:
      return;
    default:
      std::fprintf(stderr, "unexpected error code %d: %s\n", static_cast<int>(e.code()), e.what());
      std::abort();
  }
}

/// Validation, structure and quality on `mesh` (structure and quality only up to a few
/// hundred hexes, so each input stays fast).
void run_mesh_operations(const HexMesh& mesh);

}  // namespace hxs::fuzz
