// SPDX-License-Identifier: BSD-3-Clause
// `hexstruct study MESH... --out DIR`: the metric study of dissertation ch. 7 on the user's
// meshes — Algorithm 4 datasets, the samples' 38 statistics and FEM eigenvalues, averaged
// correlation, Ward groups, rankings, written as CSV, SVG, report.md and summary.json. Under
// `mpirun -n K` the samples of each mesh are split over the ranks and gathered in rank order,
// so the results are the same bits as in one process.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "cli.hpp"
#include "study_ranks.hpp"

namespace cli {
namespace {

long parse_integer(const Args& args, const std::string& name, long fallback, long lo, long hi) {
  if (!args.has(name)) return fallback;
  const std::string v = args.get(name);
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < lo || n > hi)
    throw UsageError{"--" + name + " needs an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got '" + v + "'"};
  return n;
}

double parse_number(const Args& args, const std::string& name, double fallback) {
  if (!args.has(name)) return fallback;
  const std::string v = args.get(name);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') throw UsageError{"--" + name + " needs a number, got '" + v + "'"};
  return x;
}

// Progress: one updating line on a terminal, else a line per stage and quarter (logs stay short).
struct StudyProgress {
  bool quiet = false;
  bool terminal = false;
  std::string prefix, stage;
  int quarter = -1;
};

int32_t study_progress(double fraction, const char* stage, void* user_data) {
  auto* p = static_cast<StudyProgress*>(user_data);
  if (p->quiet) return 0;
  if (p->terminal) {
    std::fprintf(stderr, "\r\033[K%s%s %5.1f%%", p->prefix.c_str(), stage, 100.0 * fraction);
    std::fflush(stderr);
    return 0;
  }
  const int q = static_cast<int>(4 * fraction);
  if (p->stage != stage || q != p->quarter) {
    std::fprintf(stderr, "%s%s %3.0f%%\n", p->prefix.c_str(), stage, 100.0 * fraction);
    p->stage = stage, p->quarter = q;
  }
  return 0;
}

void end_progress_line(const StudyProgress& p) {
  if (!p.quiet && p.terminal) std::fprintf(stderr, "\r\033[K");
}

// Owns the C handles of one run.
struct Handles {
  hxs_study_t* study = nullptr;
  hxs_dataset_t* dataset = nullptr;
  ~Handles() {
    hxs_dataset_destroy(dataset);
    hxs_study_destroy(study);
  }
};

int run_study_ranked(const Args& args, const StudyRanks& ranks) {
  if (args.positional.empty()) throw UsageError{"study needs at least one mesh file"};
  if (!args.has("out") || args.get("out").empty()) throw UsageError{"study needs --out DIR"};
  const std::string out = args.get("out");
  const auto t0 = std::chrono::steady_clock::now();

  hxs_dataset_options dopt;
  hxs_dataset_options_init(&dopt);
  dopt.alpha = static_cast<int32_t>(parse_integer(args, "alpha", dopt.alpha, 1, 1000));
  dopt.beta = static_cast<int32_t>(parse_integer(args, "beta", dopt.beta, 0, 1000));
  dopt.seed = parse_integer(args, "seed", dopt.seed, -2147483647L, 2147483647L);
  dopt.noise = parse_number(args, "noise", dopt.noise);
  const std::string apps = args.get("apps", "elasticity,poisson,stokes");
  hxs_study_options sopt;
  hxs_study_options_init(&sopt);
  sopt.applications = apps.c_str();
  sopt.lame_lambda = parse_number(args, "lambda", sopt.lame_lambda);
  sopt.lame_mu = parse_number(args, "mu", sopt.lame_mu);
  // All local cores in one process; one thread per rank under MPI unless --threads says.
  const int32_t given_threads = threads_option(args);
  const int32_t threads = given_threads > 0 ? given_threads : ranks.size() > 1 ? 1 : 0;
  dopt.threads = sopt.threads = threads;
  const int32_t k = static_cast<int32_t>(parse_integer(args, "k", 8, 1, 1000));

  StudyProgress progress;
  progress.quiet = args.quiet || ranks.rank() != 0;
  progress.terminal = isatty(fileno(stderr)) != 0;
  dopt.progress = sopt.progress = study_progress;
  dopt.user_data = sopt.user_data = &progress;

  hxs_id columns = 0;
  check(hxs_study_num_columns(&sopt, &columns), "--apps " + apps);
  Handles h;
  check(hxs_study_create(k, &sopt, &h.study), "study options");
  if (ranks.rank() == 0) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw StatusFailure{HXS_ERROR_IO, "creating " + out + ": " + ec.message()};
  }
  hxs_id total_samples = 0;
  for (const std::string& path : args.positional) {
    MeshHandle mesh(read_mesh_or_throw(path, args));
    const std::string name = std::filesystem::path(path).stem().string();
    progress.prefix = name + ": ";
    hxs_dataset_destroy(h.dataset);
    h.dataset = nullptr;
    check(hxs_dataset_generate(mesh.get(), &dopt, &h.dataset), "dataset of " + path);
    hxs_id samples = 0, minimum = 0, hexes = 0;
    check(hxs_dataset_num_samples(h.dataset, &samples), "dataset counts");
    check(hxs_dataset_num_minimum_samples(h.dataset, &minimum), "dataset counts");
    check(hxs_mesh_num_hexes(mesh.get(), &hexes), "hex count");
    // The Have samples, split into contiguous blocks in rank order.
    const hxs_id have = samples - minimum;
    const hxs_id first = minimum + have * ranks.rank() / ranks.size();
    const hxs_id last = minimum + have * (ranks.rank() + 1) / ranks.size();
    std::vector<double> mine(static_cast<size_t>((last - first) * columns));
    hxs_id required = 0;
    check(hxs_dataset_evaluate(h.dataset, first, last - first, &sopt, mine.data(), static_cast<hxs_id>(mine.size()), &required),
          "evaluating the samples of " + path);
    const std::vector<double> all = ranks.gather(mine);
    end_progress_line(progress);
    if (ranks.rank() != 0) continue;
    check(hxs_study_add_model(h.study, name.c_str(), hexes, minimum, all.data(), static_cast<hxs_id>(all.size())),
          "adding " + path);
    if (args.has("write-dataset")) {
      const std::string file = out + "/" + name + ".hxsd";
      check(hxs_dataset_write(h.dataset, file.c_str()), "writing " + file);
    }
    total_samples += have;
    if (!args.quiet)
      std::cerr << "study: " << name << ": " << hexes << " hexes, Hmin " << minimum << ", Have " << have << " samples ("
                << ranks.describe() << ")\n";
  }
  if (ranks.rank() != 0) return kOk;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  check(hxs_study_write(h.study, out.c_str(), seconds), "writing the study into " + out);
  std::cout << "study: " << total_samples << " samples of " << args.positional.size() << " model(s), " << columns
            << " columns, " << k << " groups, " << seconds << " s\n  wrote " << out << "/summary.json, report.md, "
            << "correlation.svg, dendrogram.svg, parallel_coordinates_*.svg, ranking_*.svg and CSV tables\n";
  return kOk;
}

