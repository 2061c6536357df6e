// SPDX-License-Identifier: BSD-3-Clause
#include "core/io/read_vtu.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/mesh_limits.hpp"
#include "core/io/base64_reader.hpp"
#include "core/io/binary_scalar.hpp"
#include "core/io/hex_cell_filter.hpp"
#include "core/io/text_scanner.hpp"
#include "core/io/vtu_document.hpp"
#include "core/io/zlib_inflate.hpp"

namespace hxs {
namespace {

using Kind = ScalarKind;

bool parse_scalar(const std::string& t, ScalarType& out) { return scalar_type_from_name(ScalarNames::VtkXml, t, out); }

// The bytes of one block: raw appended data, or base64 (inline or appended).
class Source {
 public:
  Source(std::string_view text, size_t start, bool base64)
      : text_(text), pos_(start), base64_(base64), decoder_(text, start) {}
  bool read(size_t n, std::string& out) {
    if (base64_) return decoder_.read(n, out) == Base64Reader::Status::Ok;
    if (n > max_remaining()) return false;
    out.append(text_.substr(pos_, n));
    pos_ += n;
    return true;
  }
  size_t max_remaining() const { return base64_ ? decoder_.max_remaining() : text_.size() - pos_; }
  bool bad_character() const { return base64_ && decoder_.status() == Base64Reader::Status::BadCharacter; }

 private:
  std::string_view text_;
  size_t pos_;
  bool base64_;
  Base64Reader decoder_;
};

// Number of values of `n` tuples of `components`, -1 if that overflows.
int64_t value_count(int64_t n, int64_t components) {
  if (n < 0 || components < 1 || n > INT64_MAX / components) return -1;
  return n * components;
}

struct Context {
  const std::string& file;
  const VtuDocument& doc;
  const ReadOptions& options;
};

class ArrayDecoder {
 public:
  ArrayDecoder(const Context& c, const VtuArray& a, const std::string& role) : c_(c), a_(a), role_(role) {}

  [[noreturn]] void fail(const std::string& problem, ErrorCode code = ErrorCode::Format) const {
    throw Error(code, c_.file + ":" + std::to_string(a_.line) + ": " + role_ + " DataArray" +
                          (a_.name.empty() ? std::string() : " '" + a_.name + "'") + ": " + problem);
  }

  ScalarType scalar() const {
    ScalarType s;
    if (!parse_scalar(a_.type, s)) fail("unknown type " + quote_token(a_.type));
    return s;
  }

  /// `expected` values (or any number when -1) as T: double, or int64_t for integer types.
  template <class T>
  std::vector<T> values(int64_t expected) const {
    const ScalarType s = scalar();
    if (std::is_integral<T>::value && s.kind == Kind::Float) fail("must have an integer type, not " + a_.type);
    if (a_.format == "ascii") return ascii<T>(s, expected);
    const std::string raw = payload(s, expected);
    const size_t n = raw.size() / static_cast<size_t>(s.bytes);
    std::vector<T> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = convert<T>(s, raw.data() + i * static_cast<size_t>(s.bytes));
    return out;
  }

 private:
  template <class T>
  T convert(const ScalarType& s, const char* p) const {
    const uint64_t u = load_scalar_bits(p, s.bytes, c_.doc.big_endian);
    if (s.kind == Kind::Float) {
      if (s.bytes == 4) {
        const uint32_t b = static_cast<uint32_t>(u);
        float f;
        std::memcpy(&f, &b, 4);
        return static_cast<T>(f);
      }
      double d;
      std::memcpy(&d, &u, 8);
      return static_cast<T>(d);
    }
    if (s.kind == Kind::Int) {
      const int shift = 64 - 8 * s.bytes;
      return static_cast<T>(static_cast<int64_t>(u << shift) >> shift);
    }
    if (std::is_integral<T>::value && u > static_cast<uint64_t>(INT64_MAX)) fail("value " + std::to_string(u) + " is out of range");
    return static_cast<T>(u);
  }

