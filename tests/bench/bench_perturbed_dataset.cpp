// SPDX-License-Identifier: BSD-3-Clause
// Algorithm 4's dataset alone (no FEM), timed per target, with a hash of the samples so that
// two builds can be shown to write the same dataset:
//   bench_perturbed_dataset [MESH|cube] [alpha] [beta] [threads] [seed]
// Prints wall and CPU (user + sys of the process) seconds: on a shared machine the wall time
// is inflated by the load, the CPU time much less so.
#include <sys/resource.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "study/perturbed_dataset.hpp"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// FNV-1a over the bytes of the coordinates and the sample records.
uint64_t fingerprint(const hxs::PerturbedDataset& d) {
  uint64_t h = 1469598103934665603ull;
  auto add = [&](const void* p, size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  add(d.coordinates.data(), d.coordinates.size() * sizeof(double));
  for (const hxs::DatasetSample& s : d.samples) {
    const int64_t rec[4] = {static_cast<int64_t>(s.level), s.statistic, s.sub_range, s.parent};
    add(rec, sizeof rec);
  }
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "cube";
  hxs::DatasetOptions d;
  d.alpha = argc > 2 ? std::atoi(argv[2]) : 8;
  d.beta = argc > 3 ? std::atoi(argv[3]) : 8;
  d.threads = argc > 4 ? std::atoi(argv[4]) : 0;
  d.seed = argc > 5 ? std::strtoull(argv[5], nullptr, 10) : 1;
  try {
    const hxs::HexMesh mesh = what == "cube" ? hxs::fixtures::grid(6, 6, 6) : hxs::read_hex_mesh(what).mesh;
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const hxs::PerturbedDataset ds = hxs::generate_perturbed_dataset(mesh, d);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds() - c0;
    const int64_t have = static_cast<int64_t>(ds.average_samples().size()), hmin = ds.num_samples() - have;
    // Every controlled statistic gets its sub-ranges (unusable divisions are skipped early,
    // but counted: they are targets of the algorithm).
    const int64_t targets = 11 * static_cast<int64_t>(d.alpha) + hmin * 10 * d.beta;
    std::printf("%s: %lld hexes, alpha %d beta %d threads %d seed %llu\n", what.c_str(),
                static_cast<long long>(mesh.num_hexes()), d.alpha, d.beta, d.threads,
                static_cast<unsigned long long>(d.seed));
    std::printf("Hmin %lld of %d targets, Have %lld of %lld targets\n", static_cast<long long>(hmin), 11 * d.alpha,
                static_cast<long long>(have), static_cast<long long>(hmin * 10 * d.beta));
    std::printf("dataset %.3f s wall, %.3f s CPU; per target %.2f ms wall, %.2f ms CPU\n", wall, cpu,
                1e3 * wall / static_cast<double>(targets), 1e3 * cpu / static_cast<double>(targets));
    std::printf("fingerprint %016llx\n", static_cast<unsigned long long>(fingerprint(ds)));
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "bench_perturbed_dataset: %s\n", ex.what());
    return 1;
  }
  return 0;
}
