// SPDX-License-Identifier: BSD-3-Clause
#include "structure/block_interfaces.hpp"

#include <cstdlib>
#include <unordered_map>

namespace hxs {
namespace {

int64_t vertex_at(const ComponentLattice& l, const std::array<int64_t, 3>& x) {
  for (int d = 0; d < 3; ++d)
    if (x[static_cast<size_t>(d)] < 0 || x[static_cast<size_t>(d)] > l.dims[static_cast<size_t>(d)]) return -1;
  return l.vertices[static_cast<size_t>(l.vertex_index(x[0], x[1], x[2]))];
}

// The face of a lattice at side s: its origin and the two in-face axes.
struct Face {
  int normal;
  int u, v;
  std::array<int64_t, 3> origin;
};

Face face_of(const ComponentLattice& l, int side) {
  Face f;
  f.normal = side / 2;
  f.u = (f.normal + 1) % 3;
  f.v = (f.normal + 2) % 3;
  if (f.u > f.v) std::swap(f.u, f.v);
  f.origin = {0, 0, 0};
  f.origin[static_cast<size_t>(f.normal)] = (side % 2) ? l.dims[static_cast<size_t>(f.normal)] : 0;
  return f;
}

}  // namespace

std::vector<ComponentLattice> component_lattices(const HexMesh& mesh, const BaseComplex& bc) {
  std::vector<ComponentLattice> out(static_cast<size_t>(bc.num_components()));
  for (int64_t c = 0; c < bc.num_components(); ++c)
    if (!bc.is_degenerate(ComponentId(c))) out[static_cast<size_t>(c)] = component_lattice(mesh, bc, ComponentId(c));
  return out;
}

std::array<int64_t, 3> map_to_b(const BlockInterface& f, const std::array<int64_t, 3>& x) {
  std::array<int64_t, 3> out = f.begin[1];
  for (int d = 0; d < 3; ++d) {
    const int t = f.transform[static_cast<size_t>(d)];
    out[static_cast<size_t>(std::abs(t) - 1)] += (t > 0 ? 1 : -1) * (x[static_cast<size_t>(d)] - f.begin[0][static_cast<size_t>(d)]);
  }
  return out;
}

std::vector<BlockInterface> block_interfaces(const BaseComplex& bc, const std::vector<ComponentLattice>& lattices) {
  std::vector<BlockInterface> out;
  const int64_t num_patches = static_cast<int64_t>(bc.patch_components.size() / 2);
  for (int64_t p = 0; p < num_patches; ++p) {
    const int64_t a = bc.patch_components[static_cast<size_t>(2 * p)];
    const int64_t b = bc.patch_components[static_cast<size_t>(2 * p + 1)];
    if (a < 0 || b < 0 || bc.is_degenerate(ComponentId(a)) || bc.is_degenerate(ComponentId(b))) continue;
    int sa = -1, sb = -1;
    const auto& sides_a = bc.component_sides[static_cast<size_t>(a)];
    const auto& sides_b = bc.component_sides[static_cast<size_t>(b)];
    for (int s = 0; s < 6 && sa < 0; ++s)
      if (sides_a[static_cast<size_t>(s)] == p) sa = s;
    // One block meeting itself: b's side is the other side holding the patch.
    for (int s = 0; s < 6 && sb < 0; ++s)
      if (sides_b[static_cast<size_t>(s)] == p && (a != b || s != sa)) sb = s;
    if (sa < 0 || sb < 0) continue;
    const ComponentLattice& la = lattices[static_cast<size_t>(a)];
    const ComponentLattice& lb = lattices[static_cast<size_t>(b)];
    const Face fa = face_of(la, sa), fb = face_of(lb, sb);
    // Positions of b's face vertices; a vertex twice on the face makes the match ambiguous.
    std::unordered_map<int64_t, std::array<int64_t, 3>> on_b;
    bool ambiguous = false;
    for (int64_t j = 0; j <= lb.dims[static_cast<size_t>(fb.v)]; ++j)
      for (int64_t i = 0; i <= lb.dims[static_cast<size_t>(fb.u)]; ++i) {
        std::array<int64_t, 3> x = fb.origin;
        x[static_cast<size_t>(fb.u)] = i;
        x[static_cast<size_t>(fb.v)] = j;
        ambiguous = ambiguous || !on_b.emplace(vertex_at(lb, x), x).second;
      }
    if (ambiguous) continue;
    auto b_of = [&](const std::array<int64_t, 3>& xa, std::array<int64_t, 3>& xb) {
      const auto it = on_b.find(vertex_at(la, xa));
      if (it == on_b.end()) return false;
      xb = it->second;
      return true;
    };
    std::array<int64_t, 3> o = fa.origin, ou = fa.origin, ov = fa.origin, pb0, pbu, pbv;
    ou[static_cast<size_t>(fa.u)] += 1;
    ov[static_cast<size_t>(fa.v)] += 1;
    if (!b_of(o, pb0) || !b_of(ou, pbu) || !b_of(ov, pbv)) continue;
    BlockInterface f;
    f.patch = p;
    f.component = {a, b};
    f.side = {sa, sb};
    bool unit = true;
    auto axis_of = [&](const std::array<int64_t, 3>& d) {
      int found = 0, n = 0;
      for (int k = 0; k < 3; ++k)
        if (d[static_cast<size_t>(k)] != 0) {
          ++n;
          found = (d[static_cast<size_t>(k)] > 0 ? 1 : -1) * (k + 1);
          unit = unit && std::abs(d[static_cast<size_t>(k)]) == 1;
        }
      unit = unit && n == 1;
      return found;
    };
    f.transform[static_cast<size_t>(fa.u)] = axis_of({pbu[0] - pb0[0], pbu[1] - pb0[1], pbu[2] - pb0[2]});
    f.transform[static_cast<size_t>(fa.v)] = axis_of({pbv[0] - pb0[0], pbv[1] - pb0[1], pbv[2] - pb0[2]});
    if (!unit) continue;
    // Into a along its normal is out of b along b's normal.
    const int into_a = (sa % 2) ? -1 : 1, into_b = (sb % 2) ? -1 : 1;
    f.transform[static_cast<size_t>(fa.normal)] = into_a * -into_b * (fb.normal + 1);
    f.begin[0] = o;
    f.end[0] = o;
    f.end[0][static_cast<size_t>(fa.u)] = la.dims[static_cast<size_t>(fa.u)];
    f.end[0][static_cast<size_t>(fa.v)] = la.dims[static_cast<size_t>(fa.v)];
    f.begin[1] = pb0;
    f.end[1] = map_to_b(f, f.end[0]);
    // Every face vertex of a must land on the same mesh vertex of b.
    bool match = true;
    for (int64_t j = 0; j <= la.dims[static_cast<size_t>(fa.v)] && match; ++j)
      for (int64_t i = 0; i <= la.dims[static_cast<size_t>(fa.u)] && match; ++i) {
        std::array<int64_t, 3> x = o;
        x[static_cast<size_t>(fa.u)] = i;
        x[static_cast<size_t>(fa.v)] = j;
        match = vertex_at(lb, map_to_b(f, x)) == vertex_at(la, x);
      }
    if (match) out.push_back(f);
  }
  return out;
}

}  // namespace hxs
