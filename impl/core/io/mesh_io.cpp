// SPDX-License-Identifier: BSD-3-Clause
// Format detection and dispatch to the per-format readers and writers.
#include "core/io/mesh_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <string_view>

#include "core/error.hpp"
#include "core/io/gmsh_io.hpp"
#include "core/io/read_file_bytes.hpp"
#include "core/io/write_abaqus.hpp"
#include "core/io/read_legacy_vtk.hpp"
#include "core/io/read_medit.hpp"
#include "core/io/read_ovm.hpp"
#include "core/io/read_vtu.hpp"
#include "core/io/surface_readers.hpp"
#include "core/io/text_scanner.hpp"
#include "core/io/validate_data_arrays.hpp"
#include "core/io/write_legacy_vtk.hpp"
#include "core/io/write_medit.hpp"
#include "core/io/write_ovm.hpp"
#if HXS_HAVE_VTK
#include "core/io/vtk_unstructured_grid_io.hpp"
#endif
#if HXS_HAVE_EXODUS
#include "core/io/exodus_mesh_io.hpp"
#endif
#if HXS_HAVE_CGNS
#include "core/io/cgns_mesh_io.hpp"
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
  if (token == "$MeshFormat") return MeshFormat::Gmsh;
  // NetCDF classic/64-bit offset: Exodus II. HDF5 and ADF: CGNS, or Exodus on NetCDF-4.
  if (head.substr(0, 3) == "CDF") return MeshFormat::Exodus;
  if (head.substr(0, 8) == "\x89HDF\r\n\x1a\n") {
    const std::string ext = lower_extension(path);
    return ext == "cgns" ? MeshFormat::Cgns : MeshFormat::Exodus;
  }
  if (head.find("ADF Database Version") != std::string_view::npos) return MeshFormat::Cgns;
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
    case MeshFormat::Gmsh:
    case MeshFormat::Exodus:
    case MeshFormat::Cgns:
    case MeshFormat::Abaqus:
      return;
  }
  throw Error(ErrorCode::InvalidArgument, "unknown mesh format " + std::to_string(static_cast<int>(format)));
}

#if !HXS_HAVE_VTK
[[noreturn]] void no_vtk(const std::string& path) {
  throw Error(ErrorCode::Unsupported, path + ": .vtu needs the VTK part, which this build does not have");
}
#endif
#if !HXS_HAVE_EXODUS
[[noreturn]] void no_exodus(const std::string& path) {
  throw Error(ErrorCode::Unsupported, path + ": Exodus II needs libexodusii, which this build does not have");
}
#endif
#if !HXS_HAVE_CGNS
[[noreturn]] void no_cgns(const std::string& path) {
  throw Error(ErrorCode::Unsupported, path + ": CGNS needs libcgns, which this build does not have");
}
#endif

// Element blocks travel through the VTK formats as an integer cell array.
constexpr const char* kBlockArray = "block_id";

void blocks_from_block_array(ReadResult& r) {
  if (!r.sets.element_blocks.empty()) return;
  for (const DataArray& a : r.arrays) {
    if (!a.on_cells || a.name != kBlockArray || a.components != 1 || a.type == DataType::Float64) continue;
    std::map<int64_t, ElementBlock> blocks;
    for (size_t h = 0; h < a.values.size(); ++h) {
      const int64_t id = static_cast<int64_t>(a.values[h]);
      if (id >= 1) blocks[id].hexes.push_back(static_cast<int64_t>(h));
    }
    for (auto& [id, b] : blocks) {
      b.id = id;
      r.sets.element_blocks.push_back(std::move(b));
    }
    return;
  }
}

std::vector<DataArray> arrays_with_blocks(const HexMesh& mesh, const WriteOptions& options) {
  std::vector<DataArray> arrays = options.arrays;
  if (options.sets.element_blocks.empty()) return arrays;
  for (const DataArray& a : arrays)
    if (a.on_cells && a.name == kBlockArray) return arrays;  // the caller's own wins
  DataArray b;
  b.name = kBlockArray;
  b.on_cells = true;
  b.type = DataType::Int32;
  b.values.assign(static_cast<size_t>(mesh.num_hexes()), 0.0);
  for (const ElementBlock& block : options.sets.element_blocks)
    for (const int64_t h : block.hexes) b.values[static_cast<size_t>(h)] = static_cast<double>(block.id);
  arrays.push_back(std::move(b));
  return arrays;
}

}  // namespace

