// SPDX-License-Identifier: BSD-3-Clause
#include "generate/assemble_swept_mesh.hpp"

#include <Eigen/Core>

#include "core/error.hpp"
#include "generate/five_patch_grid.hpp"
#include "generate/inner_quad_layout.hpp"
#include "generate/square_map.hpp"
#include "generate/sweep_resolution.hpp"

namespace hxs {
namespace {

// A grid seen in a frame rotated by s quarter turns (its corner k + s is the frame's corner k);
// `nu`, `nv` are the frame's counts.
struct Frame {
  int s = 0;
  int64_t nu = 0, nv = 0;
  // Frame corner 0 is own corner s; frame +i runs along own side s.
  std::array<int64_t, 2> to_own(int64_t i, int64_t j) const {
    switch (s) {
      case 1: return {{nv - j, i}};
      case 2: return {{nu - i, nv - j}};
      case 3: return {{j, nu - i}};
      default: return {{i, j}};
    }
  }
  std::array<int64_t, 2> from_own(int64_t i, int64_t j) const {
    switch (s) {
      case 1: return {{j, nv - i}};
      case 2: return {{nu - i, nv - j}};
      case 3: return {{nu - j, i}};
      default: return {{i, j}};
    }
  }
};

// Grid point of (i, j, r) given in a frame of the grid.
int64_t framed_point(const FivePatchGrid& g, const Frame& f, int64_t i, int64_t j, int64_t r) {
  const auto own = f.to_own(i, j);
  return r == g.nr ? g.q_point(own[0], own[1]) : g.ring_point(g.loop_position(own[0], own[1]), r);
}

Eigen::Vector3d at(const std::vector<double>& c, int64_t v) { return Eigen::Map<const Eigen::Vector3d>(&c[3 * v]); }

// Where the segment from a (inside) to b (outside) meets the surface: the point of the segment
// nearest to the surface (48 samples, then a shrinking local search), projected onto it.
// Projecting b alone would send neighbouring points of a concave crotch to one spot.
Eigen::Vector3d segment_crossing(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const SurfaceTree& surface) {
  auto distance = [&](double t) { return surface.distance(a + t * (b - a)); };
  double best_t = 0, best = distance(0);
  for (int k = 1; k <= 48; ++k) {
    const double d = distance(k / 48.0);
    if (d < best) best = d, best_t = k / 48.0;
  }
  for (double step = 1.0 / 96; step > 1e-6; step *= 0.5)
    for (double t : {best_t - step, best_t + step})
      if (t >= 0 && t <= 1) {
        const double d = distance(t);
        if (d < best) best = d, best_t = t;
      }
  return surface.closest_point(a + best_t * (b - a));
}

}  // namespace

SweptMesh assemble_swept_mesh(const SweepLayout& layout, const SurfaceTree& surface, const Progress& progress) {
  const auto& levels = *layout.levels;
  const SweepGraph& graph = *layout.graph;
  const int64_t nt = static_cast<int64_t>(graph.tubes.size());
  const int64_t nr = layout.nr;
  SweptMesh out;
  std::vector<FivePatchGrid> grids;
  std::vector<std::vector<int64_t>> base(static_cast<size_t>(nt));  // per tube and layer: first vertex id
  int64_t total_layers = 0;
  for (const auto& l : layout.layers) total_layers += static_cast<int64_t>(l.size());
  int64_t done_layers = 0;
  for (int64_t t = 0; t < nt; ++t) {
    grids.push_back(five_patch_grid(layout.counts[t][0], layout.counts[t][1], nr, 1.0 / 6.0));
    const FivePatchGrid& grid = grids.back();
    const int64_t m = grid.num_points();
    const auto& layers = layout.layers[t];
    const SweepTube& tube = graph.tubes[t];
    for (size_t k = 0; k < layers.size(); ++k) {
      progress.report(0.55 + 0.15 * double(done_layers++) / double(total_layers), "parameterize");
      const SliceRef r = layers[k];
      const Slice& slice = levels[r.first][r.second];
      const auto& corners = layout.corners->corners[r.first][r.second];
      const SquareMap map(slice, corners);
      const InnerQuad inner = inner_quad_layout(slice, (*layout.flats)[r.first][r.second], map.uv(), corners, grid);
      if (!inner.q_loop.empty()) ++out.distance_field_layers;
      const std::vector<double> square = inner.q_loop.empty() ? grid.points : place_five_patch_grid(grid, inner.q_loop);
      base[t].push_back(static_cast<int64_t>(out.kinds.size()));
      // A tube's end layers away from junctions lie on the surface: the u = 0 and u = 1 regions,
      // or the tip where a side branch's level sets are born or vanish (a smooth dome). The
      // rims of the u = 0 / u = 1 regions stay put when sharp.
      const bool first_cap = k == 0 && tube.start_junction < 0, last_cap = k + 1 == layers.size() && tube.end_junction < 0;
      const bool cap = first_cap || last_cap;
      const bool sharp = (first_cap && r.first == 0 && layout.sharp_rim[0]) ||
                         (last_cap && r.first + 1 == static_cast<int64_t>(levels.size()) && layout.sharp_rim[1]);
      // A smooth rim of those regions keeps its points on the rim (RimCurves).
      const bool dirichlet = (first_cap && r.first == 0) || (last_cap && r.first + 1 == static_cast<int64_t>(levels.size()));
      int32_t rim = -1;
      if (dirichlet && !sharp) {
        rim = static_cast<int32_t>(out.rims.loops.size());
        std::vector<double> loop;
        for (int64_t v : slice.boundary()) loop.insert(loop.end(), &slice.coordinates[3 * v], &slice.coordinates[3 * v] + 3);
        out.rims.loops.push_back(std::move(loop));
      }
      for (int64_t p = 0; p < m; ++p) {
        const auto x = map.point(square[2 * p], square[2 * p + 1]);
        out.coordinates.insert(out.coordinates.end(), x.begin(), x.end());
        out.kinds.push_back(grid.on_boundary[p] && sharp        ? SmoothKind::Fixed
                            : grid.on_boundary[p] && rim >= 0   ? SmoothKind::Rim
                            : grid.on_boundary[p] || cap        ? SmoothKind::Surface
                                                                : SmoothKind::Interior);
        out.rims.of_vertex.push_back(grid.on_boundary[p] ? rim : -1);
      }
    }
    for (size_t k = 0; k + 1 < layers.size(); ++k)
      for (int64_t q = 0; q < grid.num_quads(); ++q) {
        for (int c = 0; c < 4; ++c) out.hexes.push_back(base[t][k] + grid.quads[4 * q + c]);
        for (int c = 0; c < 4; ++c) out.hexes.push_back(base[t][k + 1] + grid.quads[4 * q + c]);
      }
  }

  for (size_t id = 0; id < graph.junctions.size(); ++id) {
    const SweepJunction& j = graph.junctions[id];
    const JunctionFrame& f = layout.corners->frames[id];
    const int64_t w = j.whole;
    const bool split = j.split;
    // Junction layers: the whole's end towards the junction, the parts' ends towards it.
    const int64_t w_layer = base[w][split ? base[w].size() - 1 : 0];
    int64_t p_layer[2];
    Frame pf[2];
    for (int p = 0; p < 2; ++p) {
      const int64_t t = f.part[p];
      p_layer[p] = base[t][split ? 0 : base[t].size() - 1];
      const auto c = frame_counts(layout.counts[t], f.part_rotation[p]);
      pf[p] = {f.part_rotation[p], c[0], c[1]};
    }
    const auto wc = frame_counts(layout.counts[w], f.whole_rotation);
    const Frame wf{f.whole_rotation, wc[0], wc[1]};
    const int64_t cut = pf[0].nu, nv = wf.nv;
    if (wf.nu != pf[0].nu + pf[1].nu || pf[0].nv != nv || pf[1].nv != nv)
      throw Error(ErrorCode::Internal, "junction counts do not add up");
    const FivePatchGrid& wg = grids[w];
    auto whole_point = [&](int64_t i, int64_t jj, int64_t r) { return w_layer + framed_point(wg, wf, i, jj, r); };
    // The wall: (nV + 1) × (nR + 1) points, row rho = 0 on the whole's grid line i = cut, columns
    // 0 and nV the whole's radial lines there, row nR the arch on the surface.
    std::vector<int64_t> wall(static_cast<size_t>((nv + 1) * (nr + 1)), -1);
    auto wall_at = [&](int64_t jj, int64_t rho) -> int64_t& { return wall[static_cast<size_t>(rho * (nv + 1) + jj)]; };
    for (int64_t jj = 0; jj <= nv; ++jj) wall_at(jj, 0) = whole_point(cut, jj, nr);
    for (int64_t rho = 1; rho <= nr; ++rho) wall_at(0, rho) = whole_point(cut, 0, nr - rho), wall_at(nv, rho) = whole_point(cut, nv, nr - rho);
    auto part_point = [&](int p, int64_t i, int64_t jj, int64_t r) {
      return p_layer[p] + framed_point(grids[f.part[p]], pf[p], i, jj, r);
    };
    std::vector<Eigen::Vector3d> arch(static_cast<size_t>(nv + 1));
    arch[0] = at(out.coordinates, wall_at(0, nr)), arch[nv] = at(out.coordinates, wall_at(nv, nr));
    for (int64_t jj = 1; jj < nv; ++jj) {
      const Eigen::Vector3d gap = 0.5 * (at(out.coordinates, part_point(0, cut, jj, 0)) + at(out.coordinates, part_point(1, 0, jj, 0)));
      arch[jj] = segment_crossing(at(out.coordinates, wall_at(jj, 0)), gap, surface);
    }
    // Coons patch over the four sides; the arch row is on the surface, the rest inside.
    for (int64_t rho = 1; rho <= nr; ++rho)
      for (int64_t jj = 1; jj < nv; ++jj) {
        const double s = double(jj) / double(nv), t = double(rho) / double(nr);
        const Eigen::Vector3d bottom = at(out.coordinates, wall_at(jj, 0)), top = arch[jj];
        const Eigen::Vector3d left = at(out.coordinates, wall_at(0, rho)), right = at(out.coordinates, wall_at(nv, rho));
        const Eigen::Vector3d corners = (1 - s) * (1 - t) * at(out.coordinates, wall_at(0, 0)) +
                                        s * (1 - t) * at(out.coordinates, wall_at(nv, 0)) + (1 - s) * t * arch[0] + s * t * arch[nv];
        const Eigen::Vector3d x = rho == nr ? top : Eigen::Vector3d((1 - t) * bottom + t * top + (1 - s) * left + s * right - corners);
        wall_at(jj, rho) = static_cast<int64_t>(out.kinds.size());
        out.coordinates.insert(out.coordinates.end(), {x.x(), x.y(), x.z()});
        out.kinds.push_back(rho == nr ? SmoothKind::Surface : SmoothKind::Interior);
        out.rims.of_vertex.push_back(-1);
      }
    // Junction hexes: each part quad over (split) or under (merge) its image.
    for (int p = 0; p < 2; ++p) {
      const FivePatchGrid& g = grids[f.part[p]];
      auto image = [&](int64_t point) {
        const auto& loc = g.location[static_cast<size_t>(point)];
        const auto framed = pf[p].from_own(loc[0], loc[1]);
        const int64_t i = framed[0], jj = framed[1], r = loc[2];
        // A's side 1 and B's side 3 face each other: onto the wall.
        if (r < nr && p == 0 && i == cut && jj < nv) return wall_at(jj, nr - r);
        if (r < nr && p == 1 && i == 0 && jj > 0) return wall_at(jj, nr - r);
        return whole_point(p == 0 ? i : cut + i, jj, r);
      };
      for (int64_t q = 0; q < g.num_quads(); ++q) {
        int64_t lower[4], upper[4];
        for (int c = 0; c < 4; ++c) {
          const int64_t point = g.quads[4 * q + c];
          (split ? upper : lower)[c] = p_layer[p] + point;
          (split ? lower : upper)[c] = image(point);
        }
        out.hexes.insert(out.hexes.end(), lower, lower + 4);
        out.hexes.insert(out.hexes.end(), upper, upper + 4);
      }
    }
  }
  return out;
}

}  // namespace hxs
