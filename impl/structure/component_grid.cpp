// SPDX-License-Identifier: BSD-3-Clause
#include "structure/component_grid.hpp"

#include <algorithm>
#include <functional>
#include <string>
#include <utility>

#include "core/hex_reference.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

using hex_ref::kCornerUvw;
using hex_ref::kEdgeFaces;

// Local edge shared by two faces of the reference hex (-1 for equal or opposite faces).
constexpr std::array<std::array<int8_t, 6>, 6> make_faces_edge() {
  std::array<std::array<int8_t, 6>, 6> t{};
  for (auto& row : t)
    for (auto& x : row) x = -1;
  for (int e = 0; e < 12; ++e) {
    t[kEdgeFaces[e][0]][kEdgeFaces[e][1]] = static_cast<int8_t>(e);
    t[kEdgeFaces[e][1]][kEdgeFaces[e][0]] = static_cast<int8_t>(e);
  }
  return t;
}
constexpr auto kFacesEdge = make_faces_edge();

constexpr int corner_at(int u, int v, int w) {
  for (int c = 0; c < 8; ++c)
    if (kCornerUvw[c][0] == u && kCornerUvw[c][1] == v && kCornerUvw[c][2] == w) return c;
  return -1;
}

// Tables of corner_at and hex_ref::edge_along, so the per-hex loops only index.
constexpr std::array<std::array<std::array<int8_t, 2>, 2>, 3> make_block_edges() {
  std::array<std::array<std::array<int8_t, 2>, 2>, 3> t{};
  for (int a = 0; a < 3; ++a)
    for (int sb = 0; sb < 2; ++sb)
      for (int sc = 0; sc < 2; ++sc) t[a][sb][sc] = static_cast<int8_t>(hex_ref::edge_along(a, sb, sc));
  return t;
}
constexpr auto kBlockEdge = make_block_edges();
constexpr std::array<int8_t, 8> make_corner_at() {
  std::array<int8_t, 8> t{};
  for (int u = 0; u < 2; ++u)
    for (int v = 0; v < 2; ++v)
      for (int w = 0; w < 2; ++w) t[u + 2 * v + 4 * w] = static_cast<int8_t>(corner_at(u, v, w));
  return t;
}
constexpr auto kCornerAt = make_corner_at();

// A hex's local frame: the local face on the -i, -j and -k side.
struct Frame {
  int8_t neg[3];
  uint16_t encode() const { return static_cast<uint16_t>(neg[0] | (neg[1] << 3) | (neg[2] << 6)); }
  static Frame decode(uint16_t x) {
    return {{static_cast<int8_t>(x & 7), static_cast<int8_t>((x >> 3) & 7), static_cast<int8_t>((x >> 6) & 7)}};
  }
  /// Block direction (2·axis + positive) of local face f.
  int direction(int f) const {
    for (int a = 0; a < 3; ++a) {
      if (f == neg[a]) return 2 * a;
      if (f == (neg[a] ^ 1)) return 2 * a + 1;
    }
    return -1;
  }
  /// Local face facing block direction d.
  int face(int d) const { return (d & 1) ? (neg[d >> 1] ^ 1) : neg[d >> 1]; }
};

struct Failure {
  std::string reason;
};

class Parameteriser {
 public:
  Parameteriser(const HexMesh& mesh, const HexTopology& t, const std::vector<int32_t>& quad_patch,
                const std::vector<int32_t>& edge_of_mesh_edge, BaseComplex& bc)
      : mesh_(mesh), t_(t), quad_patch_(quad_patch), edge_of_(edge_of_mesh_edge), bc_(bc),
        frame_(static_cast<size_t>(t.num_hexes()), 0) {
    for (size_t n = 0; n < bc.node_vertex.size(); ++n) nodes_.emplace_back(bc.node_vertex[n], static_cast<int32_t>(n));
    std::sort(nodes_.begin(), nodes_.end());
  }

