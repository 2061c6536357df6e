// SPDX-License-Identifier: BSD-3-Clause
#include "simplify/collapse_removal.hpp"

#include <array>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/disjoint_sets.hpp"
#include "core/error.hpp"
#include "simplify/chord_diagonals.hpp"
#include "structure/component_lattice.hpp"

namespace hxs {

size_t MeshState::memory_bytes() const {
  return mesh.coordinates().size() * sizeof(double) + mesh.hexes().size() * sizeof(int64_t) +
         constraints.roles.size() * sizeof(SurfaceRole) + constraints.curves.size() * sizeof(int32_t);
}

namespace {

// Vertex merging for one removal: union-find over the mesh's vertices plus the hexes removed.
class Collapser {
 public:
  Collapser(const MeshState& state, bool strict)
      : state_(state), strict_(strict), sets_(static_cast<size_t>(state.mesh.num_vertices())),
        touched_(static_cast<size_t>(state.mesh.num_vertices()), 0),
        removed_(static_cast<size_t>(state.mesh.num_hexes()), 0) {}

  void remove_hexes(const ComponentLattice& lattice) {
    for (int64_t h : lattice.hexes) removed_[static_cast<size_t>(h)] = 1;
  }
  void unite(int64_t a, int64_t b) {
    touched_[static_cast<size_t>(a)] = touched_[static_cast<size_t>(b)] = 1;
    sets_.unite(a, b);
  }

  // Builds the collapsed state, or returns the reason it cannot be built.
  std::string finish(MeshState* out) {
    const HexMesh& mesh = state_.mesh;
    const auto& roles = state_.constraints.roles;
    const auto& curves = state_.constraints.curves;
    const size_t nv = static_cast<size_t>(mesh.num_vertices());
    // Per class root: the best role seen, the members holding it (summed) and their curve.
    struct Merge {
      SurfaceRole role = SurfaceRole::Interior;
      int count = 0;
      double sum[3] = {0, 0, 0};
      int32_t curve = -1;
      bool curves_differ = false;
      int64_t corner = -1;
      int corners = 0;
    };
    std::unordered_map<int64_t, Merge> merges;
    for (size_t v = 0; v < nv; ++v) {  // first pass: the best role of each class and its conflicts
      if (!touched_[v]) continue;
      Merge& m = merges[sets_.find(static_cast<int64_t>(v))];
      if (roles[v] > m.role) m.role = roles[v];
      if (roles[v] == SurfaceRole::Corner && ++m.corners == 1) m.corner = static_cast<int64_t>(v);
      if (roles[v] == SurfaceRole::Curve) {
        if (m.curve >= 0 && m.curve != curves[v]) m.curves_differ = true;
        m.curve = curves[v];
      }
    }
    for (size_t v = 0; v < nv; ++v) {  // second pass: the members holding the best role
      if (!touched_[v]) continue;
      Merge& m = merges[sets_.find(static_cast<int64_t>(v))];
      if (m.corners > 1 && strict_) return "it would merge feature corner " + std::to_string(m.corner) + " with another corner";
      if (m.role == SurfaceRole::Curve && m.curves_differ && strict_) return "it would merge two feature curves at vertex " + std::to_string(v);
      if (roles[v] != m.role) continue;
      const auto p = mesh.point(VertexId(v));
      for (int d = 0; d < 3; ++d) m.sum[d] += p[d];
      ++m.count;
    }
    // Kept hexes with merged vertices, numbered compactly in order of first use.
    std::vector<int64_t> new_id(nv, -1);
    std::vector<double> coordinates;
    std::vector<int64_t> hexes;
    BoundaryConstraints constraints;
    for (int64_t h = 0; h < mesh.num_hexes(); ++h) {
      if (removed_[static_cast<size_t>(h)]) continue;
      for (int corner = 0; corner < 8; ++corner) {
        const int64_t v = mesh.hex_vertex(HexId(h), corner).value();
        const int64_t r = touched_[static_cast<size_t>(v)] ? sets_.find(v) : v;
        int64_t& id = new_id[static_cast<size_t>(r)];
        if (id < 0) {
          id = static_cast<int64_t>(coordinates.size() / 3);
          if (touched_[static_cast<size_t>(r)]) {
            const Merge& m = merges.at(r);
            // Merged corners keep the first one's position: their mean is off the surface, and
            // a corner is never projected.
            if (m.role == SurfaceRole::Corner) {
              const auto p = mesh.point(VertexId(m.corner));
              coordinates.insert(coordinates.end(), p.begin(), p.end());
            } else {
              for (int d = 0; d < 3; ++d) coordinates.push_back(m.sum[d] / m.count);
            }
            // Two corners or two curves merged: the feature cannot survive where it was, so the
            // vertex slides on the surface (a fixed off-feature corner only tangles the hexes
            // around it); the quality test's boundary distance bounds what that costs.
            const bool lost_feature = (m.role == SurfaceRole::Corner && m.corners > 1) || (m.role == SurfaceRole::Curve && m.curves_differ);
            constraints.roles.push_back(lost_feature ? SurfaceRole::Surface : m.role);
            constraints.curves.push_back(lost_feature ? -1
                                         : m.role == SurfaceRole::Curve ? m.curve
                                         : m.role == SurfaceRole::Corner ? curves[static_cast<size_t>(m.corner)]
                                                                         : -1);
          } else {
            const auto p = mesh.point(VertexId(r));
            coordinates.insert(coordinates.end(), p.begin(), p.end());
            constraints.roles.push_back(roles[static_cast<size_t>(r)]);
            constraints.curves.push_back(curves[static_cast<size_t>(r)]);
          }
        }
        hexes.push_back(id);
      }
      const int64_t* hv = &hexes[hexes.size() - 8];
      for (int a = 0; a < 8; ++a)
        for (int b = a + 1; b < 8; ++b)
          if (hv[a] == hv[b]) return "hex " + std::to_string(h) + " would lose a vertex";
    }
    if (hexes.empty()) return "no hex would remain";
    out->mesh = HexMesh(std::move(coordinates), std::move(hexes));
    out->constraints = std::move(constraints);
    return {};
  }

