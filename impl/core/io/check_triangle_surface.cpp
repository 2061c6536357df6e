// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include "core/error.hpp"
#include "core/io/surface_readers.hpp"

namespace hxs {

void check_triangle_surface(const std::string& file, const TriangleSurface& s) {
  const int64_t nv = s.num_vertices();
  if (s.triangles.empty()) throw Error(ErrorCode::Format, file + ": no triangles");
  for (int64_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(s.coordinates[static_cast<size_t>(3 * v + k)]))
        throw Error(ErrorCode::Format,
                    file + ": vertex " + std::to_string(v) + " has a non-finite coordinate " + std::string(1, "xyz"[k]));
  for (size_t i = 0; i + 2 < s.triangles.size(); i += 3) {
    const int64_t* t = &s.triangles[i];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw Error(ErrorCode::Format, file + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                                           std::to_string(t[k]) + " of " + std::to_string(nv));
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      throw Error(ErrorCode::Format, file + ": triangle " + std::to_string(i / 3) + " repeats a vertex");
  }
}

}  // namespace hxs
