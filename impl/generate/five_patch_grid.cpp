// SPDX-License-Identifier: BSD-3-Clause
#include "generate/five_patch_grid.hpp"

#include "core/error.hpp"

namespace hxs {

FivePatchGrid five_patch_grid(int64_t nu, int64_t nv, int64_t nr, double a) {
  if (nu < 1 || nv < 1 || nr < 1 || !(a > 0 && a < 0.5))
    throw Error(ErrorCode::InvalidArgument, "five-patch grid needs nU, nV, nR >= 1 and 0 < a < 1/2");
  FivePatchGrid g;
  auto add = [&](double x, double y, bool boundary) {
    g.points.push_back(x), g.points.push_back(y), g.on_boundary.push_back(boundary ? 1 : 0);
    return g.num_points() - 1;
  };
  // Inner grid.
  std::vector<int64_t> inner(static_cast<size_t>((nu + 1) * (nv + 1)));
  for (int64_t j = 0; j <= nv; ++j)
    for (int64_t i = 0; i <= nu; ++i)
      inner[j * (nu + 1) + i] = add(a + (1 - 2 * a) * double(i) / nu, a + (1 - 2 * a) * double(j) / nv, false);
  for (int64_t j = 0; j < nv; ++j)
    for (int64_t i = 0; i < nu; ++i) {
      const int64_t v0 = inner[j * (nu + 1) + i];
      g.quads.insert(g.quads.end(), {v0, v0 + 1, inner[(j + 1) * (nu + 1) + i + 1], inner[(j + 1) * (nu + 1) + i]});
    }
  // Loop around Q counter-clockwise from its corner (a, a): the (i, j) of each loop position.
  std::vector<std::pair<int64_t, int64_t>> loop;
  for (int64_t i = 0; i < nu; ++i) loop.emplace_back(i, 0);
  for (int64_t j = 0; j < nv; ++j) loop.emplace_back(nu, j);
  for (int64_t i = nu; i > 0; --i) loop.emplace_back(i, nv);
  for (int64_t j = nv; j > 0; --j) loop.emplace_back(0, j);
  const size_t m = loop.size();
  std::vector<int64_t> previous(m);  // the ring nearer to Q, starting with Q's own boundary
  for (size_t k = 0; k < m; ++k) previous[k] = inner[loop[k].second * (nu + 1) + loop[k].first];
  for (int64_t r = nr - 1; r >= 0; --r) {  // r = 0 is the square's boundary
    const double f = double(r) / nr;      // 0 on the side, 1 on Q
    std::vector<int64_t> ring(m);
    for (size_t k = 0; k < m; ++k) {
      const double qx = a + (1 - 2 * a) * double(loop[k].first) / nu, qy = a + (1 - 2 * a) * double(loop[k].second) / nv;
      const double sx = double(loop[k].first) / nu, sy = double(loop[k].second) / nv;
      ring[k] = add((1 - f) * sx + f * qx, (1 - f) * sy + f * qy, r == 0);
    }
    for (size_t k = 0; k < m; ++k) {
      const size_t k1 = (k + 1) % m;
      g.quads.insert(g.quads.end(), {ring[k], ring[k1], previous[k1], previous[k]});
    }
    previous.swap(ring);
  }
  return g;
}

}  // namespace hxs
