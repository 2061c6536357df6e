// SPDX-License-Identifier: BSD-3-Clause
// Untangling and quality optimisation on the published inputs of Livesu et al. 2015
// ("Practical hex-mesh optimization via edge-cone rectification", data/hex/livesu2015_edgecone:
// *_in.mesh inputs and their *_out.mesh optimised outputs, same connectivity): prints, per
// input, hexstruct's min/avg scaled Jacobian, inverted count, relative boundary distance and
// seconds beside the published output's min/avg scaled Jacobian and its boundary distance to
// the same input surface. Extra arguments: other meshes to optimise (no published peer).
// Usage: bench_optimize [--threads N] [--fix-boundary] [MESH...]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/mesh_io.hpp"
#include "optimize/optimize_mesh.hpp"
#include "quality/evaluate_per_hex_metrics.hpp"
#include "quality/hex_metric.hpp"

namespace {

void sj(const hxs::HexMesh& mesh, double& mn, double& avg) {
  const auto v = hxs::evaluate_per_hex_metrics(mesh, {hxs::HexMetric::ScaledJacobian});
  mn = 1e300;
  avg = 0;
  for (double x : v) mn = std::min(mn, x), avg += x;
  avg /= static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  hxs::OptimizeOptions options;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) options.threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--fix-boundary")) options.boundary = hxs::BoundaryMode::Fixed;
    else files.push_back(argv[i]);
  }
  const std::string dir = std::string(HXS_SHARED_DATA_DIR) + "/hex/livesu2015_edgecone/";
  const bool published = files.empty();
  if (published)
    for (const char* name : {"block", "block_stresstest", "bust", "cap", "dragon"}) files.push_back(dir + name);
  std::printf("%-22s %7s | %8s %8s %5s %9s %7s | %8s %8s %9s\n", "mesh", "hexes", "minSJ", "avgSJ", "inv", "hausdorff",
              "sec", "pub.min", "pub.avg", "pub.haus");
  for (const std::string& f : files) {
    const std::string in = published ? f + "_in.mesh" : f;
    const hxs::HexMesh mesh = hxs::read_hex_mesh(in).mesh;
    const auto t0 = std::chrono::steady_clock::now();
    const hxs::OptimizeResult r = hxs::optimize_mesh(mesh, options);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double pmin = 0, pavg = 0, phaus = 0;
    if (published) {
      const hxs::HexMesh out = hxs::read_hex_mesh(f + "_out.mesh").mesh;
      sj(out, pmin, pavg);
      hxs::SurfaceModelOptions so;
      so.detect_features = false;
      phaus = hxs::relative_boundary_distance(out, hxs::SurfaceModel::from_hex_boundary(mesh, so));
    }
    const std::string name = f.substr(f.find_last_of('/') + 1);
    std::printf("%-22s %7lld | %8.4f %8.4f %5lld %9.2e %7.2f | %8.4f %8.4f %9.2e\n", name.c_str(),
                static_cast<long long>(mesh.num_hexes()), r.report.min_scaled_jacobian, r.report.avg_scaled_jacobian,
                static_cast<long long>(r.report.inverted), r.report.hausdorff_relative, sec, pmin, pavg, phaus);
    std::fflush(stdout);
  }
  return 0;
}