  void run(int threads, const Progress& progress) {
    const int64_t nc = bc_.num_components();
    bc_.hex_ijk.assign(static_cast<size_t>(t_.num_hexes()), kUnset);
    bc_.component_dims.assign(static_cast<size_t>(nc), {0, 0, 0});
    bc_.component_corners.assign(static_cast<size_t>(nc), {-1, -1, -1, -1, -1, -1, -1, -1});
    bc_.component_edges.assign(static_cast<size_t>(nc), {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1});
    bc_.component_sides.assign(static_cast<size_t>(nc), {-1, -1, -1, -1, -1, -1});
    // Components are independent (a walk never leaves its component, and each writes only its
    // own hexes and slots), so pieces of them run in parallel; each piece keeps its problems,
    // appended afterwards in component order.
    constexpr int64_t kGrain = 64;
    if (t_.num_hexes() < 50000) threads = 1;  // threads would cost more than they save
    const int64_t pieces = (nc + kGrain - 1) / kGrain;
    std::vector<std::vector<std::string>> problems(static_cast<size_t>(pieces));
    parallel_ranges(nc, kGrain, threads, progress, "parameterising components", [&](int64_t begin, int64_t end) {
      for (int64_t c = begin; c < end; ++c) {
        const ComponentId id(c);
        try {
          std::array<int32_t, 3> dims{};
          if (known_ && (*known_)(id, bc_.component_hex_list(id), bc_.hex_ijk, frame_, dims)) {
            // A block known from an earlier extraction: its hexes' positions are copied in, so
            // only the checks and the read-off run; if they fail, it is parameterised afresh.
            try {
              read_off(id, {dims[0], dims[1], dims[2]});
              continue;
            } catch (const Failure&) {
              for (HexId h : bc_.component_hex_list(id)) bc_.hex_ijk[h.value()] = kUnset;
            }
          }
          parameterise(id);
        } catch (const Failure& f) {
          const auto hexes = bc_.component_hex_list(id);
          for (HexId h : hexes) {
            bc_.hex_ijk[h.value()] = 0;
            frame_[h.value()] = 0;
          }
          bc_.component_degenerate[c] = 1;
          bc_.component_dims[c] = {0, 0, 0};
          bc_.component_corners[c].fill(-1);
          bc_.component_edges[c].fill(-1);
          bc_.component_sides[c].fill(-1);
          problems[static_cast<size_t>(begin / kGrain)].push_back(
              "component " + std::to_string(c) + " (" + std::to_string(hexes.size()) +
              " hexes) is not a topological cube: " + f.reason);
        }
      }
    });
    for (auto& piece : problems)
      for (std::string& p : piece) bc_.problems.push_back(std::move(p));
    bc_.hex_frame = std::move(frame_);
  }

  const KnownBlocks* known_ = nullptr;

 private:
  static constexpr uint64_t kUnset = ~uint64_t(0);

  bool closed(QuadId q) const { return quad_patch_[q.value()] >= 0 || t_.is_boundary_quad(q); }
  bool open(HexId h, int f) const { return !closed(t_.hex_quad(h, f)); }

  // g's face holding the same edge of the shared quad as h's face f_side, across h's face
  // f_cross (entered as g's face fe).
  int transfer(HexId h, int f_cross, int f_side, HexId g, int fe) const {
    const int le = kFacesEdge[f_cross][f_side];
    if (le < 0) return -1;
    const int lg = t_.local_edge_of(g, t_.hex_edge(h, le));
    if (lg < 0) return -1;
    const int a = kEdgeFaces[lg][0], b = kEdgeFaces[lg][1];
    return a == fe ? b : (b == fe ? a : -1);
  }

  // Moves across the open local face f of h; returns the neighbour and its frame.
  std::pair<HexId, Frame> move(HexId h, const Frame& fr, int f) const {
    const QuadId q = t_.hex_quad(h, f);
    const HexId g = t_.quad_other_hex(q, h);
    const int fe = g.valid() ? t_.local_face_of(g, q) : -1;
    if (fe < 0) throw Failure{"hex " + std::to_string(h.value()) + " has no neighbour across an open face"};
    Frame out{};
    for (int a = 0; a < 3; ++a) {
      if (fr.neg[a] == f) out.neg[a] = static_cast<int8_t>(fe ^ 1);
      else if ((fr.neg[a] ^ 1) == f) out.neg[a] = static_cast<int8_t>(fe);
      else {
        const int x = transfer(h, f, fr.neg[a], g, fe);
        if (x < 0) throw Failure{"hexes " + std::to_string(h.value()) + " and " + std::to_string(g.value()) +
                                 " do not share their quad's edges"};
        out.neg[a] = static_cast<int8_t>(x);
      }
    }
    if ((out.neg[0] >> 1) == (out.neg[1] >> 1) || (out.neg[0] >> 1) == (out.neg[2] >> 1) ||
        (out.neg[1] >> 1) == (out.neg[2] >> 1))
      throw Failure{"hex " + std::to_string(g.value()) + " gets a degenerate frame"};
    return {g, out};
  }

