// SPDX-License-Identifier: BSD-3-Clause
#include "core/hex_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace hxs::hex_ref;

TEST(HexReference, FaceEdgesJoinConsecutiveFaceCorners) {
  for (int f = 0; f < kFaces; ++f)
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(kFaceEdges[f][k], edge_between(kFaceCorners[f][k], kFaceCorners[f][(k + 1) % 4])) << f << " " << k;
}

TEST(HexReference, EdgeFacesContainTheEdge) {
  for (int e = 0; e < kEdges; ++e) {
    int count = 0;
    for (int f = 0; f < kFaces; ++f) {
      const bool has = std::count(kFaceEdges[f].begin(), kFaceEdges[f].end(), e) == 1;
      const bool listed = kEdgeFaces[e][0] == f || kEdgeFaces[e][1] == f;
      EXPECT_EQ(has, listed) << "edge " << e << " face " << f;
      count += has;
    }
    EXPECT_EQ(count, 2);
  }
}

TEST(HexReference, CornerTablesAgree) {
  for (int c = 0; c < kCorners; ++c) {
    for (int k = 0; k < 3; ++k) {
      const int n = kCornerNeighbors[c][k];
      EXPECT_EQ(kCornerEdges[c][k], edge_between(c, n));
      // neighbour k differs from c in parametric coordinate k only
      for (int d = 0; d < 3; ++d) EXPECT_EQ(kCornerUvw[c][d] != kCornerUvw[n][d], d == k) << c << " " << k;
      EXPECT_EQ(kEdgeDirection[kCornerEdges[c][k]], k);
    }
    for (int f : kCornerFaces[c]) EXPECT_EQ(std::count(kFaceCorners[f].begin(), kFaceCorners[f].end(), c), 1);
  }
}

TEST(HexReference, FacesAreOutwardAndOppositeFacesPair) {
  for (int f = 0; f < kFaces; ++f) {
    // Face f lies on the plane where coordinate f/2 equals f%2.
    for (int c : kFaceCorners[f]) EXPECT_EQ(kCornerUvw[c][f / 2], f % 2);
    // Outward normal of the unit cube face by the right-hand rule.
    const auto& a = kCornerUvw[kFaceCorners[f][0]];
    const auto& b = kCornerUvw[kFaceCorners[f][1]];
    const auto& c = kCornerUvw[kFaceCorners[f][3]];
    const int u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const int v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const int n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    EXPECT_EQ(n[f / 2], f % 2 ? 1 : -1) << "face " << f;
  }
}

TEST(HexReference, CornerTripodsAreRightHandedOnTheUnitCube) {
  for (int c = 0; c < kCorners; ++c) {
    int d[3][3];
    for (int k = 0; k < 3; ++k)
      for (int x = 0; x < 3; ++x) d[k][x] = kCornerUvw[kCornerTripod[c][k]][x] - kCornerUvw[c][x];
    const int det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                    d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    EXPECT_EQ(det, 1) << "corner " << c;
  }
}
