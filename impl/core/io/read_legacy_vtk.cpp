// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/read_legacy_vtk.hpp"

#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/mesh_limits.hpp"
#include "core/io/binary_scalar.hpp"
#include "core/io/hex_cell_filter.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

using Kind = ScalarKind;
using ValueType = ScalarType;

bool parse_value_type(std::string_view t, ValueType& out) { return scalar_type_from_name(ScalarNames::LegacyVtk, t, out); }

uint64_t load_big_endian(const char* p, int bytes) { return load_scalar_bits(p, bytes, true); }

double decode_real(const ValueType& t, const char* p) { return decode_scalar(t, p, true); }

bool fits(const ValueType& t, int64_t v) { return scalar_fits(t, v); }

// VTK's writer encodes blanks and other unsafe bytes in names as %XX.
std::string decode_name(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  for (size_t i = 0; i < token.size(); ++i) {
    if (token[i] == '%' && i + 2 < token.size() && hex(token[i + 1]) >= 0 && hex(token[i + 2]) >= 0) {
      out += static_cast<char>(hex(token[i + 1]) * 16 + hex(token[i + 2]));
      i += 2;
    } else {
      out += token[i];
    }
  }
  return out;
}

// Where a block of values sits: its header (for messages about the whole block and for
// binary bodies, whose bytes have no lines) and its first value (ASCII re-scans from there
// to name the line of one entry).
struct Section {
  size_t header = 0;
  size_t data = 0;
  bool present = false;
};

struct RawArray {
  DataArray array;
  size_t header = 0;
};

struct Association {
  bool active = false;
  bool on_cells = false;
  int64_t count = 0;
  size_t header = 0;
};

class LegacyVtkParser {
 public:
  LegacyVtkParser(const std::string& file, std::string_view bytes, const ReadOptions& options)
      : s_(file, bytes), options_(options) {}

  ReadResult parse();

 private:
  void parse_header();
  void parse_points();
  void parse_cells();
  void parse_cell_types();
  void parse_attribute(std::string_view keyword);
  void parse_field(bool dataset_level);
  void skip_metadata();
  ReadResult assemble();

  ValueType next_type(const char* what);
  void begin_data(const char* after_what);
  // Reads `count` values into `out` (as doubles); returns the offset of the first one.
  size_t read_reals(const ValueType& t, int64_t count, const char* what, bool finite_only, std::vector<double>& out);
  size_t read_ids(const ValueType& t, int64_t count, const char* what, std::vector<int64_t>& out);
  int64_t next_components(const char* what);
  // Offset of an entry for a message: the header of a binary block, the entry's token in an
  // ASCII one.
  size_t locate(const Section& section, int64_t token_index);

  TextScanner s_;
  const ReadOptions& options_;
  bool binary_ = false;
  ReadResult result_;

  Section points_section_;
  std::vector<double> points_;
  int64_t num_points_ = -1;

  Section cells_section_;
  bool new_layout_ = false;  // VTK 5.1 OFFSETS / CONNECTIVITY
  std::vector<int64_t> offsets_;
  std::vector<int64_t> connectivity_;
  Section types_section_;
  std::vector<int64_t> types_;

  Association association_;
  Association point_data_;
  Association cell_data_;
  std::vector<RawArray> arrays_;
  int64_t ignored_lookup_tables_ = 0;
};

ValueType LegacyVtkParser::next_type(const char* what) {
  const std::string_view t = s_.next_token(what);
  ValueType v;
  if (parse_value_type(t, v)) return v;
  if (iequals(t, "bit"))
    throw Error(ErrorCode::Unsupported, s_.message(std::string("bit arrays are not supported (") + what + ")"));
  if (iequals(t, "string") || iequals(t, "utf8_string") || iequals(t, "variant"))
    throw Error(ErrorCode::Unsupported,
                s_.message(std::string(quote_token(t)) + " arrays are not supported (" + what + ")"));
  s_.fail(std::string("unknown data type ") + quote_token(t) + " for " + what);
}

void LegacyVtkParser::begin_data(const char* after_what) {
  if (binary_) s_.skip_to_next_line(after_what);
}

