// SPDX-License-Identifier: BSD-3-Clause
// Sweep hex-meshing benchmark: per shape the components, scaled Jacobian, boundary distance
// and seconds per stage (tets / harmonic / slicing / corners / parameterise / smoothing /
// checks), or the refusal message. Analytic tubes, then the closed surfaces of
// ../shared/data/surf with the sweep designs listed below.
// Usage: bench_generate [--edge F] [--interior F] [--padding -1|0|1] [--optimize S]
//                       [--elements N] [--out DIR] [--no-distance-limit] [--verbose] [--analytic-only | --surfaces-only]
//                       [name...]
// (names filter the shapes by substring; --verbose: stage starts and the input vertices farthest
// from the hex boundary, on stderr).
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/surface_fixtures.hpp"
#include "generate/generate_sweep.hpp"
#include "generate/surface_tree.hpp"
#include "impl/generate/branching_surfaces.hpp"

namespace {

hxs::SweepExtremum around(std::vector<std::array<double, 3>> points, double radius) {
  hxs::SweepExtremum e;
  e.points = std::move(points);
  e.radius = radius;
  return e;
}

// The boundary quads of a published hex mesh, each split into two triangles, unused vertices
// dropped: the surfaces of Table 4.1's kitten and rocker arm are not in ../shared/data/surf,
// but hex meshes of the same models are (coarser than the originals, so the shape is faceted).
hxs::TriangleSurface hex_boundary(const std::string& path) {
  const hxs::HexMesh mesh = hxs::read_hex_mesh(path).mesh;
  const hxs::HexTopology& topology = mesh.topology();
  std::vector<int64_t> index(static_cast<size_t>(mesh.num_vertices()), -1);
  hxs::TriangleSurface out;
  auto vertex = [&](hxs::VertexId v) {
    int64_t& i = index[static_cast<size_t>(v.value())];
    if (i < 0) {
      i = out.num_vertices();
      const double* p = &mesh.coordinates()[3 * static_cast<size_t>(v.value())];
      out.coordinates.insert(out.coordinates.end(), p, p + 3);
    }
    return i;
  };
  for (const hxs::QuadId q : topology.boundary_quads()) {
    const auto c = topology.quad_vertices(q);
    const int64_t a = vertex(c[0]), b = vertex(c[1]), d = vertex(c[2]), e = vertex(c[3]);
    out.triangles.insert(out.triangles.end(), {a, b, d, a, d, e});
  }
  return out;
}

// --verbose: where the two-sided boundary distance comes from, the input vertices farthest from
// the hex boundary and the hex boundary vertex farthest from the input.
void print_farthest(const hxs::HexMesh& mesh, const hxs::TriangleSurface& surface) {
  const hxs::HexTopology& topo = mesh.topology();
  std::vector<int64_t> triangles;
  for (const hxs::QuadId q : topo.boundary_quads()) {
    const auto c = topo.quad_vertices(q);
    triangles.insert(triangles.end(), {c[0].value(), c[1].value(), c[2].value(), c[0].value(), c[2].value(), c[3].value()});
  }
  const hxs::SurfaceTree hex_boundary(mesh.coordinates(), triangles);
  const hxs::SurfaceTree input(surface.coordinates, surface.triangles);
  std::vector<std::pair<double, int64_t>> far;
  for (int64_t v = 0; v < surface.num_vertices(); ++v)
    far.push_back({hex_boundary.distance(Eigen::Map<const Eigen::Vector3d>(&surface.coordinates[3 * v])), v});
  std::sort(far.rbegin(), far.rend());
  for (size_t i = 0; i < far.size() && i < 5; ++i) {
    const double* p = &surface.coordinates[3 * far[i].second];
    std::fprintf(stderr, "  input vertex (%.4f, %.4f, %.4f) %.4f from the hex boundary\n", p[0], p[1], p[2], far[i].first);
  }
  double worst = 0;
  int64_t at = -1;
  for (const hxs::VertexId v : topo.boundary_vertices()) {
    const double d = input.distance(Eigen::Map<const Eigen::Vector3d>(&mesh.coordinates()[3 * v.value()]));
    if (d > worst) worst = d, at = v.value();
  }
  if (at >= 0) {
    const double* p = &mesh.coordinates()[3 * at];
    std::fprintf(stderr, "  hex boundary vertex (%.4f, %.4f, %.4f) %.4f from the input\n", p[0], p[1], p[2], worst);
  }
}

struct Shape {
  std::string name;
  std::function<hxs::TriangleSurface()> surface;
  std::function<void(hxs::SweepOptions&)> design;  // extrema; none = the principal-axis default
};

bool verbose = false;  // --verbose: each stage's start on stderr

void run(const Shape& shape, hxs::SweepOptions options, const std::string& out_dir) {
  try {
    shape.design(options);
    const hxs::TriangleSurface surface = shape.surface();
    if (!out_dir.empty()) {  // the input too, as OFF, to compare against
      std::FILE* f = std::fopen((out_dir + "/" + shape.name + ".off").c_str(), "w");
      if (f) {
        std::fprintf(f, "OFF\n%lld %lld 0\n", (long long)surface.num_vertices(), (long long)surface.num_triangles());
        for (int64_t v = 0; v < surface.num_vertices(); ++v)
          std::fprintf(f, "%.17g %.17g %.17g\n", surface.coordinates[3 * v], surface.coordinates[3 * v + 1], surface.coordinates[3 * v + 2]);
        for (int64_t t = 0; t < surface.num_triangles(); ++t)
          std::fprintf(f, "3 %lld %lld %lld\n", (long long)surface.triangles[3 * t], (long long)surface.triangles[3 * t + 1],
                       (long long)surface.triangles[3 * t + 2]);
        std::fclose(f);
      }
    }
    const auto start = std::chrono::steady_clock::now();
    std::string last;
    const hxs::Progress progress([&](double, const char* stage) {
      if (verbose && last != stage)
        std::fprintf(stderr, "  %6.1f s %s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), stage);
      last = stage;
      return false;
    });
    const hxs::SweepResult r = hxs::generate_sweep(surface, options, progress);
    const hxs::SweepReport& p = r.report;
    std::printf("| %s | %lld | %lld | %.3f / %.3f | %.4f | %.1f (%.1f / %.1f / %.1f / %.1f / %.1f / %.1f / %.1f) | %lld tets, %lld slices, "
                "%lld saddles, %lld junctions%s |\n",
                shape.name.c_str(), (long long)p.hexes, (long long)p.components, p.min_scaled_jacobian,
                p.avg_scaled_jacobian, p.hausdorff_relative, p.seconds_total, p.seconds_tetrahedralize, p.seconds_harmonic,
                p.seconds_slicing, p.seconds_corners, p.seconds_parameterize, p.seconds_smoothing, p.seconds_checks,
                (long long)p.num_tets, (long long)p.num_slices, (long long)p.saddles.size(), (long long)p.junctions,
                p.padded ? ", padded" : "");
    if (verbose) print_farthest(r.mesh, surface);
    if (!out_dir.empty()) hxs::write_hex_mesh(out_dir + "/" + shape.name + ".vtk", r.mesh);
  } catch (const hxs::Error& e) {
    std::printf("| %s | refused (%d): %s |\n", shape.name.c_str(), static_cast<int>(e.code()), e.what());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  hxs::SweepOptions o;
  std::string out_dir;
  bool analytic = true, surfaces = true;
  std::vector<std::string> filters;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::string(argv[++i]);
    };
    if (a == "--edge") o.edge_fraction = std::atof(value().c_str());
    else if (a == "--interior") o.interior_edge_fraction = std::atof(value().c_str());
    else if (a == "--padding") o.padding = std::atoi(value().c_str());
    else if (a == "--optimize") o.optimize_seconds = std::atof(value().c_str());
    else if (a == "--elements") o.target_hexes = std::atoll(value().c_str());
    else if (a == "--out") out_dir = value();
    else if (a == "--no-distance-limit") o.max_hausdorff_relative = 0;
    else if (a == "--verbose") verbose = true;
    else if (a == "--analytic-only") surfaces = false;
    else if (a == "--surfaces-only") analytic = false;
    else filters.push_back(a);
  }
  const std::string data = std::string(HXS_SHARED_DATA_DIR) + "/surf/";
  auto file = [&](const char* f) { return [path = data + f] { return hxs::read_triangle_surface(path); }; };
  auto none = [](hxs::SweepOptions&) {};
  std::vector<Shape> shapes;
  if (analytic) {
    shapes.push_back({"cylinder", [] { return hxs::fixtures::cylinder(6.0); }, none});
    shapes.push_back({"U tube", [] { return hxs::fixtures::u_tube(); }, [](hxs::SweepOptions& s) {
                        s.minimum = around({{{-1.5, 0, 2.0}}}, 0.505), s.maximum = around({{{1.5, 0, 2.0}}}, 0.505);
                      }});
    shapes.push_back({"Y tube", [] { return hxs::fixtures::y_tube(); }, [](hxs::SweepOptions& s) {
                        s.minimum = around({{{0, 0, -2.5}}}, 0.3);
                        const double tip = 0.45 / std::sqrt(1.5 * 1.5 + 1.8 * 1.8);  // arm ends: fork + (1 + r/len)·arm
                        s.maximum = around({{{-1.5 * (1 + tip), 0, 1.8 * (1 + tip)}}, {{1.5 * (1 + tip), 0, 1.8 * (1 + tip)}}}, 0.3);
                      }});
    shapes.push_back({"torus cut open", [] { return hxs::fixtures::open_torus(); }, [](hxs::SweepOptions& s) {
                        const double end = 300.0 * M_PI / 180.0;
                        s.minimum = around({{{2.0, 0, 0}}}, 0.605);
                        s.maximum = around({{{2.0 * std::cos(end), 2.0 * std::sin(end), 0}}}, 0.605);
                      }});
  }
  if (surfaces) {
    for (const char* f : {"cinolib_sphere_coarse.obj", "libigl_bunny.off", "cgal_femur.off", "cgal_hand.off",
                          "cgal_knot.off", "cgal_eight.off", "cgal_joint.off", "cinolib_torus.obj"})
      shapes.push_back({f, file(f), none});
    const std::string hex = std::string(HXS_SHARED_DATA_DIR) + "/hex/pz_hexalab_copies/";
    for (const char* f : {"kitten.mesh", "rockarm.vtk"})
      shapes.push_back({std::string(f) + " (hex boundary)", [path = hex + f] { return hex_boundary(path); }, none});
    // §4.5's designs for the bunny: the maxima at the two ear tips, the minimum at the tail or
    // on the whole base.
    shapes.push_back({"libigl_bunny.off, tail to ears", file("libigl_bunny.off"), [](hxs::SweepOptions& s) {
                        s.minimum = around({{{0.061, 0.0643, 0.0115}}}, 0.012);
                        s.maximum = around({{{-0.0167, 0.1874, -0.0212}}, {{-0.0616, 0.1711, -0.062}}}, 0.008);
                      }});
    shapes.push_back({"libigl_bunny.off, base to ears", file("libigl_bunny.off"), [](hxs::SweepOptions& s) {
                        s.minimum.use_plane = true, s.minimum.plane_point = {{0, 0.04, 0}}, s.minimum.plane_normal = {{0, -1, 0}};
                        s.maximum = around({{{-0.0167, 0.1874, -0.0212}}, {{-0.0616, 0.1711, -0.062}}}, 0.008);
                      }});
  }
  std::printf("edge %g, interior %g, padding %d\n| shape | hexes | components | SJ min / avg | distance / diagonal | seconds | notes |\n"
              "|---|---|---|---|---|---|---|\n",
              o.edge_fraction, o.interior_edge_fraction, o.padding);
  for (const Shape& s : shapes) {
    bool wanted = filters.empty();
    for (const auto& f : filters) wanted = wanted || s.name.find(f) != std::string::npos;
    if (!wanted) continue;
    try {
      run(s, o, out_dir);
    } catch (const hxs::Error& e) {
      std::printf("| %s | unreadable: %s |\n", s.name.c_str(), e.what());
    }
  }
  return 0;
}
