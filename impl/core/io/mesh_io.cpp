// SPDX-License-Identifier: BSD-3-Clause
// Format detection and dispatch to the per-format readers and writers.
#include "core/io/mesh_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string_view>

#include "core/error.hpp"
#include "core/io/read_file_bytes.hpp"
#include "core/io/read_legacy_vtk.hpp"
#include "core/io/read_medit.hpp"
#include "core/io/read_ovm.hpp"
#include "core/io/text_scanner.hpp"
#include "core/io/validate_data_arrays.hpp"
#include "core/io/write_legacy_vtk.hpp"
#include "core/io/write_medit.hpp"
#include "core/io/write_ovm.hpp"
#if HXS_HAVE_VTK
#include "core/io/vtk_unstructured_grid_io.hpp"
#endif
#if HXS_HAVE_OPENMESH
#include "core/io/openmesh_triangle_surface_io.hpp"
#endif

namespace hxs {
namespace {

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext;
}

bool starts_with_nocase(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && iequals(text.substr(0, prefix.size()), prefix);
}

// The first token that is not inside a '#' comment line.
std::string_view first_token(std::string_view head) {
  size_t i = 0;
  while (i < head.size()) {
    const char c = head[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else if (c == '#') {
      while (i < head.size() && head[i] != '\n') ++i;
    } else {
      break;
    }
  }
  size_t end = i;
  while (end < head.size() && head[end] != ' ' && head[end] != '\t' && head[end] != '\n' && head[end] != '\r') ++end;
  return head.substr(i, end - i);
}

// Format from the first bytes; Auto if they do not tell. Throws Unsupported for formats
// recognised but not read (so a user learns why, instead of a parse error).
MeshFormat format_from_content(const std::string& path, std::string_view head) {
  if (head.size() >= 3 && head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
  size_t i = 0;
  while (i < head.size() && (head[i] == ' ' || head[i] == '\t' || head[i] == '\n' || head[i] == '\r')) ++i;
  const std::string_view text = head.substr(i);
  if (starts_with_nocase(text, "# vtk DataFile")) return MeshFormat::VtkLegacy;
  if (starts_with_nocase(text, "<?xml") || starts_with_nocase(text, "<VTKFile")) return MeshFormat::Vtu;
  const std::string_view token = first_token(text);
  if (iequals(token, "MeshVersionFormatted")) return MeshFormat::Medit;
  if (iequals(token, "OVM")) return MeshFormat::Ovm;
  if (iequals(token, "MFEM"))
    throw Error(ErrorCode::Unsupported, path + ": MFEM mesh files are not supported (convert to .vtk or .mesh)");
  if (token == "$MeshFormat")
    throw Error(ErrorCode::Unsupported, path + ": Gmsh .msh files are not supported (convert to .vtk or .mesh)");
  return MeshFormat::Auto;
}

MeshFormat detect(const std::string& path, std::string_view head) {
  const MeshFormat by_content = format_from_content(path, head);
  if (by_content != MeshFormat::Auto) return by_content;
  if (lower_extension(path) == "meshb")
    throw Error(ErrorCode::Unsupported, path + ": binary MEDIT (.meshb) files are not supported; use ASCII .mesh");
  const MeshFormat by_extension = mesh_format_from_extension(path);
  if (by_extension != MeshFormat::Auto) return by_extension;
  throw Error(ErrorCode::Format, path + ": cannot tell the mesh format: the content is not a known header and the "
                                        "extension is not .vtk, .vtu, .mesh or .ovm");
}

void check_format_value(MeshFormat format) {
  switch (format) {
    case MeshFormat::Auto:
    case MeshFormat::VtkLegacy:
    case MeshFormat::Vtu:
    case MeshFormat::Medit:
    case MeshFormat::Ovm:
      return;
  }
  throw Error(ErrorCode::InvalidArgument, "unknown mesh format " + std::to_string(static_cast<int>(format)));
}

#if !HXS_HAVE_VTK
[[noreturn]] void no_vtk(const std::string& path) {
  throw Error(ErrorCode::Unsupported, path + ": .vtu needs the VTK part, which this build does not have");
}
#endif

}  // namespace

MeshFormat mesh_format_from_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "vtk") return MeshFormat::VtkLegacy;
  if (ext == "vtu") return MeshFormat::Vtu;
  if (ext == "mesh") return MeshFormat::Medit;
  if (ext == "ovm") return MeshFormat::Ovm;
  return MeshFormat::Auto;
}

const char* mesh_format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Auto:
      return "auto";
    case MeshFormat::VtkLegacy:
      return "vtk";
    case MeshFormat::Vtu:
      return "vtu";
    case MeshFormat::Medit:
      return "medit";
    case MeshFormat::Ovm:
      return "ovm";
  }
  return "unknown";
}

MeshFormat detect_mesh_format(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorCode::Io, path + ": cannot open: " + std::strerror(errno));
  char head[512];
  ssize_t got;
  do {
    got = ::read(fd, head, sizeof head);
  } while (got < 0 && errno == EINTR);
  const int err = errno;
  ::close(fd);
  if (got < 0) throw Error(ErrorCode::Io, path + ": cannot read: " + std::strerror(err));
  return detect(path, std::string_view(head, static_cast<size_t>(got)));
}

ReadResult read_hex_mesh(const std::string& path, const ReadOptions& options) {
  check_format_value(options.format);
  const std::string bytes = read_file_bytes(path);
  const MeshFormat format = options.format != MeshFormat::Auto
                                ? options.format
                                : detect(path, std::string_view(bytes).substr(0, 512));
  switch (format) {
    case MeshFormat::VtkLegacy:
      return read_legacy_vtk(path, bytes, options);
    case MeshFormat::Medit:
      return read_medit(path, bytes);
    case MeshFormat::Ovm:
      return read_ovm(path, bytes);
    case MeshFormat::Vtu:
#if HXS_HAVE_VTK
      return read_vtu(path, bytes, options);
#else
      no_vtk(path);
#endif
    case MeshFormat::Auto:
      break;
  }
  throw Error(ErrorCode::Internal, path + ": no reader for the detected format");
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const WriteOptions& options) {
  check_format_value(options.format);
  const MeshFormat format = options.format != MeshFormat::Auto ? options.format : mesh_format_from_extension(path);
  if (format == MeshFormat::Auto)
    throw Error(ErrorCode::InvalidArgument,
                path + ": cannot tell the format from the extension; use .vtk, .vtu, .mesh or .ovm or set the format");
  validate_data_arrays(mesh, options.arrays);
  switch (format) {
    case MeshFormat::VtkLegacy:
      write_legacy_vtk(path, mesh, options.arrays, options.binary);
      return;
    case MeshFormat::Medit:
      write_medit(path, mesh);
      return;
    case MeshFormat::Ovm:
      write_ovm(path, mesh);
      return;
    case MeshFormat::Vtu:
#if HXS_HAVE_VTK
      write_vtu(path, mesh, options.arrays);
      return;
#else
      no_vtk(path);
#endif
    case MeshFormat::Auto:
      break;
  }
}

TriangleSurface read_triangle_surface(const std::string& path) {
#if HXS_HAVE_OPENMESH
  return read_triangle_surface_openmesh(path);
#else
  throw Error(ErrorCode::Unsupported, path + ": reading triangle surfaces needs the OpenMesh part, which this build "
                                             "does not have");
#endif
}

}  // namespace hxs
