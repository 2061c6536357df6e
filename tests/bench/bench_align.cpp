// SPDX-License-Identifier: BSD-3-Clause
// Alignment (dissertation ch. 5) on the shared meshes: |BC| before/after, the alignment ratio
// AR = (|BC| - |B'C|) / |BC|, candidates and corrections, the singularity graph kept, min/avg
// scaled Jacobian, inverted hexes, relative boundary distance and seconds (correction alone and
// in all). Usage: bench_align [--threads N] [--max-corrections P] [--max-distance D]
// [--max-iterations N] [--correct-only] [MESH...]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "align/align_mesh.hpp"
#include "align/correct_misalignments.hpp"
#include "core/error.hpp"
#include "core/io/mesh_io.hpp"

int main(int argc, char** argv) {
  int threads = 0;
  int64_t max_corrections = -1;
  bool correct_only = false;
  double max_distance = 0.01;
  int max_iterations = 4000;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--max-corrections") && i + 1 < argc) max_corrections = std::atoll(argv[++i]);
    else if (!std::strcmp(argv[i], "--max-distance") && i + 1 < argc) max_distance = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--max-iterations") && i + 1 < argc) max_iterations = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--correct-only")) correct_only = true;
    else files.push_back(argv[i]);
  }
  const std::string d = HXS_SHARED_DATA_DIR;
  if (files.empty())
    files = {d + "/hex/cinolib/ellipsoid.mesh", d + "/hex/huang2014_l1polycube/rod.vtk",
             d + "/hex/livesu2015_edgecone/bust_out.mesh", d + "/hex/pz_hexalab_copies/rockarm.vtk",
             d + "/hex/pz_hexalab_copies/bunny.vtk", d + "/hex/pz_hexalab_copies/joint.vtk",
             d + "/hex/gao2017_octree/bone_input_tri_hexa.vtk"};
  std::printf("%-26s %7s | %5s %5s %5s %5s | %5s %5s | %6s %6s %4s %9s | %6s %6s\n", "mesh", "hexes", "BC", "BC'", "AR",
              "cand", "corr", "graph", "minSJ", "avgSJ", "inv", "hausdorff", "corr s", "all s");
  for (const std::string& f : files) {
    const std::string name = f.substr(f.find_last_of('/') + 1).substr(0, 26);
    try {
      hxs::ReadOptions ro;
      ro.accept_hex_as_cell_type_10 = true;
      const hxs::HexMesh mesh = hxs::read_hex_mesh(f, ro).mesh;
      hxs::CorrectionOptions co;
      co.max_corrections = max_corrections;
      co.max_boundary_distance = max_distance;
      const auto t0 = std::chrono::steady_clock::now();
      const hxs::CorrectionResult c = hxs::correct_misalignments(mesh, co);
      const double correct_sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const int64_t before = c.corrections.empty() ? c.structure.base_complex.num_components() : c.corrections.front().components_before;
      const int64_t after = c.structure.base_complex.num_components();
      if (correct_only) {
        std::printf("%-26s %7lld | %5lld %5lld %5.2f %5lld | %5zu %5s |\n", name.c_str(),
                    static_cast<long long>(mesh.num_hexes()), static_cast<long long>(before), static_cast<long long>(after),
                    before ? static_cast<double>(before - after) / static_cast<double>(before) : 0.0,
                    static_cast<long long>(c.candidates), c.corrections.size(), "-");
        std::fflush(stdout);
        continue;
      }
      hxs::AlignOptions o;
      o.remesh.threads = threads;
      o.max_corrections = max_corrections;
      o.max_boundary_distance = max_distance;
      o.remesh.max_iterations = max_iterations;
      const hxs::AlignResult r = hxs::align_mesh(mesh, o);
      const auto& q = r.report.quality;
      const auto& p = r.report;
      std::printf("%-26s %7lld | %5lld %5lld %5.2f %5lld | %5lld %5s | %6.3f %6.3f %4lld %9.2e | %6.2f %6.2f\n", name.c_str(),
                  static_cast<long long>(mesh.num_hexes()), static_cast<long long>(p.components_before),
                  static_cast<long long>(p.components_after),
                  static_cast<double>(p.components_before - p.components_after) / static_cast<double>(p.components_before),
                  static_cast<long long>(p.candidates), static_cast<long long>(p.corrections),
                  p.singularity_graph_unchanged ? "same" : "DIFF", q.min_scaled_jacobian, q.avg_scaled_jacobian,
                  static_cast<long long>(q.inverted), q.hausdorff_relative, correct_sec, p.seconds);
    } catch (const hxs::Error& e) {
      std::printf("%-26s error: %s\n", name.c_str(), e.what());
    }
    std::fflush(stdout);
  }
  return 0;
}
