// SPDX-License-Identifier: BSD-3-Clause
#include "param/resample_base_complex.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "param/sheet_layer_counts.hpp"
#include "structure/component_lattice.hpp"

namespace hxs {
namespace {

struct Key {
  int64_t entity, id, p, q;
  bool operator==(const Key& o) const { return entity == o.entity && id == o.id && p == o.p && q == o.q; }
};
struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h = static_cast<uint64_t>(k.entity) * 0x9E3779B97F4A7C15ull;
    for (int64_t x : {k.id, k.p, k.q}) h = (h ^ static_cast<uint64_t>(x)) * 0xBF58476D1CE4E5B9ull + (h >> 29);
    return static_cast<size_t>(h);
  }
};

class Resampler {
 public:
  Resampler(const HexMesh& mesh, const Structure& s, const std::vector<int64_t>& layers)
      : mesh_(mesh), s_(s), layers_(layers) {}

  ResampledMesh run() {
    const BaseComplex& bc = s_.base_complex;
    for (int64_t c = 0; c < bc.num_components(); ++c) add_component(c);
    ResampledMesh out;
    out.mesh = HexMesh(std::move(coordinates_), std::move(hexes_));
    out.vertex_entity = std::move(entity_);
    out.vertex_entity_id = std::move(entity_id_);
    return out;
  }

 private:
  int64_t vertex_for(const Key& key, const double* p) {
    auto [it, fresh] = ids_.emplace(key, static_cast<int64_t>(entity_.size()));
    if (fresh) {
      coordinates_.insert(coordinates_.end(), p, p + 3);
      entity_.push_back(static_cast<BaseComplexEntity>(key.entity));
      entity_id_.push_back(key.id);
    }
    return it->second;
  }

  void add_component(int64_t c) {
    const BaseComplex& bc = s_.base_complex;
    const ComponentLattice old = component_lattice(mesh_, bc, ComponentId(c));
    const auto sheets = component_axis_sheets(s_, c);
    const std::array<int64_t, 3> d = {old.dims[0], old.dims[1], old.dims[2]};
    const std::array<int64_t, 3> n = {layers_[sheets[0]], layers_[sheets[1]], layers_[sheets[2]]};
    auto old_vertex = [&](int64_t i, int64_t j, int64_t k) { return old.vertices[static_cast<size_t>(old.vertex_index(i, j, k))]; };
    const auto& xyz = mesh_.coordinates();

    std::vector<int64_t> ids(static_cast<size_t>((n[0] + 1) * (n[1] + 1) * (n[2] + 1)));
    for (int64_t K = 0; K <= n[2]; ++K)
      for (int64_t J = 0; J <= n[1]; ++J)
        for (int64_t I = 0; I <= n[0]; ++I) {
          const std::array<int64_t, 3> at = {I, J, K};
          // Old fractional lattice position; exact integers on the block's sides.
          double pos[3];
          int64_t cell[3];
          double t[3];
          for (int a = 0; a < 3; ++a) {
            const int64_t num = at[a] * d[a];
            cell[a] = std::min(num / n[a], d[a] - 1);
            t[a] = static_cast<double>(num - cell[a] * n[a]) / static_cast<double>(n[a]);
          }
          for (int a = 0; a < 3; ++a) pos[a] = 0;
          for (int corner = 0; corner < 8; ++corner) {
            const int ci = corner & 1, cj = (corner >> 1) & 1, ck = (corner >> 2) & 1;
            const double w = (ci ? t[0] : 1 - t[0]) * (cj ? t[1] : 1 - t[1]) * (ck ? t[2] : 1 - t[2]);
            if (w == 0) continue;
            const int64_t v = old_vertex(cell[0] + ci, cell[1] + cj, cell[2] + ck);
            for (int a = 0; a < 3; ++a) pos[a] += w * xyz[3 * v + a];
          }
          ids[static_cast<size_t>(I + (n[0] + 1) * (J + (n[1] + 1) * K))] = vertex_for(key(c, old, d, n, at), pos);
        }
    // Hexes in lattice order, corners as the block's: (u,v,w) of the reference hex at
    // lattice offset (u,v,w), which keeps the old blocks' orientation.
    for (int64_t K = 0; K < n[2]; ++K)
      for (int64_t J = 0; J < n[1]; ++J)
        for (int64_t I = 0; I < n[0]; ++I)
          for (int corner = 0; corner < 8; ++corner) {
            const auto& uvw = hex_ref::kCornerUvw[corner];
            hexes_.push_back(ids[static_cast<size_t>((I + uvw[0]) + (n[0] + 1) * ((J + uvw[1]) + (n[1] + 1) * (K + uvw[2])))]);
          }
    // Orientation: if the old block's lattice is left-handed (its first hex's corner 0 tripod
    // is negative in lattice order) the hexes just written are inverted: mirror them.
    if (lattice_left_handed(old)) {
      const size_t count = static_cast<size_t>(n[0] * n[1] * n[2]);
      for (size_t h = hexes_.size() / 8 - count; h < hexes_.size() / 8; ++h) {
        // Swapping the bottom and top faces mirrors a hex.
        for (int k = 0; k < 4; ++k) std::swap(hexes_[8 * h + k], hexes_[8 * h + 4 + k]);
      }
    }
  }

