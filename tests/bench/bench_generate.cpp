// SPDX-License-Identifier: BSD-3-Clause
// Sweep hex-meshing benchmark: per shape the components, scaled Jacobian, boundary distance
// and seconds per stage (tets / harmonic / slicing / corners / parameterise / smoothing /
// checks), or the refusal message. Analytic tubes, then the closed surfaces of
// ../shared/data/surf with default extrema. Usage: bench_generate [edge_fraction] [surface...]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/surface_fixtures.hpp"
#include "generate/generate_sweep.hpp"

namespace {

void run(const std::string& name, const hxs::TriangleSurface& surface, hxs::SweepOptions options) {
  try {
    const hxs::SweepResult r = hxs::generate_sweep(surface, options);
    const hxs::SweepReport& p = r.report;
    std::printf("| %s | %lld | %lld | %.3f / %.3f | %.4f | %.1f (%.1f / %.1f / %.1f / %.1f / %.1f / %.1f / %.1f) |\n",
                name.c_str(), (long long)p.hexes, (long long)p.components, p.min_scaled_jacobian, p.avg_scaled_jacobian,
                p.hausdorff_relative, p.seconds_total, p.seconds_tetrahedralize, p.seconds_harmonic, p.seconds_slicing,
                p.seconds_corners, p.seconds_parameterize, p.seconds_smoothing, p.seconds_checks);
  } catch (const hxs::Error& e) {
    std::printf("| %s | refused (%d): %s |\n", name.c_str(), static_cast<int>(e.code()), e.what());
  }
  std::fflush(stdout);
}

hxs::SweepExtremum around(double x, double y, double z, double radius) {
  hxs::SweepExtremum e;
  e.points.push_back({{x, y, z}});
  e.radius = radius;
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const double edge = argc > 1 ? std::atof(argv[1]) : 0.02;
  std::printf("edge fraction %g\n| shape | hexes | components | SJ min / avg | distance / diagonal | seconds |\n|---|---|---|---|---|---|\n", edge);
  hxs::SweepOptions o;
  o.edge_fraction = edge;
  if (argc <= 2) {
    run("cylinder", hxs::fixtures::cylinder(6.0), o);
    hxs::SweepOptions u = o;
    u.minimum = around(-1.5, 0, 2.0, 0.505), u.maximum = around(1.5, 0, 2.0, 0.505);
    run("U tube", hxs::fixtures::u_tube(), u);
    hxs::SweepOptions t = o;
    const double end = 300.0 * M_PI / 180.0;
    t.minimum = around(2.0, 0, 0, 0.605), t.maximum = around(2.0 * std::cos(end), 2.0 * std::sin(end), 0, 0.605);
    run("torus cut open", hxs::fixtures::open_torus(), t);
  }
  std::vector<std::string> files;
  for (int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if (argc <= 2)
    for (const char* f : {"cinolib_sphere_coarse.obj", "libigl_bunny.off", "cgal_femur.off", "cgal_hand.off",
                          "cgal_knot.off", "cgal_eight.off", "cgal_joint.off", "cinolib_torus.obj"})
      files.push_back(std::string(HXS_SHARED_DATA_DIR) + "/surf/" + f);
  for (const std::string& f : files) {
    try {
      run(f.substr(f.find_last_of('/') + 1), hxs::read_triangle_surface(f), o);
    } catch (const hxs::Error& e) {
      std::printf("| %s | unreadable: %s |\n", f.c_str(), e.what());
    }
  }
  return 0;
}
