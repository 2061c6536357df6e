// SPDX-License-Identifier: BSD-3-Clause
#include "align/collapse_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "align/transfinite_displacement.hpp"
#include "core/disjoint_sets.hpp"
#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "structure/component_lattice.hpp"

namespace hxs {
namespace {

class Collapser {
 public:
  Collapser(const HexMesh& mesh, const Structure& s, const ZigzagConfiguration& config)
      : mesh_(mesh), bc_(s.base_complex), sheet_(s.sheets.sheets.at(static_cast<size_t>(config.sheet))), config_(config),
        xyz_(mesh.coordinates()), nv_(static_cast<size_t>(mesh.num_vertices())), sets_(nv_) {}

  CollapsedMesh run() {
    if (config_.survivor.size() != sheet_.middle.size())
      throw Error(ErrorCode::InvalidArgument, "the configuration does not belong to sheet " + std::to_string(config_.sheet));
    survivor_of_edge_.assign(static_cast<size_t>(bc_.num_edges()), -1);
    for (size_t k = 0; k < sheet_.middle.size(); ++k) survivor_of_edge_[static_cast<size_t>(sheet_.middle[k])] = config_.survivor[k];
    strip_.assign(static_cast<size_t>(bc_.num_components()), 0);
    for (int32_t c : sheet_.components) strip_[static_cast<size_t>(c)] = 1;
    lattices_.resize(static_cast<size_t>(bc_.num_components()));
    have_lattice_.assign(lattices_.size(), 0);
    survives_.assign(nv_, 0);
    for (int64_t h = 0; h < mesh_.num_hexes(); ++h)
      if (!strip_[static_cast<size_t>(bc_.hex_component[static_cast<size_t>(h)])])
        for (int corner = 0; corner < 8; ++corner) survives_[static_cast<size_t>(mesh_.hex_vertex(HexId(h), corner).value())] = 1;

    for_each_column([&](const std::vector<int64_t>& column, double) { sets_.unite(column.front(), column.back()); });
    sum_.assign(nv_, {0, 0, 0});
    count_.assign(nv_, 0);
    merged_.assign(nv_, 0);
    for_each_column([&](const std::vector<int64_t>& column, double t) {
      const Displacement p = along(column, t);
      const size_t r = static_cast<size_t>(sets_.find(column.front()));
      for (int a = 0; a < 3; ++a) sum_[r][a] += p[a];
      ++count_[r];
      merged_[static_cast<size_t>(column.front())] = merged_[static_cast<size_t>(column.back())] = 1;
    });
    delta_.assign(nv_, {0, 0, 0});
    known_.assign(nv_, 0);
    for (size_t v = 0; v < nv_; ++v) {
      if (!merged_[v]) continue;
      const Displacement p = merged_position(v);
      for (int a = 0; a < 3; ++a) delta_[v][a] = p[a] - xyz_[3 * v + a];
      known_[v] = 1;
    }
    spread_displacement();
    return build();
  }

 private:
  const ComponentLattice& lattice(int32_t c) {
    if (!have_lattice_[static_cast<size_t>(c)]) {
      lattices_[static_cast<size_t>(c)] = component_lattice(mesh_, bc_, ComponentId(c));
      have_lattice_[static_cast<size_t>(c)] = 1;
    }
    return lattices_[static_cast<size_t>(c)];
  }

  // Calls f(column, T) for every lattice column across the sheet of every (component, axis) of
  // it: the column's vertices from the component's low side to its high side, and the fraction
  // T of its length where F'm crosses it.
  template <class F>
  void for_each_column(F&& f) {
    std::vector<int64_t> column;
    for (size_t k = 0; k < sheet_.components.size(); ++k) {
      const int32_t c = sheet_.components[k];
      const ComponentLattice& L = lattice(c);
      for (int a = 0; a < 3; ++a) {
        if (!(sheet_.component_axes[k] & (1u << a))) continue;
        const int b = (a + 1) % 3, cc = (a + 2) % 3;
        double t[2][2];
        for (int sb = 0; sb < 2; ++sb)
          for (int sc = 0; sc < 2; ++sc) {
            const int e = hex_ref::edge_along(a, sb, sc);
            const int32_t edge = bc_.component_edges[static_cast<size_t>(c)][static_cast<size_t>(e)];
            const int32_t low = bc_.component_corners[static_cast<size_t>(c)][static_cast<size_t>(hex_ref::kEdgeCorners[e][0])];
            const int32_t keep = survivor_of_edge_[static_cast<size_t>(edge)];
            if (keep < 0) throw Error(ErrorCode::Internal, "a middle edge of the sheet has no survivor");
            t[sb][sc] = keep == low ? 0.0 : 1.0;
          }
        const auto& d = L.dims;
        column.resize(static_cast<size_t>(d[a]) + 1);
        for (int64_t q = 0; q <= d[cc]; ++q)
          for (int64_t p = 0; p <= d[b]; ++p) {
            const double u = static_cast<double>(p) / d[b], w = static_cast<double>(q) / d[cc];
            const double T = (1 - u) * (1 - w) * t[0][0] + u * (1 - w) * t[1][0] + (1 - u) * w * t[0][1] + u * w * t[1][1];
            int64_t idx[3];
            idx[b] = p;
            idx[cc] = q;
            for (int64_t i = 0; i <= d[a]; ++i) {
              idx[a] = i;
              column[static_cast<size_t>(i)] = L.vertices[static_cast<size_t>(L.vertex_index(idx[0], idx[1], idx[2]))];
            }
            f(column, T);
          }
      }
    }
  }

