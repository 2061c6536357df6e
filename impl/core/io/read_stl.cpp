// SPDX-License-Identifier: BSD-3-Clause
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/error.hpp"
#include "core/io/surface_readers.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

// Equal corner positions become one vertex (STL stores each triangle's corners on their own),
// numbered in order of first appearance; -0 and +0 are the same position.
class VertexMerger {
 public:
  explicit VertexMerger(TriangleSurface& out) : out_(out) {}
  int64_t add(double x, double y, double z) {
    const std::array<double, 3> p{x + 0.0, y + 0.0, z + 0.0};
    const auto [it, inserted] = ids_.emplace(p, out_.num_vertices());
    if (inserted) out_.coordinates.insert(out_.coordinates.end(), p.begin(), p.end());
    return it->second;
  }

 private:
  struct Hash {
    size_t operator()(const std::array<double, 3>& p) const {
      uint64_t h = 1469598103934665603ull;
      for (const double d : p) {
        uint64_t bits;
        std::memcpy(&bits, &d, 8);
        h = (h ^ bits) * 1099511628211ull;
      }
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  TriangleSurface& out_;
  std::unordered_map<std::array<double, 3>, int64_t, Hash> ids_;
};

float load_float(const char* p) {
  uint32_t bits = 0;
  for (int i = 3; i >= 0; --i) bits = (bits << 8) | static_cast<unsigned char>(p[i]);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

TriangleSurface read_binary(const std::string& file, std::string_view bytes, uint32_t n) {
  TriangleSurface out;
  VertexMerger merger(out);
  out.triangles.reserve(3 * static_cast<size_t>(n));
  for (uint32_t t = 0; t < n; ++t) {
    const char* record = bytes.data() + 84 + 50 * static_cast<size_t>(t);
    for (int k = 0; k < 3; ++k) {
      double p[3];
      for (int c = 0; c < 3; ++c) {
        p[c] = load_float(record + 12 + 12 * k + 4 * c);
        if (!std::isfinite(p[c]))
          throw Error(ErrorCode::Format, file + ": byte " + std::to_string(84 + 50 * static_cast<size_t>(t)) +
                                             ": triangle " + std::to_string(t) + " has a non-finite coordinate " +
                                             std::string(1, "xyz"[c]));
      }
      out.triangles.push_back(merger.add(p[0], p[1], p[2]));
    }
  }
  return out;
}

void expect_keyword(TextScanner& s, const char* keyword) {
  const std::string_view t = s.next_token(keyword);
  if (!iequals(t, keyword)) s.fail(std::string("expected '") + keyword + "', found " + quote_token(t));
}

TriangleSurface read_ascii(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes);
  TriangleSurface out;
  VertexMerger merger(out);
  bool in_solid = false;
  int64_t facets = 0;
  // Bounded: every pass consumes at least one token.
  while (!s.at_end()) {
    const std::string_view t = s.next_token("a keyword");
    if (!in_solid) {
      if (!iequals(t, "solid")) s.fail("expected 'solid', found " + quote_token(t));
      s.next_line();  // the solid's name
      in_solid = true;
      continue;
    }
    if (iequals(t, "endsolid")) {
      s.next_line();
      in_solid = false;
      continue;
    }
    if (!iequals(t, "facet")) s.fail("expected 'facet' or 'endsolid', found " + quote_token(t));
    expect_keyword(s, "normal");
    for (int k = 0; k < 3; ++k) s.next_double("a normal component");
    expect_keyword(s, "outer");
    expect_keyword(s, "loop");
    for (int k = 0; k < 3; ++k) {
      expect_keyword(s, "vertex");
      double p[3];
      for (int c = 0; c < 3; ++c) {
        p[c] = s.next_double("a vertex coordinate");
        if (!std::isfinite(p[c]))
          s.fail("facet " + std::to_string(facets) + " has a non-finite coordinate " + std::string(1, "xyz"[c]));
      }
      out.triangles.push_back(merger.add(p[0], p[1], p[2]));
    }
    const std::string_view end = s.next_token("endloop");
    if (iequals(end, "vertex")) s.fail("facet " + std::to_string(facets) + " has more than 3 vertices; only triangle surfaces are accepted");
    if (!iequals(end, "endloop")) s.fail("expected 'endloop', found " + quote_token(end));
    expect_keyword(s, "endfacet");
    ++facets;
  }
  if (in_solid) s.fail_at(bytes.size(), "ASCII STL without endsolid (truncated?)");
  return out;
}

}  // namespace

TriangleSurface read_stl(const std::string& file, std::string_view bytes) {
  if (bytes.empty()) throw Error(ErrorCode::Format, file + ":1: empty file");
  TriangleSurface out;
  bool binary = false;
  if (bytes.size() >= 84) {
    uint32_t n = 0;
    for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[80 + static_cast<size_t>(i)]);
    if (bytes.size() == 84 + 50 * static_cast<uint64_t>(n)) {
      out = read_binary(file, bytes, n);
      binary = true;
    }
  }
  if (!binary) {
    TextScanner probe(file, bytes);
    if (probe.at_end() || !iequals(probe.peek_token(), "solid"))
      throw Error(ErrorCode::Format, file + ": neither binary STL (its size does not match the triangle count at byte "
                                            "80) nor ASCII STL (it does not start with 'solid')");
    out = read_ascii(file, bytes);
  }
  check_triangle_surface(file, out);
  return out;
}

}  // namespace hxs
