// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include "core/error.hpp"
#include "core/io/surface_readers.hpp"
#include "core/io/text_scanner.hpp"

namespace hxs {

TriangleSurface read_off(const std::string& file, std::string_view bytes) {
  TextScanner s(file, bytes, '#');
  if (s.at_end()) s.fail("empty file");
  const std::string_view magic = s.next_token("the OFF header");
  if (magic.size() < 3 || !iequals(magic.substr(magic.size() - 3), "OFF")) s.fail("not an OFF file: " + quote_token(magic));
  if (magic.find('4') != std::string_view::npos || magic.find('n') != std::string_view::npos)
    s.fail("only 3-D OFF files are read, not " + quote_token(magic));
  if (iequals(s.peek_token(), "BINARY")) {
    s.next_token("BINARY");
    throw Error(ErrorCode::Unsupported, s.message("binary OFF files are not supported; use ASCII OFF"));
  }
  const int64_t nv = s.next_count("the vertex count");
  const int64_t nf = s.next_count("the face count");
  s.next_line();  // the edge count, unused
  // A vertex line holds at least "0 0 0\n", a face line "3 0 1 2\n".
  s.check_fits(nv, 6, "vertex");
  s.check_fits(nf, 8, "face");
  TriangleSurface out;
  out.coordinates.resize(static_cast<size_t>(3 * nv));
  for (int64_t v = 0; v < nv; ++v) {
    for (int k = 0; k < 3; ++k) {
      const double x = s.next_double("a coordinate");
      if (!std::isfinite(x))
        s.fail("vertex " + std::to_string(v) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
      out.coordinates[static_cast<size_t>(3 * v + k)] = x;
    }
    s.next_line();  // colours, normals: not needed
  }
  s.check_fits(nf, 8, "face");
  out.triangles.resize(static_cast<size_t>(3 * nf));
  for (int64_t f = 0; f < nf; ++f) {
    const int64_t k = s.next_int("a face's vertex count");
    if (k != 3)
      s.fail("face " + std::to_string(f) + " has " + std::to_string(k) +
             " vertices; only triangle surfaces are accepted");
    for (int j = 0; j < 3; ++j) {
      const int64_t id = s.next_int("a vertex id");
      if (id < 0 || id >= nv)
        s.fail("face " + std::to_string(f) + " uses vertex " + std::to_string(id) + " of " + std::to_string(nv));
      out.triangles[static_cast<size_t>(3 * f + j)] = id;
    }
    s.next_line();  // face colours
  }
  if (!s.at_end()) s.fail("unexpected " + quote_token(s.peek_token()) + " after the " + std::to_string(nf) + " faces");
  check_triangle_surface(file, out);
  return out;
}

}  // namespace hxs
