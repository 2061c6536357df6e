// SPDX-License-Identifier: BSD-3-Clause
#include "simplify/removal_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>

#include "core/disjoint_sets.hpp"
#include "core/error.hpp"
#include "core/hex_reference.hpp"
#include "core/hex_topology.hpp"
#include "simplify/chord_diagonals.hpp"

namespace hxs {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Vec = std::array<double, 3>;
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

// Interior angle of hex h at its local edge `e`: between the two faces holding the edge.
double dihedral_angle(const HexMesh& mesh, HexId h, int e) {
  const int a = hex_ref::kEdgeCorners[static_cast<size_t>(e)][0], b = hex_ref::kEdgeCorners[static_cast<size_t>(e)][1];
  const Vec pa = mesh.point(mesh.hex_vertex(h, a)), pb = mesh.point(mesh.hex_vertex(h, b));
  Vec t = sub(pb, pa);
  const double tl = std::sqrt(dot(t, t));
  if (tl == 0) return kPi / 2;
  for (double& x : t) x /= tl;
  Vec side[2];
  int n = 0;
  for (int c : hex_ref::kCornerNeighbors[static_cast<size_t>(a)]) {
    if (c == b) continue;
    Vec d = sub(mesh.point(mesh.hex_vertex(h, c)), pa);
    const double along = dot(d, t);
    for (int k = 0; k < 3; ++k) d[k] -= along * t[k];
    side[n++] = d;
  }
  const double l0 = std::sqrt(dot(side[0], side[0])), l1 = std::sqrt(dot(side[1], side[1]));
  if (l0 == 0 || l1 == 0) return kPi / 2;
  return std::acos(std::clamp(dot(side[0], side[1]) / (l0 * l1), -1.0, 1.0));
}

double quad_area(const HexMesh& mesh, const std::array<VertexId, 4>& q) {
  const Vec p0 = mesh.point(q[0]), p1 = mesh.point(q[1]), p2 = mesh.point(q[2]), p3 = mesh.point(q[3]);
  const Vec n = cross(sub(p2, p0), sub(p3, p1));
  return 0.5 * std::sqrt(dot(n, n));
}

// Eq. 6.1 with the exponents clamped so that huge sheets rank last instead of overflowing.
double combine(double alpha, double beta, double wg, double wv) {
  return alpha * std::exp(std::min(wg, 600.0)) + beta * std::exp(std::min(wv, 600.0));
}

// Groups of base-complex edges merged by one removal, and the valence term over them.
class ValenceTerm {
 public:
  ValenceTerm(const BaseComplex& bc, const RankingGeometry& g, const std::vector<int32_t>& removed, double eta)
      : bc_(bc), g_(g), removed_(removed.begin(), removed.end()), eta_(eta) {}
  void merge(int32_t a, int32_t b) { index(a), index(b), pairs_.push_back({a, b}); }
  void keep(int32_t a) { index(a); }

  double value() {
    DisjointSets sets(edges_.size());
    for (const auto& p : pairs_) sets.unite(slot_.at(p[0]), slot_.at(p[1]));
    std::unordered_map<int32_t, std::vector<int32_t>> groups;
    for (size_t k = 0; k < edges_.size(); ++k) groups[sets.find(static_cast<int32_t>(k))].push_back(edges_[k]);
    double total = 0;
    for (int32_t root = 0; root < static_cast<int32_t>(edges_.size()); ++root) {  // in slot order: deterministic
      const auto it = groups.find(root);
      if (it == groups.end()) continue;
      total += group_penalty(it->second);
    }
    return total;
  }