  Displacement along(const std::vector<int64_t>& column, double t) const {
    const double x = t * static_cast<double>(column.size() - 1);
    const size_t i = std::min(static_cast<size_t>(std::floor(x)), column.size() - 2);
    const double f = x - static_cast<double>(i);
    Displacement p{};
    for (int a = 0; a < 3; ++a)
      p[a] = (1 - f) * xyz_[3 * column[i] + a] + f * xyz_[3 * column[i + 1] + a];
    return p;
  }

  Displacement merged_position(size_t v) {
    const size_t r = static_cast<size_t>(sets_.find(static_cast<int64_t>(v)));
    Displacement p{};
    for (int a = 0; a < 3; ++a) p[a] = sum_[r][a] / count_[r];
    return p;
  }

  void spread_displacement() {
    for (int64_t n = 0; n < bc_.num_nodes(); ++n) known_[static_cast<size_t>(bc_.node_vertex[n])] = 1;
    for (int64_t b = 0; b < bc_.num_edges(); ++b) {
      const auto chain = bc_.edge_vertices(BaseEdgeId(b));
      const size_t len = chain.size();
      const Displacement d0 = delta_[static_cast<size_t>(chain[0].value())], d1 = delta_[static_cast<size_t>(chain[len - 1].value())];
      for (size_t i = 1; i + 1 < len; ++i) {
        const size_t v = static_cast<size_t>(chain[i].value());
        if (known_[v]) continue;
        const double f = static_cast<double>(i) / static_cast<double>(len - 1);
        for (int a = 0; a < 3; ++a) delta_[v][a] = (1 - f) * d0[a] + f * d1[a];
        known_[v] = 1;
      }
    }
    std::vector<Displacement> values;
    for (int64_t c = 0; c < bc_.num_components(); ++c) {
      if (strip_[static_cast<size_t>(c)]) continue;
      const ComponentLattice& L = lattice(static_cast<int32_t>(c));
      const auto& d = L.dims;
      bool moved = false;
      for (int a = 0; a < 3 && !moved; ++a)
        for (int side = 0; side < 2 && !moved; ++side) moved = face_moved(L, a, side);
      if (!moved) {
        for (int64_t v : L.vertices) known_[static_cast<size_t>(v)] = 1;  // stays: zero displacement
        continue;
      }
      for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) fill_face(L, a, side, values);
      values.assign(L.vertices.size(), {0, 0, 0});
      for (size_t i = 0; i < values.size(); ++i) values[i] = delta_[static_cast<size_t>(L.vertices[i])];
      fill_block_interior(d[0], d[1], d[2], values);
      for (int64_t k = 1; k < d[2]; ++k)
        for (int64_t j = 1; j < d[1]; ++j)
          for (int64_t i = 1; i < d[0]; ++i) {
            const size_t at = static_cast<size_t>(L.vertex_index(i, j, k));
            const size_t v = static_cast<size_t>(L.vertices[at]);
            if (known_[v]) continue;
            delta_[v] = values[at];
            known_[v] = 1;
          }
    }
  }

  // Vertex (p, q) of the face of L on side `side` of axis a (p along a+1, q along a+2).
  static int64_t face_vertex(const ComponentLattice& L, int a, int side, int64_t p, int64_t q) {
    int64_t idx[3];
    idx[a] = side * L.dims[a];
    idx[(a + 1) % 3] = p;
    idx[(a + 2) % 3] = q;
    return L.vertices[static_cast<size_t>(L.vertex_index(idx[0], idx[1], idx[2]))];
  }

  // Whether any border vertex of the face (its edges and corners) moves.
  bool face_moved(const ComponentLattice& L, int a, int side) const {
    const int64_t n0 = L.dims[(a + 1) % 3], n1 = L.dims[(a + 2) % 3];
    for (int64_t q = 0; q <= n1; ++q)
      for (int64_t p = 0; p <= n0; ++p) {
        const auto& d = delta_[static_cast<size_t>(face_vertex(L, a, side, p, q))];
        if (d[0] != 0 || d[1] != 0 || d[2] != 0) return true;
      }
    return false;
  }

