// SPDX-License-Identifier: BSD-3-Clause
#include "generate/select_extrema.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "impl/generate/branching_surfaces.hpp"

namespace hxs {
namespace {

// The Y tube's two arm tips are equally far along its principal axis, so an end band there
// catches both: the default end must be the one patch around the extreme vertex, not two
// (which the sweep would refuse as a non-disk end region).
TEST(SelectExtrema, DefaultEndIsOnePatchAroundTheExtremeVertex) {
  const TriangleSurface s = fixtures::y_tube(0.1);
  SweepOptions o;
  o.default_end_band = 0.1;  // wide enough to reach both arm tips
  const ExtremaSets sets = select_extrema(s, o);
  ASSERT_FALSE(sets.minimum.empty());
  ASSERT_FALSE(sets.maximum.empty());
  // One end is on the stem's cap (|x| small), the other on one arm only (x of one sign).
  const auto& arm = std::abs(s.coordinates[3 * sets.minimum.front()]) > 0.5 ? sets.minimum : sets.maximum;
  const bool left = s.coordinates[3 * arm.front()] < 0;
  for (int64_t v : arm) EXPECT_EQ(s.coordinates[3 * v] < 0, left) << "vertex " << v << " is on the other arm";
  // The patch has at least 4 whole triangles, connected (through vertices, which edge-connected
  // triangles also are).
  const std::set<int64_t> in(arm.begin(), arm.end());
  std::vector<int64_t> whole;
  for (int64_t t = 0; t < s.num_triangles(); ++t)
    if (in.count(s.triangles[3 * t]) && in.count(s.triangles[3 * t + 1]) && in.count(s.triangles[3 * t + 2]))
      whole.push_back(t);
  EXPECT_GE(whole.size(), 4u);
  std::set<int64_t> reached{s.triangles[3 * whole.front()]};
  for (size_t pass = 0; pass < whole.size(); ++pass)
    for (int64_t t : whole) {
      const int64_t* v = &s.triangles[3 * t];
      if (reached.count(v[0]) || reached.count(v[1]) || reached.count(v[2])) reached.insert({v[0], v[1], v[2]});
    }
  EXPECT_EQ(reached.size(), in.size());
}

}  // namespace
}  // namespace hxs