MeshFormat mesh_format_from_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "vtk") return MeshFormat::VtkLegacy;
  if (ext == "vtu") return MeshFormat::Vtu;
  if (ext == "mesh") return MeshFormat::Medit;
  if (ext == "ovm") return MeshFormat::Ovm;
  if (ext == "msh") return MeshFormat::Gmsh;
  if (ext == "exo" || ext == "e" || ext == "ex2" || ext == "g" || ext == "gen") return MeshFormat::Exodus;
  if (ext == "cgns") return MeshFormat::Cgns;
  if (ext == "inp") return MeshFormat::Abaqus;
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
    case MeshFormat::Gmsh:
      return "gmsh";
    case MeshFormat::Exodus:
      return "exodus";
    case MeshFormat::Cgns:
      return "cgns";
    case MeshFormat::Abaqus:
      return "abaqus";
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

namespace {

ReadResult read_by_format(const std::string& path, const std::string& bytes, MeshFormat format,
                          const ReadOptions& options) {
  switch (format) {
    case MeshFormat::VtkLegacy:
      return read_legacy_vtk(path, bytes, options);
    case MeshFormat::Medit:
      return read_medit(path, bytes);
    case MeshFormat::Ovm:
      return read_ovm(path, bytes);
    case MeshFormat::Gmsh:
      return read_gmsh(path, bytes);
    case MeshFormat::Vtu:
      return read_vtu(path, bytes, options);
    case MeshFormat::Exodus:
#if HXS_HAVE_EXODUS
      return read_exodus(path, bytes);
#else
      no_exodus(path);
#endif
    case MeshFormat::Cgns:
#if HXS_HAVE_CGNS
      return read_cgns(path, bytes);
#else
      no_cgns(path);
#endif
    case MeshFormat::Abaqus:
      throw Error(ErrorCode::Unsupported, path + ": Abaqus .inp files are written, not read");
    case MeshFormat::Auto:
      break;
  }
  throw Error(ErrorCode::Internal, path + ": no reader for the detected format");
}

}  // namespace

ReadResult read_hex_mesh(const std::string& path, const ReadOptions& options) {
  check_format_value(options.format);
  const std::string bytes = read_file_bytes(path);
  const MeshFormat format = options.format != MeshFormat::Auto
                                ? options.format
                                : detect(path, std::string_view(bytes).substr(0, 512));
  ReadResult r = read_by_format(path, bytes, format, options);
  if (format == MeshFormat::VtkLegacy || format == MeshFormat::Vtu) blocks_from_block_array(r);
  return r;
}

void write_hex_mesh(const std::string& path, const HexMesh& mesh, const WriteOptions& options) {
  check_format_value(options.format);
  const MeshFormat format = options.format != MeshFormat::Auto ? options.format : mesh_format_from_extension(path);
  if (format == MeshFormat::Auto)
    throw Error(ErrorCode::InvalidArgument,
                path + ": cannot tell the format from the extension; use .vtk, .vtu, .mesh, .ovm, .msh, .exo, .cgns or "
                       ".inp or set the format");
  validate_data_arrays(mesh, options.arrays);
  validate_mesh_sets(mesh, options.sets);
  switch (format) {
    case MeshFormat::VtkLegacy:
      write_legacy_vtk(path, mesh, arrays_with_blocks(mesh, options), options.binary);
      return;
    case MeshFormat::Medit:
      write_medit(path, mesh, options.sets);
      return;
    case MeshFormat::Gmsh:
      write_gmsh(path, mesh, options.sets, options.gmsh_version);
      return;
    case MeshFormat::Abaqus:
      write_abaqus(path, mesh, options.sets);
      return;
    case MeshFormat::Exodus:
#if HXS_HAVE_EXODUS
      write_exodus(path, mesh, options.sets, options.arrays);
      return;
#else
      no_exodus(path);
#endif
    case MeshFormat::Cgns:
#if HXS_HAVE_CGNS
      write_cgns(path, mesh, options.sets);
      return;
#else
      no_cgns(path);
#endif
    case MeshFormat::Ovm:
      write_ovm(path, mesh);
      return;
    case MeshFormat::Vtu:
#if HXS_HAVE_VTK
      write_vtu(path, mesh, arrays_with_blocks(mesh, options));
      return;
#else
      no_vtk(path);
#endif
    case MeshFormat::Auto:
      break;
  }
}

TriangleSurface read_triangle_surface(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw Error(ErrorCode::InvalidArgument, path + ": unknown surface extension '" + ext + "'; use .off, .obj, .stl or .ply");
  const std::string bytes = read_file_bytes(path);
  if (ext == "off") return read_off(path, bytes);
  if (ext == "obj") return read_obj(path, bytes);
  if (ext == "stl") return read_stl(path, bytes);
  return read_ply(path, bytes);
}

}  // namespace hxs
