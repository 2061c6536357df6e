// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/block_lattice_io.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"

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

std::string xml_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

void check_blocks(const HexMesh& mesh, const std::vector<BlockLatticeData>& blocks,
                  const std::vector<BlockConnectionData>& connections) {
  for (size_t b = 0; b < blocks.size(); ++b) {
    const BlockLatticeData& l = blocks[b];
    const auto& d = l.dims;
    if (d[0] < 1 || d[1] < 1 || d[2] < 1 ||
        l.vertices.size() != static_cast<size_t>((d[0] + 1) * (d[1] + 1) * (d[2] + 1)) ||
        l.hexes.size() != static_cast<size_t>(d[0] * d[1] * d[2]))
      throw Error(ErrorCode::InvalidArgument, "block " + std::to_string(b) + ": sizes do not match its dims");
    for (const int64_t v : l.vertices)
      if (v < 0 || v >= mesh.num_vertices())
        throw Error(ErrorCode::InvalidArgument, "block " + std::to_string(b) + ": vertex " + std::to_string(v) + " of " +
                                                    std::to_string(mesh.num_vertices()));
    for (const int64_t h : l.hexes)
      if (h < 0 || h >= mesh.num_hexes())
        throw Error(ErrorCode::InvalidArgument, "block " + std::to_string(b) + ": hex " + std::to_string(h) + " of " +
                                                    std::to_string(mesh.num_hexes()));
  }
  for (const BlockConnectionData& c : connections)
    for (const int64_t b : c.block)
      if (b < 0 || b >= static_cast<int64_t>(blocks.size()))
        throw Error(ErrorCode::InvalidArgument, "a connection names block " + std::to_string(b));
}

void write_vts(const std::string& path, const HexMesh& mesh, const BlockLatticeData& l) {
  AtomicFileWriter w(path);
  std::string extent = "0 " + std::to_string(l.dims[0]) + " 0 " + std::to_string(l.dims[1]) + " 0 " + std::to_string(l.dims[2]);
  w.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n");
  w.write("<StructuredGrid WholeExtent=\"" + extent + "\">\n<Piece Extent=\"" + extent + "\">\n");
  w.write("<PointData>\n<DataArray type=\"Int64\" Name=\"vertex_id\" format=\"ascii\">\n");
  for (size_t i = 0; i < l.vertices.size(); ++i) {
    w.write_int(l.vertices[i]);
    w.write((i + 1) % 12 == 0 ? '\n' : ' ');
  }
  w.write("\n</DataArray>\n</PointData>\n<CellData>\n<DataArray type=\"Int64\" Name=\"hex_id\" format=\"ascii\">\n");
  for (size_t i = 0; i < l.hexes.size(); ++i) {
    w.write_int(l.hexes[i]);
    w.write((i + 1) % 12 == 0 ? '\n' : ' ');
  }
  w.write("\n</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const int64_t v : l.vertices) {
    const auto p = mesh.point(VertexId(v));
    w.write_double(p[0]);
    w.write(' ');
    w.write_double(p[1]);
    w.write(' ');
    w.write_double(p[2]);
    w.write('\n');
  }
  w.write("</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n");
  w.commit();
}

void write_vtm(const std::string& path, const HexMesh& mesh, const std::vector<BlockLatticeData>& blocks) {
  const std::string stem = path.substr(0, path.size() - 4);
  const std::string folder = stem + "_blocks";
  const size_t slash = folder.find_last_of('/');
  const std::string folder_name = slash == std::string::npos ? folder : folder.substr(slash + 1);
  if (::mkdir(folder.c_str(), 0777) != 0 && errno != EEXIST)
    throw Error(ErrorCode::Io, folder + ": cannot create: " + std::strerror(errno));
  for (size_t b = 0; b < blocks.size(); ++b) write_vts(folder + "/block_" + std::to_string(b) + ".vts", mesh, blocks[b]);
  AtomicFileWriter w(path);
  w.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
          "<vtkMultiBlockDataSet>\n");
  for (size_t b = 0; b < blocks.size(); ++b) {
    w.write("<DataSet index=\"" + std::to_string(b) + "\" name=\"" + xml_escape(blocks[b].name) + "\" file=\"" +
            xml_escape(folder_name) + "/block_" + std::to_string(b) + ".vts\"/>\n");
  }
  w.write("</vtkMultiBlockDataSet>\n</VTKFile>\n");
  w.commit();
}

}  // namespace

void write_block_lattices(const std::string& path, const HexMesh& mesh, const std::vector<BlockLatticeData>& blocks,
                          const std::vector<BlockConnectionData>& connections) {
  check_blocks(mesh, blocks, connections);
  const std::string ext = lower_extension(path);
  if (ext == "vtm") {
    write_vtm(path, mesh, blocks);
    return;
  }
  if (ext == "cgns") {
#if HXS_HAVE_CGNS
    write_block_lattices_cgns(path, mesh, blocks, connections);
    return;
#else
    throw Error(ErrorCode::Unsupported, path + ": CGNS needs libcgns, which this build does not have");
#endif
  }
  throw Error(ErrorCode::InvalidArgument, path + ": block lattices are written as .vtm or .cgns");
}

}  // namespace hxs
