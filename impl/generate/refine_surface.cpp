// SPDX-License-Identifier: BSD-3-Clause
#include "generate/refine_surface.hpp"

#include <Eigen/Core>
#include <string>
#include <unordered_map>

#include "core/error.hpp"

namespace hxs {

RefinedSurface refine_surface(const TriangleSurface& input, double max_edge, int64_t max_triangles) {
  if (!(max_edge > 0)) throw Error(ErrorCode::InvalidArgument, "surface refinement needs a positive edge length");
  RefinedSurface out;
  out.surface = input;
  out.source.resize(static_cast<size_t>(input.num_triangles()));
  for (size_t t = 0; t < out.source.size(); ++t) out.source[t] = static_cast<int64_t>(t);
  auto& coords = out.surface.coordinates;
  auto point = [&](int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&coords[3 * v]); };
  const double limit2 = max_edge * max_edge;
  // Each pass at least halves every long edge, so 64 passes cover any finite ratio.
  for (int pass = 0; pass < 64; ++pass) {
    std::unordered_map<uint64_t, int64_t> midpoint;
    const uint64_t stride = static_cast<uint64_t>(out.surface.num_vertices()) + 1;
    auto key = [&](int64_t a, int64_t b) {
      return static_cast<uint64_t>(std::min(a, b)) * stride + static_cast<uint64_t>(std::max(a, b));
    };
    const auto& tris = out.surface.triangles;
    for (size_t i = 0; i < tris.size(); i += 3)
      for (int k = 0; k < 3; ++k) {
        const int64_t a = tris[i + k], b = tris[i + (k + 1) % 3];
        if ((point(a) - point(b)).squaredNorm() <= limit2 || midpoint.count(key(a, b))) continue;
        const Eigen::Vector3d m = 0.5 * (point(a) + point(b));
        midpoint.emplace(key(a, b), out.surface.num_vertices());
        coords.insert(coords.end(), {m.x(), m.y(), m.z()});
      }
    if (midpoint.empty()) return out;
    std::vector<int64_t> next;
    std::vector<int64_t> next_source;
    auto emit = [&](int64_t a, int64_t b, int64_t c, int64_t src) {
      next.insert(next.end(), {a, b, c});
      next_source.push_back(src);
    };
    for (size_t t = 0; t < tris.size() / 3; ++t) {
      const int64_t v[3] = {tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]};
      int64_t m[3];
      int split = 0;
      for (int k = 0; k < 3; ++k) {
        auto it = midpoint.find(key(v[k], v[(k + 1) % 3]));
        m[k] = it == midpoint.end() ? -1 : it->second;
        split += m[k] >= 0;
      }
      const int64_t src = out.source[t];
      if (split == 0) {
        emit(v[0], v[1], v[2], src);
      } else if (split == 3) {
        emit(v[0], m[0], m[2], src), emit(m[0], v[1], m[1], src), emit(m[2], m[1], v[2], src), emit(m[0], m[1], m[2], src);
      } else if (split == 1) {
        int k = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;  // edge v[k] v[k+1] is split
        emit(v[k], m[k], v[(k + 2) % 3], src), emit(m[k], v[(k + 1) % 3], v[(k + 2) % 3], src);
      } else {
        int k = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2;  // edge v[k] v[k+1] is not split
        const int64_t a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
        const int64_t mbc = m[(k + 1) % 3], mca = m[(k + 2) % 3];
        emit(mbc, c, mca, src);
        // The quad a, b, m_bc, m_ca by its shorter diagonal.
        if ((point(a) - point(mbc)).squaredNorm() <= (point(b) - point(mca)).squaredNorm())
          emit(a, b, mbc, src), emit(a, mbc, mca, src);
        else
          emit(a, b, mca, src), emit(b, mbc, mca, src);
      }
    }
    if (static_cast<int64_t>(next.size() / 3) > max_triangles)
      throw Error(ErrorCode::InvalidArgument, "refining the surface to edge " + std::to_string(max_edge) +
                                                  " needs more than " + std::to_string(max_triangles) +
                                                  " triangles: use a larger edge fraction");
    out.surface.triangles.swap(next);
    out.source.swap(next_source);
  }
  return out;
}

}  // namespace hxs
