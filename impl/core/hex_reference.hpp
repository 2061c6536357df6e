// SPDX-License-Identifier: BSD-3-Clause
// Local numbering of the reference hexahedron (VTK_HEXAHEDRON order), the one place these
// tables live.
//
//          7 -------- 6            corner  (u,v,w)
//         /|         /|            0 (0,0,0)  4 (0,0,1)
//        4 -------- 5 |            1 (1,0,0)  5 (1,0,1)
//        | |        | |            2 (1,1,0)  6 (1,1,1)
//        | 3 -------|-2            3 (0,1,0)  7 (0,1,1)
//        |/         |/
//        0 -------- 1      w up, u to the right, v into the page
//
// Positive volume when 0-1-2-3 turns counter-clockwise seen from the top face 4-5-6-7.
// Faces are listed counter-clockwise seen from outside (outward normal by the right hand).
#pragma once
#include <array>

namespace hxs::hex_ref {

inline constexpr int kCorners = 8;
inline constexpr int kEdges = 12;
inline constexpr int kFaces = 6;

/// Parametric position of each corner.
inline constexpr std::array<std::array<int, 3>, 8> kCornerUvw = {{
    {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

/// Edge e joins corners kEdgeCorners[e][0] and [1]: 0-3 bottom, 4-7 top, 8-11 vertical.
inline constexpr std::array<std::array<int, 2>, 12> kEdgeCorners = {{
    {0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6}, {7, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

/// Parametric direction (0=u, 1=v, 2=w) of each edge.
inline constexpr std::array<int, 12> kEdgeDirection = {0, 1, 0, 1, 0, 1, 0, 1, 2, 2, 2, 2};

/// Face corners, counter-clockwise seen from outside. Faces 0/1 are u=0/u=1, 2/3 v=0/v=1,
/// 4/5 w=0/w=1, so face f's opposite is f^1.
inline constexpr std::array<std::array<int, 4>, 6> kFaceCorners = {{
    {0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}}};

/// Edge between face corner k and k+1 (mod 4), for each face.
inline constexpr std::array<std::array<int, 4>, 6> kFaceEdges = {{
    {8, 7, 11, 3}, {1, 10, 5, 9}, {0, 9, 4, 8}, {11, 6, 10, 2}, {3, 2, 1, 0}, {4, 5, 6, 7}}};

/// The two faces containing each edge.
inline constexpr std::array<std::array<int, 2>, 12> kEdgeFaces = {{
    {2, 4}, {1, 4}, {3, 4}, {0, 4}, {2, 5}, {1, 5}, {3, 5}, {0, 5}, {0, 2}, {1, 2}, {1, 3}, {0, 3}}};

/// The three neighbours of each corner, ordered (u, v, w neighbour).
inline constexpr std::array<std::array<int, 3>, 8> kCornerNeighbors = {{
    {1, 3, 4}, {0, 2, 5}, {3, 1, 6}, {2, 0, 7}, {5, 7, 0}, {4, 6, 1}, {7, 5, 2}, {6, 4, 3}}};

/// The three neighbours of each corner in right-handed order: det[n0-c, n1-c, n2-c] > 0 for a
/// positively oriented hex (the corner tetrahedra of Verdict's corner Jacobians).
inline constexpr std::array<std::array<int, 3>, 8> kCornerTripod = {{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

/// The three edges at each corner, in the order of kCornerNeighbors.
inline constexpr std::array<std::array<int, 3>, 8> kCornerEdges = {{
    {0, 3, 8}, {0, 1, 9}, {2, 1, 10}, {2, 3, 11}, {4, 7, 8}, {4, 5, 9}, {6, 5, 10}, {6, 7, 11}}};

/// The three faces at each corner.
inline constexpr std::array<std::array<int, 3>, 8> kCornerFaces = {{
    {0, 2, 4}, {1, 2, 4}, {1, 3, 4}, {0, 3, 4}, {0, 2, 5}, {1, 2, 5}, {1, 3, 5}, {0, 3, 5}}};

/// Local edge joining two corners, or -1 if they are not adjacent.
constexpr int edge_between(int a, int b) {
  for (int e = 0; e < kEdges; ++e) {
    if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
        (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
      return e;
  }
  return -1;
}

/// The edge along `axis` whose corners sit on side sb (0 or 1) of the next axis and side sc of
/// the one after (axes in cyclic order u, v, w), or -1.
constexpr int edge_along(int axis, int sb, int sc) {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  for (int e = 0; e < kEdges; ++e) {
    if (kEdgeDirection[e] != axis) continue;
    const auto& uvw = kCornerUvw[kEdgeCorners[e][0]];
    if (uvw[b] == sb && uvw[c] == sc) return e;
  }
  return -1;
}

/// The 4 edges parallel to edge e's direction: the edges of that direction.
constexpr std::array<int, 4> parallel_edges(int e) {
  std::array<int, 4> out{};
  int n = 0;
  for (int k = 0; k < kEdges; ++k)
    if (kEdgeDirection[k] == kEdgeDirection[e]) out[n++] = k;
  return out;
}

}  // namespace hxs::hex_ref