  template <class T>
  std::vector<T> ascii(const ScalarType& s, int64_t expected) const {
    std::vector<T> out;
    TextScanner t("", a_.text);
    try {
      if (expected >= 0) {
        t.check_fits(expected, 2, "value");
        out.reserve(static_cast<size_t>(expected));
      }
      // Bounded by `expected` or by the text: every pass consumes a token.
      while (expected < 0 ? !t.at_end() : static_cast<int64_t>(out.size()) < expected) {
        if (s.kind == Kind::Float) {
          out.push_back(static_cast<T>(t.next_double("a value")));
        } else {
          const int64_t v = t.next_int("a value");
          if (!scalar_fits(s, v)) t.fail(std::to_string(v) + " does not fit type " + a_.type);
          out.push_back(static_cast<T>(v));
        }
      }
      if (!t.at_end()) t.fail("more values than the " + std::to_string(expected) + " expected");
    } catch (const Error& e) {
      // The scanner's messages read ":<line in the text>: problem".
      const std::string m = e.what();
      const size_t colon = m.find(':', 1);
      const int64_t line = std::atoll(m.c_str() + 1);
      throw Error(ErrorCode::Format, c_.file + ":" + std::to_string(a_.line + line - 1) + ": " + role_ + " DataArray" +
                                         (a_.name.empty() ? std::string() : " '" + a_.name + "'") + ": " +
                                         (colon == std::string::npos ? m : m.substr(colon + 2)));
    }
    return out;
  }

  std::string where() const {
    return a_.format == "appended"
               ? " (appended data at byte " + std::to_string(c_.doc.appended_start + static_cast<size_t>(a_.offset)) + ")"
               : "";
  }

  uint64_t word(const std::string& bytes, size_t i) const {
    const int hs = c_.doc.header_bytes;
    return load_scalar_bits(bytes.data() + i * static_cast<size_t>(hs), hs, c_.doc.big_endian);
  }

  void need(Source& src, size_t n, std::string& out, const std::string& what) const {
    if (src.read(n, out)) return;
    if (src.bad_character()) fail(what + " holds a character that is not base64" + where());
    fail(what + " needs " + std::to_string(n) + " bytes, more than remain" + where() + " (truncated?)");
  }

  // The decoded bytes of a binary or appended array: exactly `expected` values of `s` when
  // expected >= 0, else any whole number of them.
  std::string payload(const ScalarType& s, int64_t expected) const {
    const VtuDocument& d = c_.doc;
    const bool appended = a_.format == "appended";
    if (appended && !d.has_appended) fail("format is appended but the file has no AppendedData section");
    if (appended && static_cast<uint64_t>(a_.offset) > d.appended.size())
      fail("offset " + std::to_string(a_.offset) + " lies past the end of the " + std::to_string(d.appended.size()) +
           " bytes of appended data");
    Source src = appended ? Source(d.appended, static_cast<size_t>(a_.offset), d.appended_base64)
                          : Source(a_.text, 0, true);
    const size_t hs = static_cast<size_t>(d.header_bytes);
    const uint64_t type_bytes = static_cast<uint64_t>(s.bytes);
    const auto check_total = [&](uint64_t total) {
      if (total % type_bytes != 0)
        fail("its header declares " + std::to_string(total) + " bytes, not a whole number of " + a_.type + " values" +
             where());
      if (expected >= 0 && (static_cast<uint64_t>(expected) > UINT64_MAX / type_bytes ||
                            total != static_cast<uint64_t>(expected) * type_bytes))
        fail("its header declares " + std::to_string(total) + " bytes but " + std::to_string(expected) + " " + a_.type +
             " values are expected" + where());
    };
    std::string header;
    std::string out;
    if (d.compressor.empty()) {
      need(src, hs, header, "the block header");
      const uint64_t total = word(header, 0);
      check_total(total);
      if (total > src.max_remaining())
        fail("its header declares " + std::to_string(total) + " bytes but at most " +
             std::to_string(src.max_remaining()) + " remain" + where());
      need(src, static_cast<size_t>(total), out, "the data");
      return out;
    }
    if (d.compressor != "vtkZLibDataCompressor")
      fail("compressor " + quote_token(d.compressor) + " is not supported (only vtkZLibDataCompressor)",
           ErrorCode::Unsupported);
    // Compressed: [#blocks, block size, last block size, compressed size of each block].
    need(src, 3 * hs, header, "the compression header");
    const uint64_t blocks = word(header, 0);
    const uint64_t block_size = word(header, 1);
    const uint64_t last_size = word(header, 2);
    if (blocks > src.max_remaining() / hs)
      fail("the compression header declares " + std::to_string(blocks) + " blocks, more than the file can hold" +
           where());
    need(src, static_cast<size_t>(blocks) * hs, header, "the compression header's block sizes");
    if (blocks > 0 && block_size == 0) fail("the compression header declares blocks of 0 bytes" + where());
    if (last_size > block_size)
      fail("the last block (" + std::to_string(last_size) + " bytes) is larger than the block size " +
           std::to_string(block_size) + where());
    uint64_t total = 0;
    if (blocks > 0) {
      if (blocks - 1 > UINT64_MAX / block_size - 1)
        fail("the compression header declares more bytes than can exist" + where());
      total = (blocks - 1) * block_size + (last_size ? last_size : block_size);
    }
    check_total(total);
    uint64_t compressed = 0;
    for (uint64_t b = 0; b < blocks; ++b) {
      const uint64_t size = word(header, 3 + static_cast<size_t>(b));
      const uint64_t plain = (b + 1 == blocks && last_size) ? last_size : block_size;
      if (size > src.max_remaining() || compressed + size > src.max_remaining())
        fail("compressed block " + std::to_string(b) + " of " + std::to_string(size) +
             " bytes does not fit in the bytes that remain" + where());
      if (plain / kZlibMaxExpansion > size)
        fail("compressed block " + std::to_string(b) + " claims to expand " + std::to_string(size) + " bytes to " +
             std::to_string(plain) + ", more than zlib can" + where());
      compressed += size;
    }
    std::string block;
    for (uint64_t b = 0; b < blocks; ++b) {
      const uint64_t size = word(header, 3 + static_cast<size_t>(b));
      const uint64_t plain = (b + 1 == blocks && last_size) ? last_size : block_size;
      block.clear();
      need(src, static_cast<size_t>(size), block, "compressed block " + std::to_string(b));
      const std::string why = zlib_inflate(block, static_cast<size_t>(plain), out);
      if (!why.empty()) fail("compressed block " + std::to_string(b) + ": " + why + where());
    }
    return out;
  }

