// SPDX-License-Identifier: BSD-3-Clause
// The metric study end to end on one mesh, timed by phase: Algorithm 4 dataset, the samples'
// statistics and FEM eigenvalues, the analysis. Also prints the FEM convergence orders and the
// cube's eigenvalue errors against the analytic Neumann Laplacian spectrum.
//   bench_study [MESH|cube] [alpha] [beta] [apps] [threads] [OUT_DIR]
// "cube" is the dissertation's 216-hex cube (a 6×6×6 grid of the unit cube).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/io/mesh_io.hpp"
#include "fixtures/mesh_fixtures.hpp"
#include "study/evaluate_samples.hpp"
#include "study/fem_eigenvalues.hpp"
#include "study/hex_fem_operators.hpp"
#include "study/perturbed_dataset.hpp"
#include "study/study_analysis.hpp"
#include "study/write_study_outputs.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

hxs::HexMesh unit_grid(int n) {
  const hxs::HexMesh g = hxs::fixtures::grid(n, n, n);
  std::vector<double> xyz = g.coordinates();
  for (double& c : xyz) c /= n;
  return hxs::HexMesh(std::move(xyz), g.hexes());
}

void convergence_and_spectrum() {
  const double pi = 3.14159265358979323846;
  std::printf("cube Neumann Laplacian (consistent mass), smallest non-trivial eigenvalue vs pi^2:\n");
  hxs::FemEigenOptions o;
  o.mass = hxs::FemMass::Consistent;
  o.solver.tolerance = 1e-10;
  for (int n : {4, 6, 8, 12}) {
    const hxs::FemEigenvalues e = hxs::fem_eigenvalues(unit_grid(n), hxs::FemApplication::Poisson, o);
    std::printf("  n=%2d  lambda=%.10f  rel.error=%.3e  error/h^2=%.4f (pi^2/12=%.4f)\n", n, e.smallest,
                (e.smallest - pi * pi) / (pi * pi), (e.smallest - pi * pi) / (pi * pi) * n * n, pi * pi / 12);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "cube";
  hxs::DatasetOptions d;
  d.alpha = argc > 2 ? std::atoi(argv[2]) : 8;
  d.beta = argc > 3 ? std::atoi(argv[3]) : 8;
  hxs::SampleEvaluationOptions e;
  e.apps = hxs::parse_fem_applications(argc > 4 ? argv[4] : "elasticity,poisson,stokes");
  d.threads = e.threads = argc > 5 ? std::atoi(argv[5]) : 0;
  const std::string out = argc > 6 ? argv[6] : "";
  try {
    if (what == "cube") convergence_and_spectrum();
    const hxs::HexMesh mesh = what == "cube" ? hxs::fixtures::grid(6, 6, 6) : hxs::read_hex_mesh(what).mesh;
    std::printf("%s: %lld hexes, %lld vertices\n", what.c_str(), static_cast<long long>(mesh.num_hexes()),
                static_cast<long long>(mesh.num_vertices()));
    const auto t0 = Clock::now();
    const hxs::PerturbedDataset ds = hxs::generate_perturbed_dataset(mesh, d);
    const double t_dataset = since(t0);
    const std::vector<int64_t> have = ds.average_samples();
    std::printf("dataset: Hmin %lld (of %d), Have %lld, %.2f s\n", static_cast<long long>(ds.num_samples() - have.size()),
                11 * d.alpha, static_cast<long long>(have.size()), t_dataset);
    const auto t1 = Clock::now();
    hxs::StudyModel m;
    m.name = what;
    m.num_hexes = mesh.num_hexes();
    m.num_minimum_samples = ds.num_samples() - static_cast<int64_t>(have.size());
    m.num_samples = static_cast<int64_t>(have.size());
    m.values = hxs::evaluate_samples(ds, have, e);
    const double t_eval = since(t1);
    std::printf("evaluation (38 statistics + eigenvalues of %zu applications): %.2f s (%.1f ms per sample)\n", e.apps.size(),
                t_eval, 1e3 * t_eval / std::max<size_t>(1, have.size()));
    const auto t2 = Clock::now();
    const hxs::StudyAnalysis a = hxs::analyze_study({m}, e.apps, 8);
    if (!out.empty()) hxs::write_study_outputs(out, {m}, a, since(t0));
    std::printf("analysis and outputs: %.3f s; total %.2f s\n", since(t2), since(t0));
    for (const hxs::ApplicationFindings& f : a.findings)
      std::printf("  %-10s mean|r| Max.E.: avg %.3f ext %.3f | Min.E.: avg %.3f ext %.3f | all Max %.3f Min %.3f\n",
                  hxs::fem_application_name(f.app), f.max_average, f.max_extreme, f.min_average, f.min_extreme, f.max_all,
                  f.min_all);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "bench_study: %s\n", ex.what());
    return 1;
  }
  return 0;
}
