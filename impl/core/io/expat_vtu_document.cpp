// SPDX-License-Identifier: BSD-3-Clause
#include <expat.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstring>

#include "core/error.hpp"
#include "core/io/text_scanner.hpp"
#include "core/io/vtu_document.hpp"

namespace hxs {
namespace {

enum class Section { None, PointData, CellData, Points, Cells, FieldData, Other };

// Expat is C: handlers must not throw through it. They record the first problem and stop
// the parser; parse_vtu_document throws it afterwards.
struct ParseState {
  const std::string* file = nullptr;
  XML_Parser parser = nullptr;
  VtuDocument doc;
  std::vector<std::string> path;  // names of the open elements
  int64_t error_line = 0;
  std::string error;
  bool saw_root = false;
  bool saw_grid = false;
  bool saw_appended = false;
  std::string appended_encoding;
  Section section = Section::None;
  size_t section_depth = 0;
  VtuArray* array = nullptr;  // the DataArray being read
  size_t array_depth = 0;

  int64_t line() const { return static_cast<int64_t>(XML_GetCurrentLineNumber(parser)); }
  void fail(const std::string& problem) {
    if (error.empty()) {
      error = problem;
      error_line = line();
    }
    XML_StopParser(parser, XML_FALSE);
  }
};

const char* attribute(const XML_Char** attrs, const char* name) {
  for (int i = 0; attrs[i]; i += 2)
    if (std::strcmp(attrs[i], name) == 0) return attrs[i + 1];
  return nullptr;
}

// A non-negative integer attribute, or -1 with the state failed.
int64_t count_attribute(ParseState& s, const XML_Char** attrs, const char* element, const char* name, bool required,
                        int64_t fallback) {
  const char* v = attribute(attrs, name);
  if (!v) {
    if (required) s.fail(std::string("<") + element + "> has no " + name + " attribute");
    return required ? -1 : fallback;
  }
  std::string_view text = v;
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  int64_t n = -1;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 0) {
    s.fail(std::string("<") + element + "> " + name + "=" + quote_token(v) + " is not a non-negative integer");
    return -1;
  }
  return n;
}

void start_vtkfile(ParseState& s, const XML_Char** attrs) {
  VtuDocument& d = s.doc;
  const char* type = attribute(attrs, "type");
  d.type = type ? type : "";
  if (d.type != "UnstructuredGrid")
    return s.fail("VTKFile type=" + quote_token(d.type) + " is not supported: hex meshes are UnstructuredGrid");
  const char* version = attribute(attrs, "version");
  d.version = version ? version : "";
  const char* order = attribute(attrs, "byte_order");
  const std::string byte_order = order ? order : "LittleEndian";
  if (byte_order == "BigEndian")
    d.big_endian = true;
  else if (byte_order != "LittleEndian")
    return s.fail("byte_order=" + quote_token(byte_order) + " must be LittleEndian or BigEndian");
  const char* header = attribute(attrs, "header_type");
  const std::string header_type = header ? header : "UInt32";
  if (header_type == "UInt64")
    d.header_bytes = 8;
  else if (header_type == "UInt32")
    d.header_bytes = 4;
  else
    return s.fail("header_type=" + quote_token(header_type) + " must be UInt32 or UInt64");
  const char* compressor = attribute(attrs, "compressor");
  d.compressor = compressor ? compressor : "";
}

void start_array(ParseState& s, const XML_Char** attrs, std::vector<VtuArray>& into) {
  into.emplace_back();
  VtuArray& a = into.back();
  a.line = s.line();
  const char* name = attribute(attrs, "Name");
  a.name = name ? name : "";
  const char* type = attribute(attrs, "type");
  if (!type) return s.fail("<DataArray> has no type attribute");
  a.type = type;
  const char* format = attribute(attrs, "format");
  a.format = format ? format : "ascii";
  if (a.format != "ascii" && a.format != "binary" && a.format != "appended")
    return s.fail("<DataArray> format=" + quote_token(a.format) + " must be ascii, binary or appended");
  a.components = count_attribute(s, attrs, "DataArray", "NumberOfComponents", false, 1);
  a.tuples = count_attribute(s, attrs, "DataArray", "NumberOfTuples", false, -1);
  if (a.format == "appended") a.offset = count_attribute(s, attrs, "DataArray", "offset", true, -1);
  if (a.components == 0 || a.components > (int64_t(1) << 20))
    s.fail("<DataArray> NumberOfComponents must be between 1 and 2^20, not " + std::to_string(a.components));
  s.array = &a;
  s.array_depth = s.path.size() - 1;  // its ancestors; the element itself is on the path
}

void XMLCALL on_start(void* user, const XML_Char* name, const XML_Char** attrs) {
  ParseState& s = *static_cast<ParseState*>(user);
  const std::string element = name;
  const size_t depth = s.path.size();  // of this element's parent chain
  s.path.push_back(element);
  if (!s.error.empty()) return;
  if (depth == 0) {
    if (element != "VTKFile") return s.fail("the root element is <" + element + ">, not <VTKFile>: not a VTK XML file");
    s.saw_root = true;
    return start_vtkfile(s, attrs);
  }
  const std::string& parent = s.path[depth - 1];
  if (depth == 1) {
    if (element == "UnstructuredGrid") {
      if (s.saw_grid) return s.fail("a second <UnstructuredGrid>");
      s.saw_grid = true;
    } else if (element == "AppendedData") {
      const char* encoding = attribute(attrs, "encoding");
      s.appended_encoding = encoding ? encoding : "";
      if (s.appended_encoding != "raw" && s.appended_encoding != "base64")
        return s.fail("<AppendedData> encoding=" + quote_token(s.appended_encoding) + " must be raw or base64");
      s.saw_appended = true;
      // Everything after this tag is data, not XML: parsing ends here.
      XML_StopParser(s.parser, XML_FALSE);
    }
    return;
  }
  if (depth == 2 && parent == "UnstructuredGrid") {
    if (element == "Piece") {
      s.doc.pieces.emplace_back();
      VtuPiece& p = s.doc.pieces.back();
      p.line = s.line();
      p.num_points = count_attribute(s, attrs, "Piece", "NumberOfPoints", true, -1);
      p.num_cells = count_attribute(s, attrs, "Piece", "NumberOfCells", true, -1);
    } else if (element == "FieldData") {
      s.section = Section::FieldData;
      s.section_depth = depth;
    }
    return;
  }
  if (depth == 3 && parent == "Piece" && s.path[1] == "UnstructuredGrid") {
    s.section = element == "PointData" ? Section::PointData
                : element == "CellData" ? Section::CellData
                : element == "Points"   ? Section::Points
                : element == "Cells"    ? Section::Cells
                                        : Section::Other;
    s.section_depth = depth;
    return;
  }
  const bool is_array = element == "DataArray" || element == "Array";
  if (!is_array || s.array || depth != s.section_depth + 1) return;  // InformationKey and the like: ignored
  if (s.section == Section::FieldData) {
    ++s.doc.field_arrays;
    return;
  }
  if (s.section == Section::None || s.section == Section::Other) return;
  VtuPiece& piece = s.doc.pieces.back();  // sections other than FieldData lie inside a Piece
  switch (s.section) {
    case Section::FieldData:
      return;
    case Section::PointData:
      return start_array(s, attrs, piece.point_data);
    case Section::CellData:
      return start_array(s, attrs, piece.cell_data);
    case Section::Cells:
      return start_array(s, attrs, piece.cells);
    case Section::Points: {
      if (piece.has_points) return s.fail("<Points> holds more than one DataArray");
      std::vector<VtuArray> one;
      start_array(s, attrs, one);
      piece.points = std::move(one.front());
      piece.has_points = true;
      s.array = s.error.empty() ? &piece.points : nullptr;
      return;
    }
    case Section::None:
    case Section::Other:
      return;
  }
}

void XMLCALL on_end(void* user, const XML_Char*) {
  ParseState& s = *static_cast<ParseState*>(user);
  s.path.pop_back();
  const size_t depth = s.path.size();
  if (s.array && depth == s.array_depth) s.array = nullptr;
  if (s.section != Section::None && depth == s.section_depth) s.section = Section::None;
}

void XMLCALL on_text(void* user, const XML_Char* text, int length) {
  ParseState& s = *static_cast<ParseState*>(user);
  // Only text directly inside the DataArray is data (not that of InformationKey children).
  if (s.array && s.path.size() == s.array_depth + 1 && length > 0) s.array->text.append(text, static_cast<size_t>(length));
}

void XMLCALL on_doctype(void* user, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  static_cast<ParseState*>(user)->fail("a DOCTYPE declaration: VTK XML files have none");
}

// Frees the parser on every path out.
class ExpatParser {
 public:
  ExpatParser() : p_(XML_ParserCreate(nullptr)) {}
  ExpatParser(const ExpatParser&) = delete;
  ExpatParser& operator=(const ExpatParser&) = delete;
  ~ExpatParser() {
    if (p_) XML_ParserFree(p_);
  }
  XML_Parser get() const { return p_; }