  const Context& c_;
  const VtuArray& a_;
  std::string role_;
};

const VtuArray* find_named(const std::vector<VtuArray>& arrays, const char* name) {
  for (const VtuArray& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

class VtuAssembler {
 public:
  explicit VtuAssembler(const Context& c)
      : c_(c), cells_(HexCellFilter::Layout::Xml, c.options.accept_hex_as_cell_type_10) {}

  void add_piece(size_t index, const VtuPiece& p);
  ReadResult finish();

 private:
  void add_points(const VtuPiece& p);
  void add_cells(const VtuPiece& p);
  void add_arrays(size_t piece, const std::vector<VtuArray>& arrays, bool on_cells, int64_t entries);
  [[noreturn]] void fail_at(int64_t line, const std::string& problem) const {
    throw Error(ErrorCode::Format, c_.file + ":" + std::to_string(line) + ": " + problem);
  }

  const Context& c_;
  std::vector<double> xyz_;
  HexCellFilter cells_;
  // Arrays of piece 0 define the set; later pieces must have the same ones.
  std::vector<DataArray> point_arrays_, cell_arrays_;
  std::vector<std::string> notes_;
  int64_t point_base_ = 0;
};

void VtuAssembler::add_points(const VtuPiece& p) {
  if (p.num_points == 0) return;
  if (!p.has_points) fail_at(p.line, "Piece with " + std::to_string(p.num_points) + " points has no <Points> DataArray");
  if (p.points.components != 3)
    fail_at(p.points.line, "Points DataArray has " + std::to_string(p.points.components) + " components, not 3");
  const ArrayDecoder dec(c_, p.points, "Points");
  const int64_t n = value_count(p.num_points, 3);
  if (n < 0) fail_at(p.line, "NumberOfPoints " + std::to_string(p.num_points) + " is absurd");
  const std::vector<double> v = dec.values<double>(n);  // (checks the data holds them)
  require_mesh_limit(point_base_ + p.num_points, "points", c_.file + ":" + std::to_string(p.line));
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      dec.fail("point " + std::to_string(point_base_ + static_cast<int64_t>(i / 3)) + " has a non-finite coordinate " +
               std::string(1, "xyz"[i % 3]));
  xyz_.insert(xyz_.end(), v.begin(), v.end());
}

void VtuAssembler::add_cells(const VtuPiece& p) {
  if (p.num_cells == 0) return;
  const VtuArray* con = find_named(p.cells, "connectivity");
  const VtuArray* off = find_named(p.cells, "offsets");
  const VtuArray* typ = find_named(p.cells, "types");
  if (!con || !off || !typ)
    fail_at(p.line, "Piece with " + std::to_string(p.num_cells) + " cells lacks the " +
                        (!con ? "connectivity" : !off ? "offsets" : "types") + " DataArray in <Cells>");
  const ArrayDecoder offsets_dec(c_, *off, "Cells");
  const ArrayDecoder types_dec(c_, *typ, "Cells");
  const ArrayDecoder con_dec(c_, *con, "Cells");
  const std::vector<int64_t> types = types_dec.values<int64_t>(p.num_cells);
  const std::vector<int64_t> offsets = offsets_dec.values<int64_t>(p.num_cells);
  int64_t previous = 0;
  for (size_t c = 0; c < offsets.size(); ++c) {
    if (offsets[c] < previous)
      offsets_dec.fail("offset " + std::to_string(c) + " (" + std::to_string(offsets[c]) + ") is smaller than " +
                       (c == 0 ? std::string("0") : "the one before (" + std::to_string(previous) + ")"));
    previous = offsets[c];
  }
  // The last offset is the connectivity size: known before the connectivity is read.
  const std::vector<int64_t> ids = con_dec.values<int64_t>(offsets.back());
  const int64_t cell_base = cells_.num_cells();
  for (int64_t c = 0; c < p.num_cells; ++c) {
    const int64_t begin = c == 0 ? 0 : offsets[static_cast<size_t>(c) - 1];
    const int64_t k = offsets[static_cast<size_t>(c)] - begin;
    const auto problem = cells_.add(cell_base + c, types[static_cast<size_t>(c)], ids.data() + begin, k, p.num_points,
                                    point_base_);
    if (!problem) continue;
    if (problem->part == HexCellFilter::Part::Type) types_dec.fail(problem->message);
    if (problem->part == HexCellFilter::Part::Count) offsets_dec.fail(problem->message);
    con_dec.fail(problem->message);
  }
}

void VtuAssembler::add_arrays(size_t piece, const std::vector<VtuArray>& arrays, bool on_cells, int64_t entries) {
  std::vector<DataArray>& kept = on_cells ? cell_arrays_ : point_arrays_;
  const char* role = on_cells ? "CellData" : "PointData";
  size_t next = 0;  // index into `kept` for pieces after the first
  for (size_t i = 0; i < arrays.size(); ++i) {
    const VtuArray& a = arrays[i];
    const ArrayDecoder dec(c_, a, role);
    if (a.type == "String") {
      if (piece == 0)
        notes_.push_back(std::string("skipped non-numeric ") + (on_cells ? "cell" : "point") + " array '" + a.name + "'");
      continue;
    }
    const ScalarType s = dec.scalar();
    if (a.tuples >= 0 && a.tuples != entries)
      dec.fail("NumberOfTuples is " + std::to_string(a.tuples) + " but the piece has " + std::to_string(entries) + " " +
               (on_cells ? "cells" : "points"));
    const int64_t n = value_count(entries, a.components);
    if (n < 0) dec.fail("its size overflows");
    const std::vector<double> values = dec.values<double>(n);
    const std::string name =
        a.name.empty() ? std::string(on_cells ? "cell_array_" : "point_array_") + std::to_string(i) : a.name;
    if (piece == 0) {
      DataArray d;
      d.name = name;
      d.on_cells = on_cells;
      d.components = static_cast<int>(a.components);
      d.type = data_type_of(s);
      d.values = values;
      kept.push_back(std::move(d));
      continue;
    }
    if (next >= kept.size() || kept[next].name != name || kept[next].components != a.components)
      dec.fail(std::string("piece ") + std::to_string(piece) + " has arrays other than piece 0's");
    kept[next].values.insert(kept[next].values.end(), values.begin(), values.end());
    ++next;
  }
  if (piece > 0 && next != kept.size())
    fail_at(c_.doc.pieces[piece].line, "piece " + std::to_string(piece) + " lacks " + role + " arrays of piece 0");
}

void VtuAssembler::add_piece(size_t index, const VtuPiece& p) {
  add_points(p);
  add_cells(p);
  add_arrays(index, p.point_data, false, p.num_points);
  add_arrays(index, p.cell_data, true, p.num_cells);
  point_base_ += p.num_points;
}

ReadResult VtuAssembler::finish() {
  ReadResult out;
  out.format = MeshFormat::Vtu;
  out.notes = std::move(notes_);
  for (std::vector<DataArray>* list : {&point_arrays_, &cell_arrays_})
    for (DataArray& d : *list) {
      cells_.keep_hex_entries(d);
      out.arrays.push_back(std::move(d));
    }
  if (c_.doc.field_arrays > 0)
    out.notes.push_back("ignored " + std::to_string(c_.doc.field_arrays) + " dataset field array(s)");
  cells_.append_notes(out.notes);
  out.mesh = HexMesh(std::move(xyz_), cells_.take_hexes());
  return out;
}

}  // namespace

ReadResult read_vtu(const std::string& file, std::string_view bytes, const ReadOptions& options) {
  const VtuDocument doc = parse_vtu_document(file, bytes);
  const Context context{file, doc, options};
  VtuAssembler assembler(context);
  for (size_t i = 0; i < doc.pieces.size(); ++i) assembler.add_piece(i, doc.pieces[i]);
  return assembler.finish();
}

}  // namespace hxs
