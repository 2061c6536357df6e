// SPDX-License-Identifier: BSD-3-Clause
#include "generate/five_patch_grid.hpp"

#include "core/error.hpp"

namespace hxs {

FivePatchGrid five_patch_grid(int64_t nu, int64_t nv, int64_t nr, double a) {
  if (nu < 1 || nv < 1 || nr < 1 || !(a > 0 && a < 0.5))
    throw Error(ErrorCode::InvalidArgument, "five-patch grid needs nU, nV, nR >= 1 and 0 < a < 1/2");
  FivePatchGrid g;
  g.nu = nu, g.nv = nv, g.nr = nr;
  for (int64_t i = 0; i < nu; ++i) g.loop.push_back({{i, 0}});
  for (int64_t j = 0; j < nv; ++j) g.loop.push_back({{nu, j}});
  for (int64_t i = nu; i > 0; --i) g.loop.push_back({{i, nv}});
  for (int64_t j = nv; j > 0; --j) g.loop.push_back({{0, j}});
  const size_t m = g.loop.size();
  const int64_t num_points = (nu + 1) * (nv + 1) + nr * static_cast<int64_t>(m);
  g.on_boundary.assign(static_cast<size_t>(num_points), 0);
  int64_t next = 0;
  g.inner.resize(static_cast<size_t>((nu + 1) * (nv + 1)));
  for (int64_t& id : g.inner) id = next++;
  g.rings.resize(static_cast<size_t>(nr) * m);
  for (int64_t r = nr - 1; r >= 0; --r)  // outermost ring numbered last
    for (size_t k = 0; k < m; ++k) {
      g.rings[static_cast<size_t>(r) * m + k] = next;
      g.on_boundary[static_cast<size_t>(next++)] = r == 0;
    }
  for (int64_t j = 0; j < nv; ++j)
    for (int64_t i = 0; i < nu; ++i) {
      const int64_t v0 = g.inner[j * (nu + 1) + i];
      g.quads.insert(g.quads.end(), {v0, v0 + 1, g.inner[(j + 1) * (nu + 1) + i + 1], g.inner[(j + 1) * (nu + 1) + i]});
    }
  for (int64_t r = nr - 1; r >= 0; --r)
    for (size_t k = 0; k < m; ++k) {
      const size_t k1 = (k + 1) % m;
      auto ring = [&](int64_t rr, size_t kk) {
        return rr == nr ? g.inner[g.loop[kk][1] * (nu + 1) + g.loop[kk][0]] : g.rings[static_cast<size_t>(rr) * m + kk];
      };
      g.quads.insert(g.quads.end(), {ring(r, k), ring(r, k1), ring(r + 1, k1), ring(r + 1, k)});
    }
  g.location.resize(static_cast<size_t>(num_points));
  for (int64_t j = 0; j <= nv; ++j)
    for (int64_t i = 0; i <= nu; ++i) g.location[static_cast<size_t>(g.q_point(i, j))] = {{i, j, nr}};
  for (int64_t r = 0; r < nr; ++r)
    for (size_t k = 0; k < m; ++k) g.location[static_cast<size_t>(g.rings[static_cast<size_t>(r) * m + k])] = {{g.loop[k][0], g.loop[k][1], r}};
  std::vector<double> q_loop;
  for (const auto& ij : g.loop) {
    q_loop.push_back(a + (1 - 2 * a) * double(ij[0]) / double(nu));
    q_loop.push_back(a + (1 - 2 * a) * double(ij[1]) / double(nv));
  }
  g.points = place_five_patch_grid(g, q_loop);
  return g;
}

std::vector<double> place_five_patch_grid(const FivePatchGrid& g, const std::vector<double>& q_loop) {
  const size_t m = g.loop.size();
  if (q_loop.size() != 2 * m) throw Error(ErrorCode::Internal, "five-patch layout: Q loop size mismatch");
  const int64_t nu = g.nu, nv = g.nv;
  std::vector<double> points(static_cast<size_t>(2 * ((nu + 1) * (nv + 1) + g.nr * static_cast<int64_t>(m))));
  auto q = [&](int64_t i, int64_t j, int d) { return q_loop[2 * static_cast<size_t>(g.loop_position(i, j)) + d]; };
  for (int64_t j = 0; j <= nv; ++j)
    for (int64_t i = 0; i <= nu; ++i) {
      const double s = double(i) / double(nu), t = double(j) / double(nv);
      const int64_t id = g.inner[j * (nu + 1) + i];
      for (int d = 0; d < 2; ++d) {
        // Coons patch: the two ruled surfaces minus the bilinear corner term.
        const double ruled_t = (1 - t) * q(i, 0, d) + t * q(i, nv, d);
        const double ruled_s = (1 - s) * q(0, j, d) + s * q(nu, j, d);
        const double bilinear = (1 - s) * (1 - t) * q(0, 0, d) + s * (1 - t) * q(nu, 0, d) + s * t * q(nu, nv, d) +
                                (1 - s) * t * q(0, nv, d);
        points[2 * id + d] = ruled_t + ruled_s - bilinear;
      }
    }
  for (int64_t r = 0; r < g.nr; ++r) {
    const double f = double(r) / double(g.nr);  // 0 on the side, 1 on Q
    for (size_t k = 0; k < m; ++k) {
      const auto side = g.side_point(k);
      const int64_t id = g.rings[static_cast<size_t>(r) * m + k];
      for (int d = 0; d < 2; ++d) points[2 * id + d] = (1 - f) * side[d] + f * q_loop[2 * k + d];
    }
  }
  return points;
}

}  // namespace hxs
