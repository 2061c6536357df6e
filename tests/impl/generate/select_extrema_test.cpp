// SPDX-License-Identifier: BSD-3-Clause
#include "generate/select_extrema.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <fstream>
#include <string>

#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/surface_fixtures.hpp"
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

// A cylinder's cap (z near its length) is a disk; a band around its middle is an annulus.
TEST(SelectExtrema, EndRegionDiskTest) {
  const TriangleSurface s = fixtures::cylinder(6.0);
  std::vector<int64_t> cap, band;
  for (int64_t v = 0; v < s.num_vertices(); ++v) {
    const double z = s.coordinates[3 * v + 2];
    if (z > 6.0 - 0.4) cap.push_back(v);
    if (z > 2.5 && z < 3.5) band.push_back(v);
  }
  EXPECT_TRUE(end_region_is_disk(s, cap));
  EXPECT_FALSE(end_region_is_disk(s, band));
  EXPECT_FALSE(end_region_is_disk(s, {}));
}

// The boundary of the shared kitten hex mesh (quads split in two, as bench_generate takes it):
// the band at one end of its principal axis closed triangles that pinched the region, which the
// sweep refused ("not a disk, 0 boundary loops"); the default ends must be disks.
TEST(SelectExtrema, DefaultEndsOfTheSharedKittenAreDisks) {
  const std::string path = std::string(HXS_SHARED_DATA_DIR) + "/hex/pz_hexalab_copies/kitten.mesh";
  if (!std::ifstream(path).good()) GTEST_SKIP() << "shared data absent";
  const HexMesh mesh = read_hex_mesh(path).mesh;
  const HexTopology& topology = mesh.topology();
  std::vector<int64_t> index(static_cast<size_t>(mesh.num_vertices()), -1);
  TriangleSurface s;
  auto vertex = [&](VertexId v) {
    int64_t& i = index[static_cast<size_t>(v.value())];
    if (i < 0) {
      i = s.num_vertices();
      const double* p = &mesh.coordinates()[3 * static_cast<size_t>(v.value())];
      s.coordinates.insert(s.coordinates.end(), p, p + 3);
    }
    return i;
  };
  for (const QuadId q : topology.boundary_quads()) {
    const auto c = topology.quad_vertices(q);
    const int64_t a = vertex(c[0]), b = vertex(c[1]), d = vertex(c[2]), e = vertex(c[3]);
    s.triangles.insert(s.triangles.end(), {a, b, d, a, d, e});
  }
  const ExtremaSets sets = select_extrema(s, SweepOptions{});
  EXPECT_TRUE(end_region_is_disk(s, sets.minimum));
  EXPECT_TRUE(end_region_is_disk(s, sets.maximum));
}

}  // namespace
}  // namespace hxs