 private:
  void index(int32_t e) {
    if (slot_.emplace(e, static_cast<int32_t>(edges_.size())).second) edges_.push_back(e);
  }
  double group_penalty(const std::vector<int32_t>& group) const {
    std::vector<int32_t> kept;
    bool boundary = false;
    for (int32_t e : group) {
      boundary = boundary || bc_.edge_boundary[static_cast<size_t>(e)];
      for (ComponentId c : bc_.edge_component_list(BaseEdgeId(e)))
        if (!std::binary_search(removed_.begin(), removed_.end(), c.value())) kept.push_back(c.value());
    }
    std::sort(kept.begin(), kept.end());
    const double merged = static_cast<double>(std::unique(kept.begin(), kept.end()) - kept.begin());
    if (merged == 0) return 0;  // the edge disappears with the removal
    double penalty = 0;
    for (int32_t e : group) {
      const double old = static_cast<double>(bc_.edge_component_list(BaseEdgeId(e)).size());
      if (!boundary) {
        penalty += std::max(0.0, std::abs(merged - 4) - std::abs(old - 4));
      } else if (bc_.edge_boundary[static_cast<size_t>(e)]) {
        const double ideal = 2 * g_.edge_angle[static_cast<size_t>(e)] / kPi;
        penalty += std::max(0.0, std::abs(1 - ideal / merged) - std::abs(1 - ideal / old));
      }
    }
    return boundary ? std::pow(penalty, eta_) : penalty;
  }

  const BaseComplex& bc_;
  const RankingGeometry& g_;
  std::vector<int32_t> removed_;  // ascending
  double eta_;
  std::unordered_map<int32_t, int32_t> slot_;
  std::vector<int32_t> edges_;
  std::vector<std::array<int32_t, 2>> pairs_;
};

}  // namespace

RankingGeometry ranking_geometry(const HexMesh& mesh, const Structure& s) {
  const BaseComplex& bc = s.base_complex;
  const HexTopology& t = mesh.topology();
  Vec lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (int64_t v = 0; v < mesh.num_vertices(); ++v) {
    const Vec p = mesh.point(VertexId(v));
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  const Vec span = sub(hi, lo);
  double diagonal = std::sqrt(dot(span, span));
  if (!(diagonal > 0)) diagonal = 1;
  RankingGeometry g;
  g.edge_length.assign(static_cast<size_t>(bc.num_edges()), 0);
  g.edge_angle.assign(static_cast<size_t>(bc.num_edges()), 2 * kPi);
  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    const auto chain = bc.edge_vertices(BaseEdgeId(b));
    double length = 0;
    for (size_t k = 1; k < chain.size(); ++k) {
      const Vec d = sub(mesh.point(chain[k]), mesh.point(chain[k - 1]));
      length += std::sqrt(dot(d, d));
    }
    g.edge_length[static_cast<size_t>(b)] = length / diagonal;
    if (!bc.edge_boundary[static_cast<size_t>(b)]) continue;
    const auto edges = bc.edge_mesh_edges(BaseEdgeId(b));
    const EdgeId middle = edges[edges.size() / 2];
    double angle = 0;
    for (int64_t i = 0; i < t.edge_valence(middle); ++i) {
      const HexId h = t.edge_fan_hex(middle, i);
      angle += dihedral_angle(mesh, h, t.local_edge_of(h, middle));
    }
    g.edge_angle[static_cast<size_t>(b)] = angle;
  }
  g.patch_area.assign(static_cast<size_t>(bc.num_patches()), 0);
  for (int64_t p = 0; p < bc.num_patches(); ++p) {
    double area = 0;
    for (QuadId q : bc.patch_quad_list(PatchId(p))) area += quad_area(mesh, t.quad_vertices(q));
    g.patch_area[static_cast<size_t>(p)] = area / (diagonal * diagonal);
  }
  return g;
}

double rank_sheet(const Structure& s, const RankingGeometry& g, int32_t id, const RankingWeights& w) {
  const BaseComplex& bc = s.base_complex;
  if (id < 0 || static_cast<size_t>(id) >= s.sheets.sheets.size()) throw Error(ErrorCode::OutOfRange, "no sheet " + std::to_string(id));
  const BaseComplexSubset& sheet = s.sheets.sheets[static_cast<size_t>(id)];
  if (sheet.touches_degenerate) return std::numeric_limits<double>::infinity();
  double wg = 0;
  ValenceTerm valence(bc, g, sheet.components, w.eta);
  for (size_t k = 0; k < sheet.components.size(); ++k) {
    const int a = member_axis(sheet, k);
    if (a < 0) continue;  // tangled members are removed by chords first
    const int32_t c = sheet.components[k];
    const int b = (a + 1) % 3, cc = (a + 2) % 3;
    double longest = 0, largest = 0;
    for (int sb = 0; sb < 2; ++sb)
      for (int sc = 0; sc < 2; ++sc) longest = std::max(longest, g.edge_length[static_cast<size_t>(block_edge(bc, c, a, sb, sc))]);
    for (int end = 0; end < 2; ++end)
      largest = std::max({largest, g.patch_area[static_cast<size_t>(block_side(bc, c, b, end))],
                          g.patch_area[static_cast<size_t>(block_side(bc, c, cc, end))]});
    wg += std::pow(longest, w.gamma) * largest;
    // Across the sheet, each side edge meets its partner on the other side.
    for (int side = 0; side < 2; ++side) {
      valence.merge(block_edge(bc, c, b, side, 0), block_edge(bc, c, b, side, 1));  // along b: (side of cc, side of a)
      valence.merge(block_edge(bc, c, cc, 0, side), block_edge(bc, c, cc, 1, side));  // along cc: (side of a, side of b)
    }
  }
  return combine(w.sheet_alpha, w.sheet_beta, wg, valence.value());
}

