// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "core/io/binary_scalar.hpp"
#include "core/io/surface_readers.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

using Kind = ScalarKind;
using Scalar = ScalarType;

bool parse_scalar(std::string_view t, Scalar& out) { return scalar_type_from_name(ScalarNames::Ply, t, out); }

struct Property {
  std::string name;
  bool list = false;
  Scalar count;  // lists only
  Scalar value;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
  size_t line_offset = 0;
  int64_t min_bytes() const {  // of one instance, for the size check before allocating
    int64_t n = 0;
    for (const Property& p : properties) n += p.list ? p.count.bytes : p.value.bytes;
    return n;
  }
};

enum class Encoding { Ascii, LittleEndian, BigEndian };

class PlyParser {
 public:
  PlyParser(const std::string& file, std::string_view bytes) : s_(file, bytes), file_(file) {}
  TriangleSurface parse();

 private:
  void parse_header();
  double next_value(const Scalar& t, const char* what);
  void read_element(const Element& e, TriangleSurface& out);
  // Throws unless `count` items of `bytes_each` can fit in the rest of the file.
  void check_fits(int64_t count, int64_t bytes_each, const std::string& what) {
    if (encoding_ == Encoding::Ascii) return s_.check_fits(count, bytes_each, what.c_str());
    const int64_t left = static_cast<int64_t>(s_.remaining());
    if (count < 0 || (bytes_each > 0 && count > left / bytes_each))
      fail("declared " + what + " count " + std::to_string(count) + " cannot fit in the " + std::to_string(left) +
           " bytes left in the file");
  }
  [[noreturn]] void fail(const std::string& problem) {
    if (encoding_ == Encoding::Ascii) s_.fail(problem);
    throw Error(ErrorCode::Format, file_ + ": byte " + std::to_string(s_.offset()) + ": " + problem);
  }

  TextScanner s_;
  const std::string& file_;
  Encoding encoding_ = Encoding::Ascii;
  std::vector<Element> elements_;
  bool saw_vertices_ = false;
};

void PlyParser::parse_header() {
  if (s_.text().empty()) s_.fail("empty file");
  if (s_.next_line() != "ply") s_.fail_at(0, "not a PLY file: the first line must be 'ply'");
  bool saw_format = false;
  // Bounded: every pass consumes a line.
  for (;;) {
    if (s_.remaining() == 0) s_.fail("the PLY header has no end_header");
    const size_t at = s_.offset();
    const std::string_view line = s_.next_line();
    TextScanner words(file_, line);
    if (words.at_end()) continue;
    const std::string_view key = words.next_token("a PLY header keyword");
    if (key == "end_header") break;
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      const std::string_view kind = words.next_token("the PLY format");
      if (kind == "ascii")
        encoding_ = Encoding::Ascii;
      else if (kind == "binary_little_endian")
        encoding_ = Encoding::LittleEndian;
      else if (kind == "binary_big_endian")
        encoding_ = Encoding::BigEndian;
      else
        s_.fail_at(at, "unknown PLY format " + quote_token(kind));
      saw_format = true;
    } else if (key == "element") {
      Element e;
      e.name = std::string(words.next_token("the element name"));
      if (words.at_end()) s_.fail_at(at, "element '" + e.name + "' has no count");
      try {
        e.count = words.next_count("the element count");
      } catch (const Error&) {
        s_.fail_at(at, "element '" + e.name + "' needs a non-negative integer count");
      }
      e.line_offset = at;
      elements_.push_back(std::move(e));
    } else if (key == "property") {
      if (elements_.empty()) s_.fail_at(at, "a property before any element");
      Property p;
      const std::string_view type = words.at_end() ? std::string_view() : words.next_token("a property type");
      if (type == "list") {
        p.list = true;
        const std::string_view count = words.at_end() ? std::string_view() : words.next_token("the list count type");
        if (!parse_scalar(count, p.count) || p.count.kind == Kind::Float)
          s_.fail_at(at, "list count type " + quote_token(count) + " is not an integer type");
        const std::string_view value = words.at_end() ? std::string_view() : words.next_token("the list value type");
        if (!parse_scalar(value, p.value)) s_.fail_at(at, "unknown property type " + quote_token(value));
      } else if (!parse_scalar(type, p.value)) {
        s_.fail_at(at, "unknown property type " + quote_token(type));
      }
      if (words.at_end()) s_.fail_at(at, "a property without a name");
      p.name = std::string(words.next_token("the property name"));
      elements_.back().properties.push_back(std::move(p));
    } else {
      s_.fail_at(at, "unknown PLY header keyword " + quote_token(key));
    }
  }
  if (!saw_format) s_.fail("the PLY header has no format line");
}