size_t LegacyVtkParser::read_reals(const ValueType& t, int64_t count, const char* what, bool finite_only,
                                   std::vector<double>& out) {
  s_.check_fits(count, binary_ ? t.bytes : 2, what);
  out.resize(static_cast<size_t>(count));
  if (binary_) {
    const size_t start = s_.offset();
    const std::string_view block =
        s_.next_bytes(static_cast<size_t>(count) * static_cast<size_t>(t.bytes), what);
    for (int64_t i = 0; i < count; ++i) {
      out[static_cast<size_t>(i)] = decode_real(t, block.data() + i * t.bytes);
      if (finite_only && !std::isfinite(out[static_cast<size_t>(i)]))
        s_.fail_at(start, std::string(what) + " value " + std::to_string(i) + " is not finite");
    }
    return start;
  }
  size_t first = s_.offset();
  for (int64_t i = 0; i < count; ++i) {
    double v;
    if (t.kind == Kind::Float) {
      v = s_.next_double(what);
      if (finite_only && !std::isfinite(v)) s_.fail(std::string(what) + " value " + std::to_string(i) + " is not finite");
    } else {
      const int64_t n = s_.next_int(what);
      if (!fits(t, n)) s_.fail(std::to_string(n) + " does not fit the declared type of " + what);
      v = static_cast<double>(n);
    }
    if (i == 0) first = s_.token_start();
    out[static_cast<size_t>(i)] = v;
  }
  return first;
}

size_t LegacyVtkParser::read_ids(const ValueType& t, int64_t count, const char* what, std::vector<int64_t>& out) {
  if (t.kind == Kind::Float) s_.fail(std::string(what) + " must have an integer type");
  s_.check_fits(count, binary_ ? t.bytes : 2, what);
  out.resize(static_cast<size_t>(count));
  if (binary_) {
    const size_t start = s_.offset();
    const std::string_view block =
        s_.next_bytes(static_cast<size_t>(count) * static_cast<size_t>(t.bytes), what);
    const int shift = 64 - 8 * t.bytes;
    for (int64_t i = 0; i < count; ++i) {
      const uint64_t u = load_big_endian(block.data() + i * t.bytes, t.bytes);
      int64_t v;
      if (t.kind == Kind::Int) {
        v = static_cast<int64_t>(u << shift) >> shift;
      } else {
        if (u > static_cast<uint64_t>(INT64_MAX)) s_.fail_at(start, std::string(what) + " value out of range");
        v = static_cast<int64_t>(u);
      }
      out[static_cast<size_t>(i)] = v;
    }
    return start;
  }
  size_t first = s_.offset();
  for (int64_t i = 0; i < count; ++i) {
    const int64_t n = s_.next_int(what);
    if (!fits(t, n)) s_.fail(std::to_string(n) + " does not fit the declared type of " + what);
    out[static_cast<size_t>(i)] = n;
    if (i == 0) first = s_.token_start();
  }
  return first;
}

size_t LegacyVtkParser::locate(const Section& section, int64_t token_index) {
  if (binary_) return section.header;
  TextScanner probe(s_.file(), s_.text());  // leaves the parser's position alone
  return probe.token_offset(section.data, token_index);
}

int64_t LegacyVtkParser::next_components(const char* what) {
  const int64_t c = s_.next_int(what);
  if (c < 1 || c > (int64_t(1) << 20)) s_.fail(std::string(what) + " must be at least 1, found " + std::to_string(c));
  return c;
}

void LegacyVtkParser::parse_header() {
  const std::string_view magic = s_.next_line();
  constexpr std::string_view kMagic = "# vtk DataFile Version";
  if (s_.text().empty()) s_.fail("empty file");
  if (magic.size() < kMagic.size() || !iequals(magic.substr(0, kMagic.size()), kMagic))
    s_.fail("not a legacy VTK file: the first line must start with '# vtk DataFile Version'");
  s_.next_line();  // title: free text
  const size_t format_at = s_.offset();
  std::string_view format = s_.next_line();
  while (!format.empty() && (format.back() == ' ' || format.back() == '\t')) format.remove_suffix(1);
  while (!format.empty() && (format.front() == ' ' || format.front() == '\t')) format.remove_prefix(1);
  if (iequals(format, "ASCII"))
    binary_ = false;
  else if (iequals(format, "BINARY"))
    binary_ = true;
  else
    s_.fail_at(format_at, "line 3 must be ASCII or BINARY, found " + quote_token(format));
  const std::string_view dataset = s_.next_token("DATASET");
  if (!iequals(dataset, "DATASET")) s_.fail("expected DATASET, found " + quote_token(dataset));
  const std::string_view kind = s_.next_token("the dataset type");
  if (!iequals(kind, "UNSTRUCTURED_GRID"))
    s_.fail("dataset " + quote_token(kind) + " is not supported: hex meshes are UNSTRUCTURED_GRID");
}

