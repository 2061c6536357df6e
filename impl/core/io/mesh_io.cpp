// SPDX-License-Identifier: BSD-3-Clause
// PLACEHOLDER until the format readers land: every call reports Unsupported.
#include "core/io/mesh_io.hpp"

#include "core/error.hpp"

namespace hxs {

MeshFormat detect_mesh_format(const std::string&) { throw Error(ErrorCode::Unsupported, "io not built yet"); }
MeshFormat mesh_format_from_extension(const std::string&) { throw Error(ErrorCode::Unsupported, "io not built yet"); }
const char* mesh_format_name(MeshFormat) { return "unknown"; }
ReadResult read_hex_mesh(const std::string&, const ReadOptions&) { throw Error(ErrorCode::Unsupported, "io not built yet"); }
void write_hex_mesh(const std::string&, const HexMesh&, const WriteOptions&) { throw Error(ErrorCode::Unsupported, "io not built yet"); }
TriangleSurface read_triangle_surface(const std::string&) { throw Error(ErrorCode::Unsupported, "io not built yet"); }

}  // namespace hxs