double PlyParser::next_value(const Scalar& t, const char* what) {
  if (encoding_ == Encoding::Ascii) {
    if (t.kind == Kind::Float) return s_.next_double(what);
    const int64_t v = s_.next_int(what);
    if (t.kind == Kind::UInt && v < 0) s_.fail(std::to_string(v) + " is negative but " + what + " is unsigned");
    return static_cast<double>(v);
  }
  if (s_.remaining() < static_cast<size_t>(t.bytes))
    fail(std::string(what) + " needs " + std::to_string(t.bytes) + " bytes but only " + std::to_string(s_.remaining()) +
         " remain (truncated?)");
  const std::string_view b = s_.next_bytes(static_cast<size_t>(t.bytes), what);
  return decode_scalar(t, b.data(), encoding_ == Encoding::BigEndian);
}

void PlyParser::read_element(const Element& e, TriangleSurface& out) {
  const bool vertices = e.name == "vertex";
  const bool faces = e.name == "face";
  // An ASCII instance needs at least 2 bytes per property ("0 "), a binary one its sizes.
  const int64_t min_bytes = encoding_ == Encoding::Ascii ? 2 * static_cast<int64_t>(e.properties.size()) : e.min_bytes();
  check_fits(e.count, std::max<int64_t>(min_bytes, 1), "'" + e.name + "' element");
  int xyz[3] = {-1, -1, -1};
  int corners = -1;
  for (size_t i = 0; i < e.properties.size(); ++i) {
    const Property& p = e.properties[i];
    if (vertices && !p.list && (p.name == "x" || p.name == "y" || p.name == "z")) xyz[p.name[0] - 'x'] = static_cast<int>(i);
    if (faces && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) corners = static_cast<int>(i);
  }
  if (vertices) {
    if (saw_vertices_) s_.fail_at(e.line_offset, "a second 'vertex' element");
    saw_vertices_ = true;
    if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) s_.fail_at(e.line_offset, "element 'vertex' lacks property x, y or z");
    out.coordinates.resize(3 * static_cast<size_t>(e.count));
  }
  if (faces) {
    if (corners < 0) s_.fail_at(e.line_offset, "element 'face' has no list property vertex_indices");
    out.triangles.reserve(out.triangles.size() + 3 * static_cast<size_t>(e.count));
  }
  // Bounded by the count, which check_fits tied to the file size.
  for (int64_t n = 0; n < e.count; ++n) {
    for (size_t i = 0; i < e.properties.size(); ++i) {
      const Property& p = e.properties[i];
      if (!p.list) {
        const double v = next_value(p.value, "a property value");
        if (vertices) {
          for (int k = 0; k < 3; ++k)
            if (xyz[k] == static_cast<int>(i)) {
              if (!std::isfinite(v)) fail("vertex " + std::to_string(n) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
              out.coordinates[3 * static_cast<size_t>(n) + static_cast<size_t>(k)] = v;
            }
        }
        continue;
      }
      const double count = next_value(p.count, "a list count");
      if (count < 0 || count > 1e15) fail("list count " + std::to_string(count) + " is negative or absurd");
      if (faces && static_cast<int>(i) == corners && count != 3)
        fail("face " + std::to_string(n) + " has " + std::to_string(static_cast<int64_t>(count)) +
             " vertices; only triangle surfaces are accepted");
      check_fits(static_cast<int64_t>(count), encoding_ == Encoding::Ascii ? 2 : p.value.bytes, "list entry");
      for (int64_t j = 0; j < static_cast<int64_t>(count); ++j) {
        const double v = next_value(p.value, "a list value");
        if (faces && static_cast<int>(i) == corners) {
          if (p.value.kind == Kind::Float || v != std::floor(v)) fail("face " + std::to_string(n) + " has a non-integer vertex id");
          out.triangles.push_back(static_cast<int64_t>(v));
        }
      }
    }
    if (encoding_ == Encoding::Ascii) s_.expect_end_of_line(("a '" + e.name + "' element").c_str());
  }
}

TriangleSurface PlyParser::parse() {
  parse_header();
  TriangleSurface out;
  for (const Element& e : elements_) read_element(e, out);
  if (encoding_ == Encoding::Ascii ? !s_.at_end() : s_.remaining() > 0)
    fail("unexpected data after the last element (" + std::to_string(s_.remaining()) + " bytes)");
  return out;
}

}  // namespace

TriangleSurface read_ply(const std::string& file, std::string_view bytes) {
  PlyParser parser(file, bytes);
  TriangleSurface out = parser.parse();
  check_triangle_surface(file, out);
  return out;
}

}  // namespace hxs
