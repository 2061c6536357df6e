// SPDX-License-Identifier: BSD-3-Clause
#include "align/transfinite_displacement.hpp"

#include <cstddef>

namespace hxs {

void fill_patch_interior(int64_t n0, int64_t n1, std::vector<Displacement>& d) {
  auto at = [&](int64_t i, int64_t j) -> Displacement& { return d[static_cast<size_t>(i + (n0 + 1) * j)]; };
  for (int64_t j = 1; j < n1; ++j)
    for (int64_t i = 1; i < n0; ++i) {
      const double u = static_cast<double>(i) / static_cast<double>(n0), v = static_cast<double>(j) / static_cast<double>(n1);
      Displacement r{};
      for (int a = 0; a < 3; ++a)
        r[a] = (1 - u) * at(0, j)[a] + u * at(n0, j)[a] + (1 - v) * at(i, 0)[a] + v * at(i, n1)[a] -
               ((1 - u) * (1 - v) * at(0, 0)[a] + u * (1 - v) * at(n0, 0)[a] + (1 - u) * v * at(0, n1)[a] +
                u * v * at(n0, n1)[a]);
      at(i, j) = r;
    }
}

void fill_block_interior(int64_t n0, int64_t n1, int64_t n2, std::vector<Displacement>& d) {
  auto at = [&](int64_t i, int64_t j, int64_t k) -> const Displacement& {
    return d[static_cast<size_t>(i + (n0 + 1) * (j + (n1 + 1) * k))];
  };
  const int64_t n[3] = {n0, n1, n2};
  for (int64_t k = 1; k < n2; ++k)
    for (int64_t j = 1; j < n1; ++j)
      for (int64_t i = 1; i < n0; ++i) {
        const int64_t p[3] = {i, j, k};
        double s[3];
        for (int a = 0; a < 3; ++a) s[a] = static_cast<double>(p[a]) / static_cast<double>(n[a]);
        // The point with axis a moved to side e (0 or 1), as lattice indices.
        auto moved = [&](std::array<int, 3> side) {
          int64_t q[3];
          for (int a = 0; a < 3; ++a) q[a] = side[a] < 0 ? p[a] : side[a] * n[a];
          return at(q[0], q[1], q[2]);
        };
        auto weight = [&](int a, int side) { return side ? s[a] : 1 - s[a]; };
        Displacement r{};
        for (int a = 0; a < 3; ++a)
          for (int e = 0; e < 2; ++e) {
            std::array<int, 3> side{-1, -1, -1};
            side[a] = e;
            const Displacement& f = moved(side);
            const double w = weight(a, e);
            for (int c = 0; c < 3; ++c) r[c] += w * f[c];
          }
        for (int a = 0; a < 3; ++a) {
          const int b = (a + 1) % 3;
          for (int ea = 0; ea < 2; ++ea)
            for (int eb = 0; eb < 2; ++eb) {
              std::array<int, 3> side{-1, -1, -1};
              side[a] = ea;
              side[b] = eb;
              const Displacement& f = moved(side);
              const double w = weight(a, ea) * weight(b, eb);
              for (int c = 0; c < 3; ++c) r[c] -= w * f[c];
            }
        }
        for (int corner = 0; corner < 8; ++corner) {
          const std::array<int, 3> side{corner & 1, (corner >> 1) & 1, (corner >> 2) & 1};
          const Displacement& f = moved(side);
          const double w = weight(0, side[0]) * weight(1, side[1]) * weight(2, side[2]);
          for (int c = 0; c < 3; ++c) r[c] += w * f[c];
        }
        d[static_cast<size_t>(i + (n0 + 1) * (j + (n1 + 1) * k))] = r;
      }
}

}  // namespace hxs
