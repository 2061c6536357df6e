// SPDX-License-Identifier: BSD-3-Clause
// The cost of one study sample on a big mesh: the FEM eigenvalues of each application, timed
// one by one on one thread (CPU seconds), with the solvers' iteration counts. The samples are
// the first Have samples of an α = β = 1 dataset (or the mesh itself with 0 samples).
//   bench_fem_sample MESH [samples] [apps]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "core/io/mesh_io.hpp"
#include "study/evaluate_samples.hpp"
#include "study/fem_eigenvalues.hpp"
#include "study/perturbed_dataset.hpp"

namespace {

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_fem_sample MESH [samples] [apps]\n");
    return 2;
  }
  const int count = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::vector<hxs::FemApplication> apps =
      hxs::parse_fem_applications(argc > 3 ? argv[3] : "elasticity,poisson,stokes");
  try {
    const hxs::HexMesh mesh = hxs::read_hex_mesh(argv[1]).mesh;
    std::printf("%s: %lld hexes, %lld vertices\n", argv[1], static_cast<long long>(mesh.num_hexes()),
                static_cast<long long>(mesh.num_vertices()));
    std::vector<hxs::HexMesh> samples;
    if (count > 0) {
      hxs::DatasetOptions d;
      d.alpha = 1, d.beta = 1, d.threads = 1;
      const double t = cpu_seconds();
      const hxs::PerturbedDataset ds = hxs::generate_perturbed_dataset(mesh, d);
      std::printf("dataset (alpha = beta = 1): %lld samples, %.1f s CPU\n", static_cast<long long>(ds.num_samples()),
                  cpu_seconds() - t);
      for (int64_t s : ds.average_samples())
        if (static_cast<int>(samples.size()) < count) samples.push_back(ds.sample_mesh(s));
    } else {
      samples.push_back(mesh);
    }
    double total = 0;
    for (size_t s = 0; s < samples.size(); ++s) {
      double sample_total = 0;
      for (hxs::FemApplication app : apps) {
        const double t = cpu_seconds();
        const hxs::FemEigenvalues e = hxs::fem_eigenvalues(samples[s], app);
        const double dt = cpu_seconds() - t;
        sample_total += dt;
        std::printf("  sample %zu %-10s %.3f s CPU  min %.9e (%d it)  max %.9e (%d restarts)\n", s,
                    hxs::fem_application_name(app), dt, e.smallest, e.smallest_iterations, e.largest,
                    e.largest_iterations);
      }
      std::printf("  sample %zu: %.2f s CPU\n", s, sample_total);
      total += sample_total;
    }
    std::printf("per sample: %.2f s CPU; 1,698 samples: %.2f h\n", total / samples.size(),
                total / samples.size() * 1698 / 3600);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "bench_fem_sample: %s\n", ex.what());
    return 1;
  }
  return 0;
}