void LegacyVtkParser::parse_points() {
  if (points_section_.present) s_.fail("a second POINTS section");
  points_section_.present = true;
  points_section_.header = s_.token_start();
  num_points_ = s_.next_count("the POINTS count");
  const std::string where = s_.file() + ":" + std::to_string(s_.line());
  const ValueType t = next_type("POINTS");
  begin_data("the POINTS line");
  if (num_points_ > INT64_MAX / 3) s_.fail("POINTS count is absurd");
  points_section_.data = s_.offset();
  // Coordinates are checked here rather than in the assembly: the failing token is at hand.
  s_.check_fits(3 * num_points_, binary_ ? t.bytes : 2, "coordinate");
  require_mesh_limit(num_points_, "points", where);  // a file that can hold them: the limit
  points_.resize(static_cast<size_t>(3 * num_points_));
  if (binary_) {
    const std::string_view block =
        s_.next_bytes(static_cast<size_t>(3 * num_points_) * static_cast<size_t>(t.bytes), "the POINTS block");
    for (int64_t i = 0; i < 3 * num_points_; ++i) {
      const double v = decode_real(t, block.data() + i * t.bytes);
      if (!std::isfinite(v))
        s_.fail_at(points_section_.header, "point " + std::to_string(i / 3) + " has a non-finite coordinate " +
                                               std::string(1, "xyz"[i % 3]));
      points_[static_cast<size_t>(i)] = v;
    }
    return;
  }
  for (int64_t i = 0; i < 3 * num_points_; ++i) {
    const double v = (t.kind == Kind::Float) ? s_.next_double("a coordinate")
                                             : static_cast<double>(s_.next_int("a coordinate"));
    if (!std::isfinite(v))
      s_.fail("point " + std::to_string(i / 3) + " has a non-finite coordinate " + std::string(1, "xyz"[i % 3]));
    points_[static_cast<size_t>(i)] = v;
  }
}