  int32_t node_at(int64_t vertex) const {
    auto it = std::lower_bound(nodes_.begin(), nodes_.end(), std::make_pair(static_cast<int32_t>(vertex), INT32_MIN));
    return it != nodes_.end() && it->first == vertex ? it->second : -1;
  }

  void parameterise(ComponentId c) {
    const auto hexes = bc_.component_hex_list(c);
    const int64_t n = static_cast<int64_t>(hexes.size());
    // 1. Walk to a corner hex along -i, -j, -k of the first hex's frame.
    HexId h = hexes[0];
    Frame fr{{0, 2, 4}};
    bool corner = false;
    for (int round = 0; round < 3 && !corner; ++round) {
      for (int a = 0; a < 3; ++a)
        for (int64_t steps = 0; open(h, fr.neg[a]); ++steps) {
          if (steps > n) throw Failure{"a walk across opposite faces does not end (the block wraps around)"};
          std::tie(h, fr) = move(h, fr, fr.neg[a]);
        }
      corner = !open(h, fr.neg[0]) && !open(h, fr.neg[1]) && !open(h, fr.neg[2]);
    }
    if (!corner) throw Failure{"no corner hex found"};
    // 2. Enumerate the block, i fastest.
    std::array<int64_t, 3> dims = {-1, -1, -1};
    int64_t count = 0;
    auto check_length = [&](int axis, int64_t length) {
      if (dims[axis] < 0) dims[axis] = length;
      else if (dims[axis] != length)
        throw Failure{std::string("rows along ") + "ijk"[axis] + " have different lengths (" + std::to_string(dims[axis]) +
                      " and " + std::to_string(length) + ")"};
    };
    HexId layer = h;
    Frame layer_fr = fr;
    for (int64_t k = 0;; ++k) {
      HexId row = layer;
      Frame row_fr = layer_fr;
      for (int64_t j = 0;; ++j) {
        HexId cur = row;
        Frame cur_fr = row_fr;
        for (int64_t i = 0;; ++i) {
          if (bc_.hex_ijk[cur.value()] != kUnset) throw Failure{"hex " + std::to_string(cur.value()) + " is reached twice"};
          if (++count > n || i > static_cast<int64_t>(kIjkMask) || j > static_cast<int64_t>(kIjkMask) ||
              k > static_cast<int64_t>(kIjkMask))
            throw Failure{"the block walk leaves the component"};
          bc_.hex_ijk[cur.value()] = pack_ijk(i, j, k);
          frame_[cur.value()] = cur_fr.encode();
          const int plus_i = cur_fr.neg[0] ^ 1;
          if (!open(cur, plus_i)) {
            check_length(0, i + 1);
            break;
          }
          std::tie(cur, cur_fr) = move(cur, cur_fr, plus_i);
        }
        const int plus_j = row_fr.neg[1] ^ 1;
        if (!open(row, plus_j)) {
          check_length(1, j + 1);
          break;
        }
        std::tie(row, row_fr) = move(row, row_fr, plus_j);
      }
      const int plus_k = layer_fr.neg[2] ^ 1;
      if (!open(layer, plus_k)) {
        check_length(2, k + 1);
        break;
      }
      std::tie(layer, layer_fr) = move(layer, layer_fr, plus_k);
    }
    if (count != n || dims[0] * dims[1] * dims[2] != n)
      throw Failure{"the block " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                    std::to_string(dims[2]) + " does not cover its " + std::to_string(n) + " hexes"};
    read_off(c, dims);
  }