  // Whether the old block's lattice axes (i, j, k) form a left-handed frame in the local frame
  // of its hexes: then hexes written in lattice order would be mirrored. Read off the hex at
  // (0,0,0): which of its local corners sits at lattice offset (u,v,w).
  bool lattice_left_handed(const ComponentLattice& old) const {
    const int64_t h = old.hexes[0];
    int local_at[8];  // index u + 2v + 4w
    for (int o = 0; o < 8; ++o) {
      const int u = o & 1, v = (o >> 1) & 1, w = (o >> 2) & 1;
      const int64_t vertex = old.vertices[static_cast<size_t>(old.vertex_index(u, v, w))];
      local_at[o] = -1;
      for (int corner = 0; corner < 8; ++corner)
        if (mesh_.hex_vertex(HexId(h), corner).value() == vertex) local_at[o] = corner;
      if (local_at[o] < 0) throw Error(ErrorCode::Internal, "a lattice corner is not a corner of its hex");
    }
    int axis[3][3];
    const auto& origin = hex_ref::kCornerUvw[local_at[0]];
    for (int a = 0; a < 3; ++a) {
      const auto& p = hex_ref::kCornerUvw[local_at[1 << a]];
      for (int b = 0; b < 3; ++b) axis[a][b] = p[b] - origin[b];
    }
    const int det = axis[0][0] * (axis[1][1] * axis[2][2] - axis[1][2] * axis[2][1]) -
                    axis[0][1] * (axis[1][0] * axis[2][2] - axis[1][2] * axis[2][0]) +
                    axis[0][2] * (axis[1][0] * axis[2][1] - axis[1][1] * axis[2][0]);
    return det < 0;
  }

  // The canonical key of new lattice point `at` of component c (see the header).
  Key key(int64_t c, const ComponentLattice& old, const std::array<int64_t, 3>& d, const std::array<int64_t, 3>& n,
          const std::array<int64_t, 3>& at) const {
    const BaseComplex& bc = s_.base_complex;
    int side[3];  // -1 inside, 0 at the low side, 1 at the high side
    int on = 0;
    for (int a = 0; a < 3; ++a) {
      side[a] = at[a] == 0 ? 0 : (at[a] == n[a] ? 1 : -1);
      on += side[a] >= 0;
    }
    auto old_at = [&](std::array<int64_t, 3> p) { return old.vertices[static_cast<size_t>(old.vertex_index(p[0], p[1], p[2]))]; };
    if (on == 0) return {static_cast<int64_t>(BaseComplexEntity::Component), c, at[0] + (n[0] + 1) * at[1], at[2]};
    if (on == 3) {
      const int64_t v = old_at({side[0] * d[0], side[1] * d[1], side[2] * d[2]});
      return {static_cast<int64_t>(BaseComplexEntity::Node), v, 0, 0};
    }
    if (on == 2) {
      int a = 0;
      while (side[a] >= 0) ++a;
      const int b = (a + 1) % 3, cc = (a + 2) % 3;
      const int32_t be = bc.component_edges[static_cast<size_t>(c)][static_cast<size_t>(hex_ref::edge_along(a, side[b], side[cc]))];
      // Forward when the lattice's step 1 along the edge is the chain's second vertex.
      std::array<int64_t, 3> p0{}, p1{};
      p0[b] = p1[b] = side[b] * d[b];
      p0[cc] = p1[cc] = side[cc] * d[cc];
      p0[a] = 0;
      p1[a] = 1;
      const auto chain = bc.edge_vertices(BaseEdgeId(be));
      const bool forward = chain[0].value() == old_at(p0) && chain[1].value() == old_at(p1);
      return {static_cast<int64_t>(BaseComplexEntity::Edge), be, forward ? at[a] : n[a] - at[a], 0};
    }
    // On one side: the patch, in a frame read off its old vertex ids.
    int a = 0;
    while (side[a] < 0) ++a;
    const int b = (a + 1) % 3, cc = (a + 2) % 3;
    const int32_t patch = bc.component_sides[static_cast<size_t>(c)][static_cast<size_t>(2 * a + side[a])];
    // Face corners (in the side's (b, c) index space) and their old vertices.
    int64_t best_v = -1;
    int best_ub = 0, best_uc = 0;
    for (int ub = 0; ub < 2; ++ub)
      for (int uc = 0; uc < 2; ++uc) {
        std::array<int64_t, 3> p{};
        p[a] = side[a] * d[a];
        p[b] = ub * d[b];
        p[cc] = uc * d[cc];
        const int64_t v = old_at(p);
        if (best_v < 0 || v < best_v) best_v = v, best_ub = ub, best_uc = uc;
      }
    // Step 1 from the origin corner along b and along c.
    std::array<int64_t, 3> sb{}, sc{};
    sb[a] = sc[a] = side[a] * d[a];
    sb[b] = best_ub ? d[b] - 1 : 1;
    sb[cc] = best_uc * d[cc];
    sc[b] = best_ub * d[b];
    sc[cc] = best_uc ? d[cc] - 1 : 1;
    const bool b_first = old_at(sb) < old_at(sc);
    const int64_t pb = best_ub ? n[b] - at[b] : at[b];
    const int64_t pc = best_uc ? n[cc] - at[cc] : at[cc];
    return {static_cast<int64_t>(BaseComplexEntity::Patch), patch, b_first ? pb : pc, b_first ? pc : pb};
  }

  const HexMesh& mesh_;
  const Structure& s_;
  const std::vector<int64_t>& layers_;
  std::unordered_map<Key, int64_t, KeyHash> ids_;
  std::vector<double> coordinates_;
  std::vector<int64_t> hexes_;
  std::vector<BaseComplexEntity> entity_;
  std::vector<int64_t> entity_id_;
};

}  // namespace

ResampledMesh resample_base_complex(const HexMesh& mesh, const Structure& structure, const std::vector<int64_t>& layers) {
  if (layers.size() != structure.sheets.sheets.size())
    throw Error(ErrorCode::InvalidArgument, "one layer count per base-complex sheet is needed");
  for (int64_t l : layers)
    if (l < 1) throw Error(ErrorCode::InvalidArgument, "layer counts must be at least 1");
  return Resampler(mesh, structure, layers).run();
}

}  // namespace hxs
