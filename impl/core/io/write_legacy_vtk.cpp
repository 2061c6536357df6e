// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/write_legacy_vtk.hpp"

#include <cstdint>
#include <limits>

#include "core/error.hpp"
#include "core/io/atomic_file_writer.hpp"
#include "core/io/unstructured_cell_types.hpp"

namespace hxs {
namespace {

std::string encode_name(const std::string& name) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : name) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c <= 0x20 || c >= 0x7f || c == '%') {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

const char* type_name(DataType t) {
  return t == DataType::Int32 ? "int" : t == DataType::Int64 ? "vtktypeint64" : "double";
}

void write_values(AtomicFileWriter& w, const std::vector<double>& values, int per_line, bool binary,
                  DataType type = DataType::Float64) {
  if (binary) {
    for (const double v : values) {
      if (type == DataType::Int32)
        w.write_big_endian_int32(static_cast<int32_t>(v));
      else if (type == DataType::Int64)
        w.write_big_endian_int64(static_cast<int64_t>(v));
      else
        w.write_big_endian_double(v);
    }
    w.write('\n');
    return;
  }
  if (type != DataType::Float64) {
    for (size_t i = 0; i < values.size(); ++i) {
      w.write_int(static_cast<int64_t>(values[i]));
      w.write((i + 1) % static_cast<size_t>(per_line) == 0 || i + 1 == values.size() ? '\n' : ' ');
    }
    return;
  }
  for (size_t i = 0; i < values.size(); ++i) {
    w.write_double(values[i]);
    w.write((i + 1) % static_cast<size_t>(per_line) == 0 || i + 1 == values.size() ? '\n' : ' ');
  }
}

void write_association(AtomicFileWriter& w, const std::vector<DataArray>& arrays, bool on_cells, int64_t count,
                       bool binary) {
  int64_t scalars = 0, fields = 0;
  for (const DataArray& a : arrays)
    if (a.on_cells == on_cells) (a.components == 1 ? scalars : fields)++;
  if (scalars + fields == 0) return;
  w.write(on_cells ? "CELL_DATA " : "POINT_DATA ");
  w.write_int(count);
  w.write('\n');
  for (const DataArray& a : arrays) {
    if (a.on_cells != on_cells || a.components != 1) continue;
    w.write("SCALARS ");
    w.write(encode_name(a.name));
    w.write(' ');
    w.write(type_name(a.type));
    w.write(" 1\nLOOKUP_TABLE default\n");
    write_values(w, a.values, 1, binary, a.type);
  }
  if (fields == 0) return;
  w.write("FIELD FieldData ");
  w.write_int(fields);
  w.write('\n');
  for (const DataArray& a : arrays) {
    if (a.on_cells != on_cells || a.components == 1) continue;
    w.write(encode_name(a.name));
    w.write(' ');
    w.write_int(a.components);
    w.write(' ');
    w.write_int(count);
    w.write(' ');
    w.write(type_name(a.type));
    w.write('\n');
    write_values(w, a.values, a.components, binary, a.type);
  }
}

}  // namespace

void write_legacy_vtk(const std::string& path, const HexMesh& mesh, const std::vector<DataArray>& arrays,
                      bool binary) {
  const int64_t nv = mesh.num_vertices();
  const int64_t nh = mesh.num_hexes();
  if (binary && (nv > std::numeric_limits<int32_t>::max() || nh > std::numeric_limits<int32_t>::max() / 9))
    throw Error(ErrorCode::Unsupported, path + ": a binary legacy VTK body stores ids in 32 bits; this mesh (" +
                                            std::to_string(nv) + " vertices, " + std::to_string(nh) +
                                            " hexes) is too large for it, write ASCII or .vtu");
  AtomicFileWriter w(path);
  w.write("# vtk DataFile Version 3.0\nhexstruct hex mesh\n");
  w.write(binary ? "BINARY\n" : "ASCII\n");
  w.write("DATASET UNSTRUCTURED_GRID\nPOINTS ");
  w.write_int(nv);
  w.write(" double\n");
  write_values(w, mesh.coordinates(), 3, binary);
  w.write("CELLS ");
  w.write_int(nh);
  w.write(' ');
  w.write_int(9 * nh);
  w.write('\n');
  const std::vector<int64_t>& hexes = mesh.hexes();
  for (int64_t h = 0; h < nh; ++h) {
    if (binary) {
      w.write_big_endian_int32(8);
      for (int k = 0; k < 8; ++k) w.write_big_endian_int32(static_cast<int32_t>(hexes[static_cast<size_t>(8 * h + k)]));
    } else {
      w.write('8');
      for (int k = 0; k < 8; ++k) {
        w.write(' ');
        w.write_int(hexes[static_cast<size_t>(8 * h + k)]);
      }
      w.write('\n');
    }
  }
  if (binary) w.write('\n');
  w.write("CELL_TYPES ");
  w.write_int(nh);
  w.write('\n');
  for (int64_t h = 0; h < nh; ++h) {
    if (binary)
      w.write_big_endian_int32(vtk_cell::kHexahedron);
    else
      w.write("12\n");
  }
  if (binary) w.write('\n');
  write_association(w, arrays, false, nv, binary);
  write_association(w, arrays, true, nh, binary);
  w.commit();
}

}  // namespace hxs