  // 3. Checks every face of every hex of c, whose hex_ijk and frames are set, and reads off
  // sides, block edges and corners.
  void read_off(ComponentId c, const std::array<int64_t, 3>& dims) {
    const auto hexes = bc_.component_hex_list(c);
    std::array<int32_t, 6> sides;
    sides.fill(-1);
    std::array<int32_t, 12> edges;
    edges.fill(-1);
    std::array<int32_t, 8> corners;
    corners.fill(-1);
    for (HexId x : hexes) {
      const auto p = unpack_ijk(bc_.hex_ijk[x.value()]);
      const Frame f = Frame::decode(frame_[x.value()]);
      bool at[3][2];
      for (int a = 0; a < 3; ++a) {
        at[a][0] = p[a] == 0;
        at[a][1] = p[a] == dims[a] - 1;
      }
      for (int d = 0; d < 6; ++d) {
        const int a = d >> 1, s = d & 1;
        const QuadId q = t_.hex_quad(x, f.face(d));
        if (closed(q) != at[a][s])
          throw Failure{"hex " + std::to_string(x.value()) + (at[a][s] ? " has an open face on the block side"
                                                                       : " has a patch face inside the block")};
        if (!at[a][s]) {
          auto want = p;
          want[a] += s ? 1 : -1;
          const HexId g = t_.quad_other_hex(q, x);
          if (!g.valid() || bc_.hex_ijk[g.value()] != pack_ijk(want[0], want[1], want[2]))
            throw Failure{"hex " + std::to_string(x.value()) + " and its neighbour are not block neighbours"};
          continue;
        }
        const int32_t patch = quad_patch_[q.value()];
        if (patch < 0) throw Failure{"boundary quad " + std::to_string(q.value()) + " is in no patch"};
        if (sides[d] >= 0 && sides[d] != patch) throw Failure{"a block side has more than one patch"};
        sides[d] = patch;
      }
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, cc = (a + 2) % 3;
        for (int sb = 0; sb < 2; ++sb)
          for (int sc = 0; sc < 2; ++sc) {
            if (!at[b][sb] || !at[cc][sc]) continue;
            const int le = kFacesEdge[f.face(2 * b + sb)][f.face(2 * cc + sc)];
            const int32_t be = edge_of_[t_.hex_edge(x, le).value()];
            int32_t& slot = edges[kBlockEdge[a][sb][sc]];
            if (be < 0) throw Failure{"a block edge is not on a base-complex edge"};
            if (slot >= 0 && slot != be) throw Failure{"a block edge consists of more than one base-complex edge"};
            slot = be;
          }
      }
      for (int corner_id = 0; corner_id < 8; ++corner_id) {
        const auto& uvw = kCornerUvw[corner_id];
        if (!at[0][uvw[0]] || !at[1][uvw[1]] || !at[2][uvw[2]]) continue;
        int local[3] = {0, 0, 0};
        for (int a = 0; a < 3; ++a) {
          const int face = f.face(2 * a + uvw[a]);
          local[face >> 1] = face & 1;
        }
        const int64_t v = mesh_.hex_vertex(x, kCornerAt[local[0] + 2 * local[1] + 4 * local[2]]).value();
        const int32_t node = node_at(v);
        if (node < 0) throw Failure{"block corner vertex " + std::to_string(v) + " is not a base-complex node"};
        corners[corner_id] = node;
      }
    }
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (sides[i] == sides[j]) throw Failure{"two block sides are the same patch"};
    for (int e = 0; e < 12; ++e) {
      for (int e2 = e + 1; e2 < 12; ++e2)
        if (edges[e] == edges[e2]) throw Failure{"two block edges are the same base-complex edge"};
      const BaseEdgeId be(edges[e]);
      const int64_t length = bc_.edge_chain_offsets[be.value() + 1] - bc_.edge_chain_offsets[be.value()] - 1;
      if (length != dims[hex_ref::kEdgeDirection[e]]) throw Failure{"a base-complex edge runs past a block corner"};
    }
    bc_.component_dims[c.value()] = {static_cast<int32_t>(dims[0]), static_cast<int32_t>(dims[1]),
                                     static_cast<int32_t>(dims[2])};
    bc_.component_corners[c.value()] = corners;
    bc_.component_edges[c.value()] = edges;
    bc_.component_sides[c.value()] = sides;
  }

  const HexMesh& mesh_;
  const HexTopology& t_;
  const std::vector<int32_t>& quad_patch_;
  const std::vector<int32_t>& edge_of_;
  BaseComplex& bc_;
  std::vector<uint16_t> frame_;                    // per hex, transient
  std::vector<std::pair<int32_t, int32_t>> nodes_;  // (vertex, node), sorted
};

}  // namespace

void parameterise_components(const HexMesh& mesh, const HexTopology& topology, const std::vector<int32_t>& quad_patch,
                             const std::vector<int32_t>& edge_of_mesh_edge, BaseComplex& bc, const Progress& progress,
                             int threads, const KnownBlocks* known) {
  Parameteriser p(mesh, topology, quad_patch, edge_of_mesh_edge, bc);
  p.known_ = known;
  p.run(threads, progress);
}

}  // namespace hxs
