// SPDX-License-Identifier: BSD-3-Clause
// The cost of one study sample on a big mesh: the FEM eigenvalues of each application, timed
// one by one on one thread (CPU seconds), with the solvers' iteration counts, as the study
// evaluates them (FemEigenModel: built once from the mesh, then warm-started per sample) and,
// with "cold", as fem_eigenvalues() alone (the relative difference is printed). The samples
// are the first Have samples of an α = β = 1 dataset.
//   bench_fem_sample MESH [samples] [apps] [cold]
// BLOCK=b in the environment sets the LOBPCG block size (the samples' is chosen from it).
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "core/io/mesh_io.hpp"
#include "study/evaluate_samples.hpp"
#include "study/fem_eigen_model.hpp"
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
    const bool cold = argc > 4 && std::string(argv[4]) == "cold";
    std::vector<hxs::HexMesh> samples;
    hxs::DatasetOptions d;
    d.alpha = 1, d.beta = 1, d.threads = 1;
    double t = cpu_seconds();
    const hxs::PerturbedDataset ds = hxs::generate_perturbed_dataset(mesh, d);
    std::printf("dataset (alpha = beta = 1): %lld samples, %.1f s CPU\n", static_cast<long long>(ds.num_samples()),
                cpu_seconds() - t);
    for (int64_t s : ds.average_samples())
      if (static_cast<int>(samples.size()) < count) samples.push_back(ds.sample_mesh(s));
    std::vector<std::unique_ptr<hxs::FemEigenModel>> models;
    for (hxs::FemApplication app : apps) {
      t = cpu_seconds();
      hxs::FemEigenOptions fo;
      if (std::getenv("BLOCK")) fo.solver.block_size = std::atoi(std::getenv("BLOCK"));
      models.push_back(std::make_unique<hxs::FemEigenModel>(ds.reference_mesh(), app, fo));
      const hxs::FemEigenvalues& e = models.back()->reference();
      std::printf("  model %-10s %.3f s CPU (once per mesh)  min %.9e (%d it)  max %.9e (%d restarts)\n",
                  hxs::fem_application_name(app), cpu_seconds() - t, e.smallest, e.smallest_iterations, e.largest,
                  e.largest_iterations);
    }
    double total = 0;
    for (size_t s = 0; s < samples.size(); ++s) {
      double sample_total = 0;
      for (size_t a = 0; a < apps.size(); ++a) {
        t = cpu_seconds();
        const hxs::FemEigenvalues e = models[a]->eigenvalues(samples[s]);
        const double dt = cpu_seconds() - t;
        sample_total += dt;
        std::printf("  sample %zu %-10s %.3f s CPU  min %.9e (%d it)  max %.9e (%d restarts)\n", s,
                    hxs::fem_application_name(apps[a]), dt, e.smallest, e.smallest_iterations, e.largest,
                    e.largest_iterations);
        if (!cold) continue;
        t = cpu_seconds();
        const hxs::FemEigenvalues c = hxs::fem_eigenvalues(samples[s], apps[a]);
        std::printf("           cold %.3f s CPU  min %.9e (%d it)  max %.9e; relative difference min %.1e max %.1e\n",
                    cpu_seconds() - t, c.smallest, c.smallest_iterations, c.largest,
                    std::abs(e.smallest - c.smallest) / c.smallest, std::abs(e.largest - c.largest) / c.largest);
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
