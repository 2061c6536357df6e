// SPDX-License-Identifier: BSD-3-Clause
#include "simplify/chord_diagonals.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <unordered_map>

#include "core/error.hpp"
#include "core/hex_reference.hpp"

namespace hxs {

int chord_corner(int axis, int end, int x, int y) {
  std::array<int, 3> uvw{};
  uvw[static_cast<size_t>(axis)] = end;
  uvw[static_cast<size_t>((axis + 1) % 3)] = x;
  uvw[static_cast<size_t>((axis + 2) % 3)] = y;
  for (int c = 0; c < hex_ref::kCorners; ++c)
    if (hex_ref::kCornerUvw[static_cast<size_t>(c)] == uvw) return c;
  return -1;
}

int32_t block_edge(const BaseComplex& bc, int32_t c, int axis, int sb, int sc) {
  const int e = hex_ref::edge_along(axis, sb, sc);
  if (e < 0 || e >= hex_ref::kEdges) throw Error(ErrorCode::Internal, "no block edge along that axis");
  return bc.component_edges[static_cast<size_t>(c)][static_cast<size_t>(e)];
}

int32_t block_side(const BaseComplex& bc, int32_t c, int axis, int end) {
  return bc.component_sides[static_cast<size_t>(c)][static_cast<size_t>(2 * axis + end)];
}

int member_axis(const BaseComplexSubset& s, size_t member) {
  switch (s.component_axes[member]) {
    case 1: return 0;
    case 2: return 1;
    case 4: return 2;
    default: return -1;
  }
}

namespace {

// The two nodes a diagonal merges at one end of a member, smaller first.
std::array<int32_t, 2> merged_nodes(const BaseComplex& bc, int32_t component, int axis, int end, int diagonal) {
  const auto& corners = bc.component_corners[static_cast<size_t>(component)];
  std::array<int32_t, 2> pair = diagonal == 0
      ? std::array<int32_t, 2>{corners[static_cast<size_t>(chord_corner(axis, end, 1, 0))], corners[static_cast<size_t>(chord_corner(axis, end, 0, 1))]}
      : std::array<int32_t, 2>{corners[static_cast<size_t>(chord_corner(axis, end, 0, 0))], corners[static_cast<size_t>(chord_corner(axis, end, 1, 1))]};
  if (pair[0] > pair[1]) std::swap(pair[0], pair[1]);
  return pair;
}

}  // namespace

std::vector<int> chord_diagonals(const BaseComplex& bc, const BaseComplexSubset& chord, int diagonal, std::string* reason) {
  const size_t nc = chord.components.size();
  if (!chord.tangled_components.empty()) return *reason = "the chord is tangled", std::vector<int>{};
  if (chord.touches_degenerate) return *reason = "the chord touches a degenerate component", std::vector<int>{};
  std::unordered_map<int32_t, size_t> slot;
  for (size_t k = 0; k < nc; ++k) {
    if (member_axis(chord, k) < 0) return *reason = "the chord crosses a component twice", std::vector<int>{};
    slot[chord.components[k]] = k;
  }
  std::vector<int> choice(nc, -1);
  if (nc == 0) return choice;
  choice[0] = diagonal;
  std::deque<size_t> queue{0};
  while (!queue.empty()) {
    const size_t k = queue.front();
    queue.pop_front();
    const int32_t c = chord.components[k];
    const int a = member_axis(chord, k);
    for (int end = 0; end < 2; ++end) {
      const int32_t patch = bc.component_sides[static_cast<size_t>(c)][static_cast<size_t>(2 * a + end)];
      const auto comps = bc.components(PatchId(patch));
      const int32_t other = comps[0].value() == c ? comps[1].value() : comps[0].value();
      if (other < 0) continue;
      const auto it = slot.find(other);
      if (it == slot.end()) return *reason = "a middle patch leads out of the chord", std::vector<int>{};
      const size_t j = it->second;
      const int aj = member_axis(chord, j);
      const auto want = merged_nodes(bc, c, a, end, choice[k]);
      int found = -1;
      for (int end2 = 0; end2 < 2 && found < 0; ++end2) {
        if (bc.component_sides[static_cast<size_t>(other)][static_cast<size_t>(2 * aj + end2)] != patch) continue;
        for (int d = 0; d < 2 && found < 0; ++d)
          if (merged_nodes(bc, other, aj, end2, d) == want) found = d;
      }
      if (found < 0) return *reason = "the chord's diagonal cannot be followed into component " + std::to_string(other), std::vector<int>{};
      if (choice[j] >= 0 && choice[j] != found) return *reason = "the chord's diagonal does not close up (a twisted chord)", std::vector<int>{};
      if (choice[j] < 0) {
        choice[j] = found;
        queue.push_back(j);
      }
    }
  }
  return choice;
}

}  // namespace hxs
