// SPDX-License-Identifier: BSD-3-Clause
#include "param/sheet_layer_counts.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/hex_reference.hpp"

namespace hxs {

std::array<int32_t, 3> component_axis_sheets(const Structure& structure, int64_t component) {
  const auto& edges = structure.base_complex.component_edges[static_cast<size_t>(component)];
  std::array<int32_t, 3> out{-1, -1, -1};
  for (int e = 0; e < 12; ++e) {
    const int axis = hex_ref::kEdgeDirection[e];
    if (out[axis] < 0) out[axis] = structure.sheets.edge_sheet[static_cast<size_t>(edges[e])];
  }
  return out;
}

std::vector<int64_t> sheet_layer_counts(const HexMesh& mesh, const Structure& structure, int64_t target_hexes) {
  const BaseComplex& bc = structure.base_complex;
  if (target_hexes < 1) throw Error(ErrorCode::InvalidArgument, "the target element count must be at least 1");
  for (int64_t c = 0; c < bc.num_components(); ++c)
    if (bc.is_degenerate(ComponentId(c)))
      throw Error(ErrorCode::InvalidMesh, "component " + std::to_string(c) +
                                              " is not a topological cube, so the mesh cannot be re-parameterised over "
                                              "its base-complex");
  const auto& xyz = mesh.coordinates();
  auto length = [&](int64_t a, int64_t b) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (xyz[3 * a + k] - xyz[3 * b + k]) * (xyz[3 * a + k] - xyz[3 * b + k]);
    return std::sqrt(d2);
  };
  // Mean mesh edge length over the base-complex edges' chains (every mesh edge of a component's
  // block edges; interior lattice edges follow the same sheets).
  double total_length = 0;
  int64_t total_edges = 0;
  const size_t num_sheets = structure.sheets.sheets.size();
  std::vector<double> sheet_length(num_sheets, 0.0);
  std::vector<int64_t> sheet_edges(num_sheets, 0);
  for (int64_t b = 0; b < bc.num_edges(); ++b) {
    const auto chain = bc.edge_vertices(BaseEdgeId(b));
    double l = 0;
    for (size_t k = 1; k < chain.size(); ++k) l += length(chain[k - 1].value(), chain[k].value());
    total_length += l;
    total_edges += static_cast<int64_t>(chain.size()) - 1;
    const int32_t s = structure.sheets.edge_sheet[static_cast<size_t>(b)];
    sheet_length[static_cast<size_t>(s)] += l;
    ++sheet_edges[static_cast<size_t>(s)];
  }
  if (total_edges == 0 || !(total_length > 0)) throw Error(ErrorCode::InvalidMesh, "the base-complex has no edges of positive length");
  const double mean_edge = total_length / static_cast<double>(total_edges);
  std::vector<double> delta(num_sheets, 1.0);
  for (size_t s = 0; s < num_sheets; ++s)
    if (sheet_edges[s] > 0) delta[s] = sheet_length[s] / mean_edge / static_cast<double>(sheet_edges[s]);
  std::vector<std::array<int32_t, 3>> axes(static_cast<size_t>(bc.num_components()));
  double volume = 0;
  for (int64_t c = 0; c < bc.num_components(); ++c) {
    axes[c] = component_axis_sheets(structure, c);
    volume += delta[axes[c][0]] * delta[axes[c][1]] * delta[axes[c][2]];
  }
  auto counts_for = [&](double w) {
    std::vector<int64_t> n(num_sheets);
    for (size_t s = 0; s < num_sheets; ++s) n[s] = std::max<int64_t>(1, std::llround(w * delta[s]));
    return n;
  };
  auto total_for = [&](const std::vector<int64_t>& n) {
    double t = 0;
    for (const auto& a : axes) t += static_cast<double>(n[a[0]]) * static_cast<double>(n[a[1]]) * static_cast<double>(n[a[2]]);
    return t;
  };
  const double w0 = std::cbrt(static_cast<double>(target_hexes) / volume);
  // The rounded total is monotone in w: bisect for the w whose total is closest to N_H.
  double lo = 0.0, hi = 2.0 * w0 + 1.0;
  while (total_for(counts_for(hi)) < static_cast<double>(target_hexes) && hi < 1e9) hi *= 2.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (total_for(counts_for(mid)) < static_cast<double>(target_hexes)) lo = mid;
    else hi = mid;
  }
  const auto below = counts_for(lo), above = counts_for(hi);
  const double tb = total_for(below), ta = total_for(above);
  return std::abs(ta - static_cast<double>(target_hexes)) <= std::abs(static_cast<double>(target_hexes) - tb) ? above : below;
}

}  // namespace hxs
