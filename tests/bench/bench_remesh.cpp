// SPDX-License-Identifier: BSD-3-Clause
// Remesh at ×0.5 and ×2 the hex count on polycube and structured meshes of data/: base-complex
// counts before/after, hexes against the target, min/avg scaled Jacobian, relative boundary
// distance and seconds. Usage: bench_remesh [--threads N] [MESH...]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/mesh_io.hpp"
#include "param/remesh.hpp"

int main(int argc, char** argv) {
  int threads = 0;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    else files.push_back(argv[i]);
  }
  const std::string d = HXS_SHARED_DATA_DIR;
  if (files.empty())
    files = {d + "/hex/cinolib/ellipsoid.mesh", d + "/hex/huang2014_l1polycube/rod.vtk",
             d + "/hex/xu2019_weighted_ranking_simplified/polycube-closed_form2016__fancy_ring-hex_simplified_opt.vtk"};
  std::printf("%-28s %6s %7s %7s | %5s %5s | %7s %7s %5s %9s %7s\n", "mesh", "factor", "target", "hexes", "BC", "BC'",
              "minSJ", "avgSJ", "inv", "hausdorff", "sec");
  for (const std::string& f : files) {
    hxs::ReadOptions ro;
    ro.accept_hex_as_cell_type_10 = true;
    const hxs::HexMesh mesh = hxs::read_hex_mesh(f, ro).mesh;
    for (double factor : {0.5, 2.0}) {
      hxs::RemeshOptions o;
      o.threads = threads;
      o.target_hexes = static_cast<int64_t>(factor * static_cast<double>(mesh.num_hexes()));
      const auto t0 = std::chrono::steady_clock::now();
      const hxs::RemeshResult r = hxs::remesh(mesh, o);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string name = f.substr(f.find_last_of('/') + 1).substr(0, 28);
      std::printf("%-28s %6.1f %7lld %7lld | %5lld %5lld | %7.4f %7.4f %5lld %9.2e %7.2f\n", name.c_str(), factor,
                  static_cast<long long>(o.target_hexes), static_cast<long long>(r.report.hexes),
                  static_cast<long long>(r.report.components_before), static_cast<long long>(r.report.components_after),
                  r.report.quality.min_scaled_jacobian, r.report.quality.avg_scaled_jacobian,
                  static_cast<long long>(r.report.quality.inverted), r.report.quality.hausdorff_relative, sec);
      std::fflush(stdout);
    }
  }
  return 0;
}