 private:
  XML_Parser p_;
};

bool only_blanks(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; });
}

}  // namespace

VtuDocument parse_vtu_document(const std::string& file, std::string_view bytes) {
  if (bytes.empty()) throw Error(ErrorCode::Format, file + ":1: empty file");
  // The XML ends with the AppendedData start tag when there is one: its content is binary.
  size_t xml_end = bytes.size();
  const size_t appended_tag = bytes.find("<AppendedData");
  if (appended_tag != std::string_view::npos) {
    const size_t close = bytes.find('>', appended_tag);
    xml_end = close == std::string_view::npos ? bytes.size() : close + 1;
  }
  ExpatParser parser;
  if (!parser.get()) throw Error(ErrorCode::OutOfMemory, file + ": cannot create an XML parser");
  ParseState s;
  s.file = &file;
  s.parser = parser.get();
  XML_SetUserData(s.parser, &s);
  XML_SetElementHandler(s.parser, on_start, on_end);
  XML_SetCharacterDataHandler(s.parser, on_text);
  XML_SetStartDoctypeDeclHandler(s.parser, on_doctype);
  const bool whole = appended_tag == std::string_view::npos;
  size_t fed = 0;
  // Fed in pieces: XML_Parse takes an int length.
  constexpr size_t kChunk = size_t(1) << 28;
  XML_Status status = XML_STATUS_OK;
  while (status == XML_STATUS_OK) {
    const size_t n = std::min(kChunk, xml_end - fed);
    const bool last = fed + n == xml_end;
    status = XML_Parse(s.parser, bytes.data() + fed, static_cast<int>(n), last && whole);
    fed += n;
    if (last) break;
  }
  if (!s.error.empty()) throw Error(ErrorCode::Format, file + ":" + std::to_string(s.error_line) + ": " + s.error);
  if (status != XML_STATUS_OK && !(s.saw_appended && XML_GetErrorCode(s.parser) == XML_ERROR_ABORTED))
    throw Error(ErrorCode::Format, file + ":" + std::to_string(XML_GetCurrentLineNumber(s.parser)) +
                                       ": not well-formed XML: " + XML_ErrorString(XML_GetErrorCode(s.parser)) +
                                       " (column " + std::to_string(XML_GetCurrentColumnNumber(s.parser) + 1) + ")");
  const std::string at_end = file + ":" + std::to_string(XML_GetCurrentLineNumber(s.parser)) + ": ";
  if (!s.saw_root) throw Error(ErrorCode::Format, at_end + "no <VTKFile> element");
  if (!s.saw_grid) throw Error(ErrorCode::Format, at_end + "no <UnstructuredGrid> before the end of the XML");
  if (s.doc.pieces.empty()) throw Error(ErrorCode::Format, at_end + "the UnstructuredGrid has no <Piece>");
  if (!whole && !s.saw_appended)
    throw Error(ErrorCode::Format, at_end + "the <AppendedData ...> start tag is malformed or not a child of VTKFile");
  VtuDocument doc = std::move(s.doc);
  if (s.saw_appended) {
    // "_" starts the data; the file ends with </AppendedData> and </VTKFile>.
    size_t at = xml_end;
    while (at < bytes.size() && (bytes[at] == ' ' || bytes[at] == '\t' || bytes[at] == '\n' || bytes[at] == '\r')) ++at;
    if (at >= bytes.size() || bytes[at] != '_')
      throw Error(ErrorCode::Format, at_end + "the appended data must start with '_' (byte " + std::to_string(at) + ")");
    const size_t data = at + 1;
    const size_t close = bytes.rfind("</AppendedData>");
    bool closed = close != std::string_view::npos && close >= data;
    if (closed) {
      std::string_view tail = bytes.substr(close + std::strlen("</AppendedData>"));
      while (!tail.empty() && only_blanks(tail.substr(0, 1))) tail.remove_prefix(1);
      closed = tail.substr(0, std::strlen("</VTKFile>")) == "</VTKFile>" &&
               only_blanks(tail.substr(std::strlen("</VTKFile>")));
    }
    if (!closed)
      throw Error(ErrorCode::Format, file + ": the file does not end with </AppendedData></VTKFile> after its " +
                                         "appended data (truncated?)");
    doc.has_appended = true;
    doc.appended_base64 = s.appended_encoding == "base64";
    doc.appended = bytes.substr(data, close - data);
    doc.appended_start = data;
  }
  return doc;
}

}  // namespace hxs
