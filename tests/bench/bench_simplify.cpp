// SPDX-License-Identifier: BSD-3-Clause
// Simplify the real meshes of data/ whose simplification was published, beside the published
// numbers (dissertation Table 6.1; Xu, Gao & Chen 2019's outputs in
// data/hex/xu2019_weighted_ranking_simplified): base-complex components before/after, removals,
// the chosen index, min/avg scaled Jacobian, relative boundary distance and seconds.
// Usage: bench_simplify [--threads N] [--min-sj X] [--candidates] [--no-features] [--feature-angle DEG]
//                     [--optimize-iterations N] [--max-removals N] [--write OUT.vtk] [MESH...]
// --candidates also prints every candidate of the binary search, as laid and optimised.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/mesh_io.hpp"
#include "simplify/simplify_mesh.hpp"

namespace {

struct Case {
  std::string file;
  const char* published;  // what the paper reports for this input
};

}  // namespace

int main(int argc, char** argv) {
  int threads = 0;
  double min_sj = 0;
  bool candidates = false, features = true;
  double feature_angle = 35.0;
  int optimize_iterations = 0, max_removals = 0;
  std::string write_to;
  std::vector<Case> cases;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--min-sj") && i + 1 < argc) min_sj = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--candidates")) candidates = true;
    else if (!std::strcmp(argv[i], "--no-features")) features = false;
    else if (!std::strcmp(argv[i], "--optimize-iterations") && i + 1 < argc) optimize_iterations = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--write") && i + 1 < argc) write_to = argv[++i];
    else if (!std::strcmp(argv[i], "--max-removals") && i + 1 < argc) max_removals = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--feature-angle") && i + 1 < argc) feature_angle = std::atof(argv[++i]);
    else cases.push_back({argv[i], ""});
  }
  const std::string d = HXS_SHARED_DATA_DIR;
  if (cases.empty())
    cases = {{d + "/hex/cinolib/ellipsoid.mesh", "(not in Table 6.1)"},
             {d + "/hex/pz_hexalab_copies/bone.mesh", "Table 6.1 bone: 87 -> 7, min SJ 0.169"},
             {d + "/hex/huang2014_l1polycube/rod.vtk", "Table 6.1 rod: 122 -> 29, min SJ 0.056"},
             {d + "/hex/gao2017_octree/bone_input_tri_hexa.vtk", "Xu 2019 bone: 2520 -> 128, min SJ 0.360"}};
  std::printf("%-28s %6s | %5s %5s %4s %4s | %7s %7s %9s %8s | %s\n", "mesh", "hexes", "BC", "BC'", "rem", "I", "minSJ",
              "avgSJ", "hausdorff", "sec", "published");
  for (const Case& c : cases) {
    hxs::ReadOptions ro;
    ro.accept_hex_as_cell_type_10 = true;
    const hxs::HexMesh mesh = hxs::read_hex_mesh(c.file, ro).mesh;
    hxs::SimplifyOptions o;
    o.threads = threads;
    o.min_scaled_jacobian = min_sj;
    o.features = features;
    if (optimize_iterations > 0) o.optimize_iterations = optimize_iterations;
    o.max_removals = max_removals;
    o.feature_angle_degrees = feature_angle;
    const auto t0 = std::chrono::steady_clock::now();
    const hxs::SimplifyResult r = hxs::simplify_mesh(mesh, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string name = c.file.substr(c.file.find_last_of('/') + 1).substr(0, 28);
    std::printf("%-28s %6lld | %5lld %5lld %4lld %4lld | %7.4f %7.4f %9.2e %8.1f | %s\n", name.c_str(),
                static_cast<long long>(mesh.num_hexes()), static_cast<long long>(r.report.components_before),
                static_cast<long long>(r.report.components_after), static_cast<long long>(r.report.removals),
                static_cast<long long>(r.report.chosen_index), r.report.min_scaled_jacobian, r.report.avg_scaled_jacobian,
                r.report.hausdorff_relative, sec, c.published);
    if (!write_to.empty() && r.report.passed) hxs::write_hex_mesh(write_to, r.mesh);
    if (candidates)
      for (const hxs::SimplifyCandidate& k : r.report.candidates)
        std::printf("    candidate %3lld: BC %5lld  laid minSJ %8.4f H %9.2e | optimised minSJ %8.4f H %9.2e inverted %lld %s\n",
                    static_cast<long long>(k.index), static_cast<long long>(k.components), k.laid_min_scaled_jacobian,
                    k.laid_hausdorff_relative, k.min_scaled_jacobian, k.hausdorff_relative, static_cast<long long>(k.inverted),
                    k.reason.c_str());
    std::fflush(stdout);
  }
  return 0;
}
