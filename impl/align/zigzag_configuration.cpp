// SPDX-License-Identifier: BSD-3-Clause
#include "align/zigzag_configuration.hpp"

#include <array>
#include <random>

#include "align/misalignment_candidates.hpp"
#include "core/hex_reference.hpp"

namespace hxs {
namespace {

// The 4 middle edges of one component along the sheet's axis, in cyclic order around it, and
// for each whether its edge_nodes front lies on the component's high side (then bit 0, "keep
// the front", means t = 1: the face moves to the high side there).
struct Cycle {
  std::array<int32_t, 4> edge{};  // index into sheet.middle
  std::array<uint8_t, 4> flip{};
};

// The alternating pattern: diagonal corners equal, adjacent ones different.
bool alternating(const std::array<int, 4>& t) { return t[0] == t[2] && t[1] == t[3] && t[0] != t[1]; }

class Solver {
 public:
  Solver(const Structure& s, int32_t sheet) : s_(s), sheet_(s.sheets.sheets[static_cast<size_t>(sheet)]) {}

  std::optional<ZigzagConfiguration> run(int32_t sheet_id, uint64_t seed) {
    const BaseComplex& bc = s_.base_complex;
    const size_t m = sheet_.middle.size();
    std::vector<int32_t> index(static_cast<size_t>(bc.num_edges()), -1);
    for (size_t k = 0; k < m; ++k) index[static_cast<size_t>(sheet_.middle[k])] = static_cast<int32_t>(k);
    static constexpr int kCorner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    edge_cycles_.assign(m, {});
    for (size_t k = 0; k < sheet_.components.size(); ++k) {
      const int32_t c = sheet_.components[k];
      for (int axis = 0; axis < 3; ++axis) {
        if (!(sheet_.component_axes[k] & (1u << axis))) continue;
        Cycle cycle;
        bool inside = true;
        for (int q = 0; q < 4; ++q) {
          const int e = hex_ref::edge_along(axis, kCorner[q][0], kCorner[q][1]);
          const int32_t b = bc.component_edges[static_cast<size_t>(c)][static_cast<size_t>(e)];
          const int32_t low = bc.component_corners[static_cast<size_t>(c)][static_cast<size_t>(hex_ref::kEdgeCorners[e][0])];
          if (index[static_cast<size_t>(b)] < 0) inside = false;
          cycle.edge[q] = index[static_cast<size_t>(b)];
          cycle.flip[q] = bc.edge_nodes[2 * static_cast<size_t>(b)] != low;
        }
        if (!inside) continue;  // cannot happen for a sheet's own axis; stay safe
        for (int q = 0; q < 4; ++q) edge_cycles_[static_cast<size_t>(cycle.edge[q])].push_back(static_cast<int32_t>(cycles_.size()));
        cycles_.push_back(cycle);
      }
    }
    bits_.assign(m, -1);
    if (!pin_singular() || !propagate_all()) return std::nullopt;
    std::mt19937_64 rng(seed);
    for (size_t step = 0; step < m; ++step) {
      const int32_t k = next_undecided();
      if (k < 0) break;
      int votes[2] = {0, 0};
      for (int32_t ci : edge_cycles_[static_cast<size_t>(k)]) {
        const Cycle& cy = cycles_[static_cast<size_t>(ci)];
        int my_flip = 0;
        for (int q = 0; q < 4; ++q)
          if (cy.edge[q] == k) my_flip = cy.flip[q];
        for (int q = 0; q < 4; ++q) {
          const int32_t o = cy.edge[q];
          if (o == k || bits_[static_cast<size_t>(o)] < 0) continue;
          ++votes[(bits_[static_cast<size_t>(o)] ^ cy.flip[q]) ^ my_flip];  // same side as o
        }
      }
      const int first = votes[0] != votes[1] ? (votes[1] > votes[0]) : static_cast<int>(rng() & 1u);
      const std::vector<int8_t> saved = bits_;
      bits_[static_cast<size_t>(k)] = static_cast<int8_t>(first);
      if (propagate_from(k)) continue;
      bits_ = saved;
      bits_[static_cast<size_t>(k)] = static_cast<int8_t>(1 - first);
      if (!propagate_from(k)) return std::nullopt;
    }
    ZigzagConfiguration out;
    out.sheet = sheet_id;
    out.survivor.resize(m);
    for (size_t k = 0; k < m; ++k)
      out.survivor[k] = bc.edge_nodes[2 * static_cast<size_t>(sheet_.middle[k]) + static_cast<size_t>(bits_[k])];
    return out;
  }