double rank_chord(const Structure& s, const RankingGeometry& g, int32_t id, int diagonal, const RankingWeights& w) {
  const BaseComplex& bc = s.base_complex;
  if (id < 0 || static_cast<size_t>(id) >= s.chords.chords.size()) throw Error(ErrorCode::OutOfRange, "no chord " + std::to_string(id));
  const BaseComplexSubset& chord = s.chords.chords[static_cast<size_t>(id)];
  std::string reason;
  const std::vector<int> choice = chord_diagonals(bc, chord, diagonal, &reason);
  if (!reason.empty()) return std::numeric_limits<double>::infinity();
  double wg = 0;
  ValenceTerm valence(bc, g, chord.components, w.eta);
  for (size_t k = 0; k < chord.components.size(); ++k) {
    const int a = member_axis(chord, k);
    const int32_t c = chord.components[k];
    const int b = (a + 1) % 3, cc = (a + 2) % 3;
    double longest = 0, largest = 0;
    for (int end = 0; end < 2; ++end) {
      // The middle patch's diagonal at this end, from two of its adjacent edges.
      const double l0 = g.edge_length[static_cast<size_t>(block_edge(bc, c, b, 0, end))];
      const double l1 = g.edge_length[static_cast<size_t>(block_edge(bc, c, cc, end, 0))];
      const double l2 = g.edge_length[static_cast<size_t>(block_edge(bc, c, b, 1, end))];
      const double l3 = g.edge_length[static_cast<size_t>(block_edge(bc, c, cc, end, 1))];
      longest = std::max({longest, std::hypot(l0, l1), std::hypot(l2, l3)});
      largest = std::max({largest, g.patch_area[static_cast<size_t>(block_side(bc, c, b, end))],
                          g.patch_area[static_cast<size_t>(block_side(bc, c, cc, end))]});
    }
    wg += std::pow(longest, w.gamma) * largest;
    const bool main = choice[k] == 0;  // merged corners (1,0),(0,1); kept (0,0),(1,1)
    // Long edges (along a) at cross-section corner (x, y): edge_along(a, x, y).
    if (main) {
      valence.merge(block_edge(bc, c, a, 1, 0), block_edge(bc, c, a, 0, 1));
      valence.keep(block_edge(bc, c, a, 0, 0));
      valence.keep(block_edge(bc, c, a, 1, 1));
    } else {
      valence.merge(block_edge(bc, c, a, 0, 0), block_edge(bc, c, a, 1, 1));
      valence.keep(block_edge(bc, c, a, 1, 0));
      valence.keep(block_edge(bc, c, a, 0, 1));
    }
    // Cross-section edges at each end: along b at side y is edge_along(b, y, end); along cc at
    // side x is edge_along(cc, end, x). The two sides at each kept corner zip together.
    for (int end = 0; end < 2; ++end) {
      if (main) {
        valence.merge(block_edge(bc, c, b, 0, end), block_edge(bc, c, cc, end, 0));
        valence.merge(block_edge(bc, c, b, 1, end), block_edge(bc, c, cc, end, 1));
      } else {
        valence.merge(block_edge(bc, c, b, 0, end), block_edge(bc, c, cc, end, 1));
        valence.merge(block_edge(bc, c, b, 1, end), block_edge(bc, c, cc, end, 0));
      }
    }
  }
  return combine(w.chord_alpha, w.chord_beta, wg, valence.value());
}

}  // namespace hxs