  void fill_face(const ComponentLattice& L, int a, int side, std::vector<Displacement>& values) {
    const int64_t n0 = L.dims[(a + 1) % 3], n1 = L.dims[(a + 2) % 3];
    values.assign(static_cast<size_t>((n0 + 1) * (n1 + 1)), {0, 0, 0});
    bool open = false;
    for (int64_t q = 0; q <= n1; ++q)
      for (int64_t p = 0; p <= n0; ++p) {
        const size_t v = static_cast<size_t>(face_vertex(L, a, side, p, q));
        values[static_cast<size_t>(p + (n0 + 1) * q)] = delta_[v];
        open = open || !known_[v];
      }
    if (!open) return;
    fill_patch_interior(n0, n1, values);
    for (int64_t q = 1; q < n1; ++q)
      for (int64_t p = 1; p < n0; ++p) {
        const size_t v = static_cast<size_t>(face_vertex(L, a, side, p, q));
        if (known_[v]) continue;
        delta_[v] = values[static_cast<size_t>(p + (n0 + 1) * q)];
        known_[v] = 1;
      }
  }

  CollapsedMesh build() {
    // Each merged vertex stands for the member of its class nearest to where it went (its
    // survivor, for nodes), whose surface role the caller can carry over.
    std::vector<int64_t> nearest(nv_, -1);
    std::vector<double> nearest_d2(nv_, 0.0);
    for (size_t v = 0; v < nv_; ++v) {
      if (!survives_[v] || !merged_[v]) continue;
      const size_t r = static_cast<size_t>(sets_.find(static_cast<int64_t>(v)));
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += delta_[v][a] * delta_[v][a];
      if (nearest[r] < 0 || d2 < nearest_d2[r]) nearest[r] = static_cast<int64_t>(v), nearest_d2[r] = d2;
    }
    std::vector<int64_t> new_id(nv_, -1);
    std::vector<double> coordinates;
    CollapsedMesh out;
    for (size_t v = 0; v < nv_; ++v) {
      if (!survives_[v]) continue;
      const size_t r = static_cast<size_t>(sets_.find(static_cast<int64_t>(v)));
      if (new_id[r] >= 0) continue;
      new_id[r] = static_cast<int64_t>(out.source_vertex.size());
      out.source_vertex.push_back(merged_[v] ? nearest[r] : static_cast<int64_t>(v));
      const Displacement p = merged_[v] ? merged_position(v)
                                        : Displacement{xyz_[3 * v] + delta_[v][0], xyz_[3 * v + 1] + delta_[v][1],
                                                       xyz_[3 * v + 2] + delta_[v][2]};
      coordinates.insert(coordinates.end(), p.begin(), p.end());
    }
    std::vector<int64_t> hexes;
    hexes.reserve(mesh_.hexes().size());
    for (int64_t h = 0; h < mesh_.num_hexes(); ++h) {
      if (strip_[static_cast<size_t>(bc_.hex_component[static_cast<size_t>(h)])]) continue;
      const size_t first = hexes.size();
      for (int corner = 0; corner < 8; ++corner)
        hexes.push_back(new_id[static_cast<size_t>(sets_.find(mesh_.hex_vertex(HexId(h), corner).value()))]);
      std::array<int64_t, 8> sorted;
      std::copy(hexes.begin() + static_cast<std::ptrdiff_t>(first), hexes.end(), sorted.begin());
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        throw Error(ErrorCode::InvalidMesh, "removing sheet " + std::to_string(config_.sheet) + " would make hex " +
                                                std::to_string(h) + " repeat a vertex");
    }
    out.new_vertex.assign(nv_, -1);
    for (size_t v = 0; v < nv_; ++v)
      if (survives_[v]) out.new_vertex[v] = new_id[static_cast<size_t>(sets_.find(static_cast<int64_t>(v)))];
    out.mesh = HexMesh(std::move(coordinates), std::move(hexes));
    return out;
  }

  const HexMesh& mesh_;
  const BaseComplex& bc_;
  const BaseComplexSubset& sheet_;
  const ZigzagConfiguration& config_;
  const std::vector<double>& xyz_;
  const size_t nv_;
  DisjointSets64 sets_;
  std::vector<int32_t> survivor_of_edge_;
  std::vector<uint8_t> strip_, have_lattice_, survives_, merged_, known_;
  std::vector<ComponentLattice> lattices_;
  std::vector<Displacement> sum_, delta_;
  std::vector<int64_t> count_;
};

}  // namespace

CollapsedMesh collapse_sheet(const HexMesh& mesh, const Structure& structure, const ZigzagConfiguration& configuration) {
  if (configuration.sheet < 0 || static_cast<size_t>(configuration.sheet) >= structure.sheets.sheets.size())
    throw Error(ErrorCode::OutOfRange, "sheet " + std::to_string(configuration.sheet) + " of " +
                                           std::to_string(structure.sheets.sheets.size()));
  return Collapser(mesh, structure, configuration).run();
}

}  // namespace hxs