 private:
  bool pin_singular() {
    const BaseComplex& bc = s_.base_complex;
    const auto on_graph = nodes_on_singularity_graph(s_);
    for (size_t k = 0; k < sheet_.middle.size(); ++k) {
      const size_t b = static_cast<size_t>(sheet_.middle[k]);
      const int32_t n0 = bc.edge_nodes[2 * b], n1 = bc.edge_nodes[2 * b + 1];
      // A piece of a singular edge may shrink onto either end unless one is a singular node;
      // a regular edge must shrink onto its end on the singularity graph.
      const bool singular = bc.edge_singular[b] >= 0;
      const bool a = singular ? bc.node_singular[static_cast<size_t>(n0)] >= 0 : on_graph[static_cast<size_t>(n0)] != 0;
      const bool z = singular ? bc.node_singular[static_cast<size_t>(n1)] >= 0 : on_graph[static_cast<size_t>(n1)] != 0;
      if (a && z && n0 != n1) return false;
      if (a) bits_[k] = 0;
      else if (z) bits_[k] = 1;
    }
    return true;
  }

  // The t values of a cycle (-1 undecided).
  std::array<int, 4> values(const Cycle& cy) const {
    std::array<int, 4> t{};
    for (int q = 0; q < 4; ++q) {
      const int8_t b = bits_[static_cast<size_t>(cy.edge[q])];
      t[q] = b < 0 ? -1 : (b ^ cy.flip[q]);
    }
    return t;
  }

  // Forces what a cycle implies; false on a contradiction. `changed` gets newly decided edges.
  bool settle(const Cycle& cy, std::vector<int32_t>& changed) {
    std::array<int, 4> t = values(cy);
    int open = -1, unknown = 0;
    for (int q = 0; q < 4; ++q)
      if (t[q] < 0) ++unknown, open = q;
    if (unknown == 0) return !alternating(t);
    if (unknown > 1) return true;
    t[open] = 0;
    const bool bad0 = alternating(t);
    t[open] = 1;
    const bool bad1 = alternating(t);
    if (bad0 == bad1) return true;  // both allowed (both forbidden cannot happen)
    const int tv = bad0 ? 1 : 0;
    bits_[static_cast<size_t>(cy.edge[open])] = static_cast<int8_t>(tv ^ cy.flip[open]);
    changed.push_back(cy.edge[open]);
    return true;
  }

  bool propagate(std::vector<int32_t> queue) {
    // Every decision settles the cycles of the decided edge; bounded by #edges decisions.
    for (size_t head = 0; head < queue.size(); ++head)
      for (int32_t ci : edge_cycles_[static_cast<size_t>(queue[head])])
        if (!settle(cycles_[static_cast<size_t>(ci)], queue)) return false;
    return true;
  }
  bool propagate_from(int32_t k) { return propagate({k}); }
  bool propagate_all() {
    std::vector<int32_t> queue;
    for (size_t k = 0; k < bits_.size(); ++k)
      if (bits_[k] >= 0) queue.push_back(static_cast<int32_t>(k));
    return propagate(std::move(queue));
  }

  // The first undecided edge with a decided neighbour, else the first undecided one, else -1.
  int32_t next_undecided() const {
    int32_t any = -1;
    for (size_t k = 0; k < bits_.size(); ++k) {
      if (bits_[k] >= 0) continue;
      if (any < 0) any = static_cast<int32_t>(k);
      for (int32_t ci : edge_cycles_[k])
        for (int32_t o : cycles_[static_cast<size_t>(ci)].edge)
          if (bits_[static_cast<size_t>(o)] >= 0) return static_cast<int32_t>(k);
    }
    return any;
  }

  const Structure& s_;
  const BaseComplexSubset& sheet_;
  std::vector<Cycle> cycles_;
  std::vector<std::vector<int32_t>> edge_cycles_;
  std::vector<int8_t> bits_;
};

}  // namespace

std::optional<ZigzagConfiguration> choose_zigzag_configuration(const Structure& structure, int32_t sheet, uint64_t seed) {
  return Solver(structure, sheet).run(sheet, seed);
}

}  // namespace hxs
