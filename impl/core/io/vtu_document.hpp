// SPDX-License-Identifier: BSD-3-Clause
// The XML structure of a VTK XML unstructured grid (.vtu), as far as the reader uses it:
// the VTKFile attributes, each Piece's counts and DataArray elements (attributes, inline
// text, line), and where the appended data section lies. Parsed by expat
// (expat_vtu_document.cpp); nothing is decoded here, read_vtu.cpp does that.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hxs {

/// One <DataArray> (or <Array>) element.
struct VtuArray {
  std::string name;
  std::string type;    ///< "Float64", "Int32", ..., as written
  std::string format;  ///< "ascii", "binary" or "appended"
  int64_t components = 1;
  int64_t tuples = -1;  ///< NumberOfTuples if given
  int64_t offset = -1;  ///< offset attribute (appended data), -1 if absent
  std::string text;     ///< character data directly inside the element (inline data)
  int64_t line = 0;     ///< line of its start tag
};

struct VtuPiece {
  int64_t num_points = -1;
  int64_t num_cells = -1;
  int64_t line = 0;
  bool has_points = false;
  VtuArray points;
  std::vector<VtuArray> cells;  ///< connectivity, offsets, types (and faces, faceoffsets)
  std::vector<VtuArray> point_data;
  std::vector<VtuArray> cell_data;
};

struct VtuDocument {
  std::string type;  ///< VTKFile type attribute
  std::string version;
  bool big_endian = false;
  int header_bytes = 4;   ///< header_type UInt32 (default) or UInt64
  std::string compressor;  ///< "" or the compressor's class name
  std::vector<VtuPiece> pieces;
  int64_t field_arrays = 0;  ///< arrays in the dataset's FieldData (ignored)
  bool has_appended = false;
  bool appended_base64 = false;
  std::string_view appended;  ///< the bytes after '_' up to </AppendedData>
  size_t appended_start = 0;  ///< file offset of appended[0]
};

/// Parses the XML of `bytes` (named `file` in messages). Throws Error(Format, "file:line:
/// problem") for XML that is not well formed (expat's message and line), a DOCTYPE (refused:
/// VTU files have none, and it would open the door to entity expansion), a root that is not
/// VTKFile, elements or attributes of the wrong shape (counts that are not non-negative
/// integers, a DataArray outside a Piece section, ...), an appended section that does not
/// start with '_' or is not followed by </AppendedData></VTKFile>.
VtuDocument parse_vtu_document(const std::string& file, std::string_view bytes);

}  // namespace hxs