int run_study(const Args& args) {
  static StudyRanks ranks;  // MPI lives as long as the process
  try {
    return run_study_ranked(args, ranks);
  } catch (const StatusFailure& f) {
    const int code = report_failure(f.status, f.context);
    ranks.abort_all(code);
    return code;
  }
}

}  // namespace

extern const Command kStudyCommand = {
    "study",
    "metric study: perturbed datasets, correlation, Ward groups, FEM eigenvalues",
    "usage: hexstruct study MESH... --out DIR [--alpha 8] [--beta 8] [--seed 1]\n"
    "                       [--apps elasticity,poisson,stokes] [--k 8] [--noise 0.1]\n"
    "                       [--lambda 1] [--mu 1] [--write-dataset] [--threads N] [--quiet]\n"
    "       mpirun -n K hexstruct study MESH... --out DIR ...\n"
    "  The quality-metric study of the dissertation's ch. 7 on each MESH: Algorithm 4 makes\n"
    "  perturbed samples (alpha sub-ranges for each of 11 minimum statistics, then beta for each\n"
    "  of 10 average ones; never an inverted hex; --seed makes it reproducible); every sample gets\n"
    "  the 38 statistics of Table 3.1 and, per application, its largest and smallest non-trivial\n"
    "  FEM eigenvalue (trilinear hexes; elasticity with Lame --lambda/--mu, Poisson, Stokes). The\n"
    "  correlation matrices of the meshes are averaged, clustered by Ward into --k groups, and the\n"
    "  statistics ranked by |r| with each eigenvalue. DIR gets summary.json (samples, metrics,\n"
    "  correlation, clusters, rankings, findings, seconds), report.md (the dissertation's\n"
    "  findings checked, with numbers), CSV tables, SVG pictures (correlation.svg,\n"
    "  dendrogram.svg, parallel_coordinates_<mesh>.svg, ranking_<app>.svg) and with\n"
    "  --write-dataset each mesh's samples as one file <mesh>.hxsd. Uses all cores (--threads N\n"
    "  to limit); under mpirun the samples are split over the ranks (one thread each unless\n"
    "  --threads) and gathered in rank order: the same results as one process.\n",
    {"out", "alpha", "beta", "seed", "apps", "k", "noise", "lambda", "mu", "threads"},
    {"write-dataset"},
    run_study};

}  // namespace cli