void LegacyVtkParser::parse_cells() {
  if (cells_section_.present) s_.fail("a second CELLS section");
  cells_section_.present = true;
  cells_section_.header = s_.token_start();
  const int64_t first = s_.next_count("the CELLS count");
  const int64_t second = s_.next_count("the CELLS size");
  if (iequals(s_.peek_token(), "OFFSETS")) {
    // VTK 5.1: "CELLS <#offsets> <#connectivity>", then two typed arrays.
    new_layout_ = true;
    s_.next_token("OFFSETS");
    Section offsets_section;
    offsets_section.header = s_.token_start();
    const ValueType ot = next_type("OFFSETS");
    begin_data("the OFFSETS line");
    offsets_section.data = read_ids(ot, first, "an offset", offsets_);
    if (offsets_.empty()) offsets_.push_back(0);
    const std::string_view kw = s_.next_token("CONNECTIVITY");
    if (!iequals(kw, "CONNECTIVITY")) s_.fail("expected CONNECTIVITY after OFFSETS, found " + quote_token(kw));
    const size_t conn_header = s_.token_start();
    const ValueType ct = next_type("CONNECTIVITY");
    begin_data("the CONNECTIVITY line");
    cells_section_.header = conn_header;
    cells_section_.data = read_ids(ct, second, "a vertex id", connectivity_);
    if (offsets_.front() != 0)
      s_.fail_at(locate(offsets_section, 0), "OFFSETS must start at 0, found " + std::to_string(offsets_[0]));
    for (size_t c = 0; c + 1 < offsets_.size(); ++c)
      if (offsets_[c + 1] < offsets_[c])
        s_.fail_at(locate(offsets_section, static_cast<int64_t>(c) + 1),
                   "OFFSETS decrease at cell " + std::to_string(c) + " (" + std::to_string(offsets_[c]) + " then " +
                       std::to_string(offsets_[c + 1]) + ")");
    if (offsets_.back() != second)
      s_.fail_at(locate(offsets_section, static_cast<int64_t>(offsets_.size()) - 1),
                 "the last offset is " + std::to_string(offsets_.back()) + " but CONNECTIVITY has " +
                     std::to_string(second) + " ids");
    return;
  }
  // Classic layout: "CELLS <n> <size>", n records "k id_1 .. id_k", size = sum of (k + 1).
  const int64_t n = first;
  const int64_t size = second;
  if (n > size) s_.fail("CELLS declares " + std::to_string(n) + " cells in only " + std::to_string(size) + " values");
  begin_data("the CELLS line");
  s_.check_fits(size, binary_ ? 4 : 2, "CELLS value");
  offsets_.assign(1, 0);
  offsets_.reserve(static_cast<size_t>(n) + 1);
  connectivity_.reserve(static_cast<size_t>(size - n));
  if (binary_) {
    cells_section_.data = s_.offset();
    const std::string_view block = s_.next_bytes(static_cast<size_t>(size) * 4, "the CELLS block");
    int64_t at = 0;
    for (int64_t c = 0; c < n; ++c) {
      const int64_t k = static_cast<int32_t>(load_big_endian(block.data() + 4 * at, 4));
      ++at;
      if (k < 0 || k > size - at)
        s_.fail_at(cells_section_.header, "cell " + std::to_string(c) + " declares " + std::to_string(k) +
                                              " ids, more than the CELLS size leaves");
      for (int64_t j = 0; j < k; ++j, ++at)
        connectivity_.push_back(static_cast<int32_t>(load_big_endian(block.data() + 4 * at, 4)));
      offsets_.push_back(static_cast<int64_t>(connectivity_.size()));
    }
    if (at != size)
      s_.fail_at(cells_section_.header, "CELLS size is " + std::to_string(size) + " but its " + std::to_string(n) +
                                            " cells use " + std::to_string(at) + " values");
    return;
  }
  cells_section_.data = s_.offset();
  int64_t used = 0;
  for (int64_t c = 0; c < n; ++c) {
    const int64_t k = s_.next_int("a cell's id count");
    if (c == 0) cells_section_.data = s_.token_start();
    ++used;
    if (k < 0) s_.fail("cell " + std::to_string(c) + " declares a negative id count " + std::to_string(k));
    if (k > size - used)
      s_.fail("cell " + std::to_string(c) + " declares " + std::to_string(k) + " ids, more than the CELLS size " +
              std::to_string(size) + " leaves");
    for (int64_t j = 0; j < k; ++j) connectivity_.push_back(s_.next_int("a vertex id"));
    used += k;
    offsets_.push_back(static_cast<int64_t>(connectivity_.size()));
  }
  if (used != size)
    s_.fail_at(cells_section_.header, "CELLS size is " + std::to_string(size) + " but its " + std::to_string(n) +
                                          " cells use " + std::to_string(used) + " values");
}

void LegacyVtkParser::parse_cell_types() {
  if (types_section_.present) s_.fail("a second CELL_TYPES section");
  types_section_.present = true;
  types_section_.header = s_.token_start();
  const int64_t n = s_.next_count("the CELL_TYPES count");
  begin_data("the CELL_TYPES line");
  ValueType int32;
  int32.kind = Kind::Int;
  int32.bytes = 4;
  types_section_.data = read_ids(int32, n, "a cell type", types_);
}

void LegacyVtkParser::skip_metadata() {
  // A METADATA block (VTK >= 8) runs to the next empty line.
  s_.skip_to_next_line("METADATA");
  while (s_.remaining() > 0) {
    std::string_view line = s_.next_line();
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    if (line.empty()) return;
  }
}

void LegacyVtkParser::parse_field(bool dataset_level) {
  const size_t header = s_.token_start();
  const std::string field_name = decode_name(s_.next_token("the FIELD name"));
  const int64_t num_arrays = s_.next_count("the FIELD array count");
  s_.check_fits(num_arrays, 8, "FIELD array");
  for (int64_t i = 0; i < num_arrays; ++i) {
    while (iequals(s_.peek_token(), "METADATA")) {
      s_.next_token("METADATA");
      skip_metadata();
    }
    const std::string_view name_token = s_.next_token("a FIELD array name");
    if (iequals(name_token, "NULL_ARRAY")) continue;
    const size_t array_header = s_.token_start();
    RawArray raw;
    raw.array.name = decode_name(name_token);
    raw.header = array_header;
    const int64_t components = next_components("a FIELD array's component count");
    const int64_t tuples = s_.next_count("a FIELD array's tuple count");
    const ValueType t = next_type("a FIELD array");
    begin_data("a FIELD array line");
    if (!dataset_level && tuples != association_.count)
      s_.fail_at(array_header, "FIELD array '" + raw.array.name + "' has " + std::to_string(tuples) + " tuples but " +
                                   (association_.on_cells ? "CELL_DATA" : "POINT_DATA") + " declares " +
                                   std::to_string(association_.count));
    s_.check_fits(tuples, components * (binary_ ? t.bytes : 2), "FIELD tuple");
    raw.array.components = static_cast<int>(components);
    raw.array.on_cells = association_.on_cells;
    read_reals(t, tuples * components, "a FIELD value", false, raw.array.values);
    raw.array.type = data_type_of(t);
    if (!dataset_level) arrays_.push_back(std::move(raw));
  }
  if (dataset_level)
    result_.notes.push_back("ignored dataset FIELD data '" + field_name + "' (" + std::to_string(num_arrays) +
                            " arrays, line " + std::to_string(s_.line_at(header)) + ")");
}