 private:
  const MeshState& state_;
  bool strict_;
  DisjointSets64 sets_;
  std::vector<uint8_t> touched_;
  std::vector<uint8_t> removed_;
};

std::array<int64_t, 3> along(int axis, int64_t t, int64_t u, int64_t w) {
  std::array<int64_t, 3> p{};
  p[axis] = t;
  p[(axis + 1) % 3] = u;
  p[(axis + 2) % 3] = w;
  return p;
}

int64_t lattice_vertex(const ComponentLattice& l, const std::array<int64_t, 3>& p) {
  return l.vertices[static_cast<size_t>(l.vertex_index(p[0], p[1], p[2]))];
}

std::string collapse_sheet(const MeshState& state, const Structure& s, int32_t id, bool strict, MeshState* out) {
  const BaseComplex& bc = s.base_complex;
  if (id < 0 || static_cast<size_t>(id) >= s.sheets.sheets.size()) throw Error(ErrorCode::OutOfRange, "no sheet " + std::to_string(id));
  const BaseComplexSubset& sheet = s.sheets.sheets[static_cast<size_t>(id)];
  if (!sheet.tangled_components.empty()) return "the sheet is tangled";
  if (sheet.touches_degenerate) return "the sheet touches a degenerate component";
  Collapser collapser(state, strict);
  for (size_t k = 0; k < sheet.components.size(); ++k) {
    const int a = member_axis(sheet, k);
    if (a < 0) return "the sheet crosses a component twice";
    const ComponentLattice lattice = component_lattice(state.mesh, bc, ComponentId(sheet.components[k]));
    collapser.remove_hexes(lattice);
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int64_t w = 0; w <= lattice.dims[c]; ++w)
      for (int64_t u = 0; u <= lattice.dims[b]; ++u)
        for (int64_t t = 1; t <= lattice.dims[a]; ++t)
          collapser.unite(lattice_vertex(lattice, along(a, t - 1, u, w)), lattice_vertex(lattice, along(a, t, u, w)));
  }
  return collapser.finish(out);
}

std::string collapse_chord(const MeshState& state, const Structure& s, int32_t id, int diagonal, bool strict, MeshState* out) {
  const BaseComplex& bc = s.base_complex;
  if (id < 0 || static_cast<size_t>(id) >= s.chords.chords.size()) throw Error(ErrorCode::OutOfRange, "no chord " + std::to_string(id));
  const BaseComplexSubset& chord = s.chords.chords[static_cast<size_t>(id)];
  std::string reason;
  const std::vector<int> choice = chord_diagonals(bc, chord, diagonal, &reason);
  if (!reason.empty()) return reason;
  const size_t nc = chord.components.size();
  std::vector<ComponentLattice> lattices(nc);
  for (size_t k = 0; k < nc; ++k) {
    lattices[k] = component_lattice(state.mesh, bc, ComponentId(chord.components[k]));
    const auto& dims = lattices[k].dims;
    const int a = member_axis(chord, k);
    if (dims[(a + 1) % 3] != dims[(a + 2) % 3]) return "the chord's cross-section is not square";
  }
  Collapser collapser(state, strict);
  for (size_t k = 0; k < nc; ++k) {
    const ComponentLattice& l = lattices[k];
    const int a = member_axis(chord, k);
    const int64_t n = l.dims[(a + 1) % 3];
    collapser.remove_hexes(l);
    auto at = [&](int64_t t, int64_t u, int64_t w) { return lattice_vertex(l, along(a, t, u, w)); };
    for (int64_t t = 0; t <= l.dims[a]; ++t)
      for (int64_t i = 0; i <= n; ++i) {
        if (choice[k] == 0) {  // (n,0) meets (0,n): sides at the kept corners (0,0) and (n,n) zip
          collapser.unite(at(t, i, 0), at(t, 0, i));
          collapser.unite(at(t, n, i), at(t, i, n));
        } else {  // (0,0) meets (n,n): sides at the kept corners (n,0) and (0,n) zip
          collapser.unite(at(t, n - i, 0), at(t, n, i));
          collapser.unite(at(t, 0, n - i), at(t, i, n));
        }
      }
  }
  return collapser.finish(out);
}

}  // namespace

CollapseOutcome collapse_removal(const MeshState& state, const Structure& structure, const Removal& removal, bool strict) {
  if (state.constraints.roles.size() != static_cast<size_t>(state.mesh.num_vertices()) ||
      state.constraints.curves.size() != state.constraints.roles.size())
    throw Error(ErrorCode::InvalidArgument, "the state needs one constraint per vertex");
  CollapseOutcome outcome;
  outcome.reason = removal.kind == RemovalKind::Sheet ? collapse_sheet(state, structure, removal.id, strict, &outcome.state)
                                                      : collapse_chord(state, structure, removal.id, removal.diagonal, strict, &outcome.state);
  outcome.applied = outcome.reason.empty();
  return outcome;
}

}  // namespace hxs
