// SPDX-License-Identifier: BSD-3-Clause
// The documented size limits of a mesh, in one place: topology stores 32-bit indices, so a
// mesh has at most 2^31-1 vertices, hexes, edges and quads. Vertex and hex counts are checked
// up front, where they are first known (the C API before copying caller arrays, readers at a
// file's declared counts, HexMesh itself); edges and quads when the topology is built.
#pragma once
#include <cstdint>
#include <string>

#include "core/error.hpp"

namespace hxs {

inline constexpr int64_t kMaxMeshEntities = 2147483647;  // 2^31 - 1

/// Throws Error(Unsupported, "<where>: <count> <what>; a mesh holds at most 2^31-1") when
/// count exceeds kMaxMeshEntities. `where` may be "" (no prefix).
inline void require_mesh_limit(int64_t count, const char* what, const std::string& where = "") {
  if (count > kMaxMeshEntities)
    throw Error(ErrorCode::Unsupported, (where.empty() ? std::string() : where + ": ") + std::to_string(count) + " " +
                                            what + "; a mesh holds at most 2^31-1 (2147483647)");
}

}  // namespace hxs