void LegacyVtkParser::parse_attribute(std::string_view keyword) {
  const size_t header = s_.token_start();
  const int64_t n = association_.count;
  RawArray raw;
  raw.header = header;
  raw.array.on_cells = association_.on_cells;
  if (iequals(keyword, "FIELD")) {
    parse_field(false);
    return;
  }
  if (iequals(keyword, "LOOKUP_TABLE")) {
    s_.next_token("the lookup table name");
    const int64_t size = s_.next_count("the lookup table size");
    begin_data("the LOOKUP_TABLE line");
    std::vector<double> ignored;
    ValueType t;
    t.kind = binary_ ? Kind::UInt : Kind::Float;
    t.bytes = binary_ ? 1 : 4;
    s_.check_fits(size, 4 * (binary_ ? 1 : 2), "lookup table entry");
    read_reals(t, 4 * size, "a lookup table value", false, ignored);
    ++ignored_lookup_tables_;
    return;
  }
  raw.array.name = decode_name(s_.next_token("the array name"));
  ValueType t;
  int64_t components = 1;
  if (iequals(keyword, "SCALARS")) {
    t = next_type("SCALARS");
    if (!iequals(s_.peek_token(), "LOOKUP_TABLE")) components = next_components("the SCALARS component count");
    const std::string_view lut = s_.next_token("LOOKUP_TABLE");
    if (!iequals(lut, "LOOKUP_TABLE")) s_.fail("SCALARS must be followed by a LOOKUP_TABLE line, found " + quote_token(lut));
    s_.next_token("the lookup table name");
    begin_data("the LOOKUP_TABLE line");
  } else if (iequals(keyword, "COLOR_SCALARS")) {
    components = next_components("the COLOR_SCALARS component count");
    begin_data("the COLOR_SCALARS line");
    // Colours are floats in [0,1] in ASCII and bytes in binary bodies.
    t.kind = binary_ ? Kind::UInt : Kind::Float;
    t.bytes = binary_ ? 1 : 4;
  } else if (iequals(keyword, "VECTORS") || iequals(keyword, "NORMALS")) {
    t = next_type(std::string(keyword).c_str());
    components = 3;
    begin_data("the attribute line");
  } else if (iequals(keyword, "TEXTURE_COORDINATES")) {
    components = next_components("the texture coordinate dimension");
    if (components > 3) s_.fail("texture coordinates have 1 to 3 components, found " + std::to_string(components));
    t = next_type("TEXTURE_COORDINATES");
    begin_data("the TEXTURE_COORDINATES line");
  } else if (iequals(keyword, "TENSORS")) {
    t = next_type("TENSORS");
    components = 9;
    begin_data("the TENSORS line");
  } else if (iequals(keyword, "TENSORS6")) {
    t = next_type("TENSORS6");
    components = 6;
    begin_data("the TENSORS6 line");
  } else if (iequals(keyword, "GLOBAL_IDS") || iequals(keyword, "PEDIGREE_IDS")) {
    t = next_type(std::string(keyword).c_str());
    begin_data("the ids line");
  } else {
    s_.fail_at(header, "unknown keyword " + quote_token(keyword) + " in " +
                           (association_.on_cells ? "CELL_DATA" : "POINT_DATA"));
  }
  s_.check_fits(n, components * (binary_ ? t.bytes : 2), "attribute tuple");
  raw.array.components = static_cast<int>(components);
  read_reals(t, n * components, "an attribute value", false, raw.array.values);
  if (iequals(keyword, "COLOR_SCALARS") && binary_)
    for (double& v : raw.array.values) v /= 255.0;
  if (!iequals(keyword, "COLOR_SCALARS")) raw.array.type = data_type_of(t);
  arrays_.push_back(std::move(raw));
}

