// SPDX-License-Identifier: BSD-3-Clause
#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "core/io/surface_readers.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {
namespace {

// The vertex index of a face corner "i", "i/t", "i/t/n" or "i//n"; false if not an integer.
bool corner_index(std::string_view corner, int64_t& out) {
  const size_t slash = corner.find('/');
  const std::string_view index = corner.substr(0, slash);
  const auto r = std::from_chars(index.data(), index.data() + index.size(), out);
  return r.ec == std::errc() && r.ptr == index.data() + index.size();
}

}  // namespace

TriangleSurface read_obj(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes);
  TriangleSurface out;
  int64_t faces = 0;
  // Bounded: every pass consumes one line.
  while (s.remaining() > 0) {
    const size_t at = s.offset();
    const std::string_view line = s.next_line();
    TextScanner words(file, line, '#');
    if (words.at_end()) continue;
    const std::string_view key = words.next_token("an OBJ keyword");
    const int64_t nv = out.num_vertices();
    if (key == "v") {
      for (int k = 0; k < 3; ++k) {
        if (words.at_end()) s.fail_at(at, "vertex " + std::to_string(nv + 1) + " needs 3 numbers");
        double x = 0;
        try {
          x = words.next_double("a coordinate");
        } catch (const Error&) {
          s.fail_at(at, "vertex " + std::to_string(nv + 1) + " has " + quote_token(line.substr(words.token_start())) +
                            " where 3 numbers belong");
        }
        if (!std::isfinite(x))
          s.fail_at(at, "vertex " + std::to_string(nv + 1) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
        out.coordinates.push_back(x);
      }
    } else if (key == "f") {
      ++faces;
      int corners = 0;
      int64_t ids[3] = {0, 0, 0};
      while (!words.at_end()) {
        const std::string_view corner = words.next_token("a corner");
        int64_t index = 0;
        if (!corner_index(corner, index) || index == 0)
          s.fail_at(at, "face " + std::to_string(faces) + " has corner " + quote_token(corner) +
                            ", not a vertex index (1-based, or negative from the end)");
        // Negative indices count back from the last vertex defined so far.
        const int64_t id = index > 0 ? index - 1 : nv + index;
        if (id < 0 || (index < 0 && id >= nv))
          s.fail_at(at, "face " + std::to_string(faces) + " uses vertex " + std::to_string(index) + " of " +
                            std::to_string(nv) + " defined so far");
        if (corners < 3) ids[corners] = id;
        ++corners;
      }
      if (corners != 3)
        s.fail_at(at, "face " + std::to_string(faces) + " has " + std::to_string(corners) +
                          " vertices; only triangle surfaces are accepted");
      for (const int64_t id : ids) out.triangles.push_back(id);
    }
    // vn, vt, g, o, s, usemtl, mtllib, l, p, ...: not part of the triangle surface.
  }
  check_triangle_surface(file, out);
  return out;
}

}  // namespace hxs