ReadResult LegacyVtkParser::parse() {
  parse_header();
  while (!s_.at_end()) {
    const std::string_view kw = s_.next_token("a keyword");
    if (iequals(kw, "POINTS")) {
      parse_points();
    } else if (iequals(kw, "CELLS")) {
      parse_cells();
    } else if (iequals(kw, "CELL_TYPES")) {
      parse_cell_types();
    } else if (iequals(kw, "POINT_DATA") || iequals(kw, "CELL_DATA")) {
      const bool on_cells = iequals(kw, "CELL_DATA");
      Association& slot = on_cells ? cell_data_ : point_data_;
      if (slot.active) s_.fail(std::string("a second ") + (on_cells ? "CELL_DATA" : "POINT_DATA") + " section");
      slot.active = true;
      slot.on_cells = on_cells;
      slot.header = s_.token_start();
      slot.count = s_.next_count(on_cells ? "the CELL_DATA count" : "the POINT_DATA count");
      association_ = slot;
    } else if (iequals(kw, "METADATA")) {
      skip_metadata();
    } else if (iequals(kw, "FIELD") && !association_.active) {
      parse_field(true);
    } else if (association_.active) {
      parse_attribute(kw);
    } else {
      s_.fail("unknown keyword " + quote_token(kw));
    }
  }
  return assemble();
}

ReadResult LegacyVtkParser::assemble() {
  if (!points_section_.present) s_.fail_at(s_.text().size(), "no POINTS section");
  const int64_t nv = num_points_;
  const int64_t num_cells = cells_section_.present ? static_cast<int64_t>(offsets_.size()) - 1 : 0;
  if (cells_section_.present && !types_section_.present) s_.fail_at(cells_section_.header, "CELLS without CELL_TYPES");
  if (types_section_.present && !cells_section_.present) s_.fail_at(types_section_.header, "CELL_TYPES without CELLS");
  if (types_section_.present && static_cast<int64_t>(types_.size()) != num_cells)
    s_.fail_at(types_section_.header, "CELL_TYPES lists " + std::to_string(types_.size()) + " cells but CELLS has " +
                                          std::to_string(num_cells));
  if (point_data_.active && point_data_.count != nv)
    s_.fail_at(point_data_.header, "POINT_DATA declares " + std::to_string(point_data_.count) + " values but there are " +
                                       std::to_string(nv) + " points");
  if (cell_data_.active && cell_data_.count != num_cells)
    s_.fail_at(cell_data_.header, "CELL_DATA declares " + std::to_string(cell_data_.count) + " values but there are " +
                                      std::to_string(num_cells) + " cells");

  HexCellFilter cells(HexCellFilter::Layout::Legacy, options_.accept_hex_as_cell_type_10);
  for (int64_t c = 0; c < num_cells; ++c) {
    const int64_t begin = offsets_[static_cast<size_t>(c)];
    const int64_t k = offsets_[static_cast<size_t>(c) + 1] - begin;
    const auto problem = cells.add(c, types_[static_cast<size_t>(c)], connectivity_.data() + begin, k, nv);
    if (!problem) continue;
    if (problem->part != HexCellFilter::Part::Vertex) s_.fail_at(locate(types_section_, c), problem->message);
    const int64_t token = new_layout_ ? begin + problem->id_index : begin + c + 1 + problem->id_index;
    s_.fail_at(locate(cells_section_, token), problem->message);
  }

  ReadResult out = std::move(result_);
  out.format = MeshFormat::VtkLegacy;
  for (RawArray& raw : arrays_) {
    cells.keep_hex_entries(raw.array);
    out.arrays.push_back(std::move(raw.array));
  }
  if (ignored_lookup_tables_ > 0)
    out.notes.push_back("ignored " + std::to_string(ignored_lookup_tables_) + " stand-alone lookup table(s)");
  cells.append_notes(out.notes);
  out.mesh = HexMesh(std::move(points_), cells.take_hexes());
  return out;
}

}  // namespace

ReadResult read_legacy_vtk(const std::string& file, std::string_view bytes, const ReadOptions& options) {
  LegacyVtkParser parser(file, bytes, options);
  return parser.parse();
}

}  // namespace hxs
