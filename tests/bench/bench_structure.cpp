// SPDX-License-Identifier: BSD-3-Clause
// Structure extraction time and memory.
//
//   bench_structure --json FILE... [--threads N] [--runs R]
//     one JSON object per line and file: file, hexes, threads, topology_ms, structure_ms
//     (reading excluded; median of R runs, default 5, each on a fresh copy of the mesh),
//     peak_bytes (the mesh plus the allocation peak while building topology and structure)
//     and the structure's counts.
//   bench_structure --pipeline FILE [--threads N]
//     the whole pipeline once: read, validate, structure, quality; per stage one JSON object
//     with wall and CPU seconds, the allocation peak and the process's peak RSS so far, and
//     progress lines on stderr.
//   bench_structure [--threads N] [max_hexes]   (default 10000000)
//     growing inputs as a table: pillowed block grids (few singularities, large components)
//     from ~1.7k hexes, and real meshes (octree-like bird, polycube rod, octree swivel) refined
//     2x2x2 up to max_hexes (the structure must not change), with the time ratio per doubling
//     of the input (2.00 = linear).
//
// Every allocation of this program is counted (operator new is replaced here, and the
// topology's large blocks go through aligned operator new), so peak bytes are exact.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <cstring>
#include <ctime>
#include <sys/resource.h>
#include <new>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "core/validate_mesh.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

// Allocation accounting for this program: current and peak bytes in use.
namespace {
std::atomic<size_t> g_in_use{0};
std::atomic<size_t> g_peak{0};
constexpr size_t kHeader = 16;

void note_allocation(size_t n) {
  const size_t now = g_in_use.fetch_add(n) + n;
  size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {}
}
void* counted_alloc(size_t n) {
  void* raw = std::malloc(n + kHeader);
  if (!raw) throw std::bad_alloc();
  *static_cast<size_t*>(raw) = n;
  note_allocation(n);
  return static_cast<char*>(raw) + kHeader;
}
void counted_free(void* p) noexcept {
  if (!p) return;
  void* raw = static_cast<char*>(p) - kHeader;
  g_in_use.fetch_sub(*static_cast<size_t*>(raw));
  std::free(raw);
}
// Aligned blocks keep their size in a header one alignment unit long.
void* counted_aligned_alloc(size_t n, std::align_val_t al) {
  const size_t a = std::max(static_cast<size_t>(al), kHeader);
  void* raw = std::aligned_alloc(a, (n + a + a - 1) / a * a);
  if (!raw) throw std::bad_alloc();
  *static_cast<size_t*>(raw) = n;
  note_allocation(n);
  return static_cast<char*>(raw) + a;
}
void counted_aligned_free(void* p, std::align_val_t al) noexcept {
  if (!p) return;
  const size_t a = std::max(static_cast<size_t>(al), kHeader);
  void* raw = static_cast<char*>(p) - a;
  g_in_use.fetch_sub(*static_cast<size_t*>(raw));
  std::free(raw);
}
}  // namespace

void* operator new(size_t n) { return counted_alloc(n); }
void* operator new[](size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, size_t) noexcept { counted_free(p); }
void operator delete[](void* p, size_t) noexcept { counted_free(p); }
void* operator new(size_t n, std::align_val_t a) { return counted_aligned_alloc(n, a); }
void* operator new[](size_t n, std::align_val_t a) { return counted_aligned_alloc(n, a); }
void operator delete(void* p, std::align_val_t a) noexcept { counted_aligned_free(p, a); }
void operator delete[](void* p, std::align_val_t a) noexcept { counted_aligned_free(p, a); }
void operator delete(void* p, size_t, std::align_val_t a) noexcept { counted_aligned_free(p, a); }
void operator delete[](void* p, size_t, std::align_val_t a) noexcept { counted_aligned_free(p, a); }

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of the whole process (all threads): on a shared machine this is steadier than
// the wall clock, which other people's jobs stretch.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Measurement {
  double topology_s = 0, structure_s = 0, topology_cpu_s = 0, structure_cpu_s = 0;
  size_t peak_bytes = 0, held_bytes = 0;
  hxs::Structure structure;
};

// Median times over `runs` runs, each on a fresh copy of the mesh (no cached topology).
Measurement measure(const hxs::HexMesh& source, int threads, int runs) {
  Measurement m;
  std::vector<double> topology, structure, topology_cpu, structure_cpu;
  hxs::StructureOptions options;
  options.threads = threads;
  for (int run = 0; run < runs; ++run) {
    hxs::HexMesh mesh(source.coordinates(), source.hexes());
    const size_t mesh_bytes =
        mesh.coordinates().capacity() * sizeof(double) + mesh.hexes().capacity() * sizeof(int64_t);
    const size_t before = g_in_use.load();
    g_peak.store(before);
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const hxs::HexTopology& t = mesh.topology(threads);
    topology.push_back(seconds_since(t0));
    const double c1 = cpu_seconds();
    const auto t1 = std::chrono::steady_clock::now();
    hxs::Structure s = hxs::extract_structure(mesh, options);
    structure.push_back(seconds_since(t1));
    structure_cpu.push_back(cpu_seconds() - c1);
    topology_cpu.push_back(c1 - c0);
    m.peak_bytes = std::max(m.peak_bytes, mesh_bytes + (g_peak.load() - before));
    m.held_bytes = mesh_bytes + t.memory_bytes() + s.memory_bytes();
    if (run + 1 == runs) m.structure = std::move(s);
  }
  m.topology_s = median(topology);
  m.structure_s = median(structure);
  m.topology_cpu_s = median(topology_cpu);
  m.structure_cpu_s = median(structure_cpu);
  return m;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    out += c;
  }
  return out + "\"";
}

int run_json(const std::vector<std::string>& files, int threads, int runs) {
  int failures = 0;
  for (const std::string& file : files) {
    try {
      hxs::ReadOptions read_options;
      read_options.accept_hex_as_cell_type_10 = true;
      const hxs::HexMesh mesh = hxs::read_hex_mesh(file, read_options).mesh;
      const Measurement m = measure(mesh, threads, runs);
      const hxs::BaseComplex& bc = m.structure.base_complex;
      std::printf("{\"file\": %s, \"hexes\": %lld, \"threads\": %d, \"runs\": %d, \"topology_ms\": %.3f, "
                  "\"structure_ms\": %.3f, \"topology_cpu_ms\": %.3f, \"structure_cpu_ms\": %.3f, \"peak_bytes\": %zu, \"held_bytes\": %zu, \"singular_edges\": %lld, "
                  "\"nodes\": %lld, \"edges\": %lld, \"patches\": %lld, \"components\": %lld}\n",
                  json_string(file).c_str(), static_cast<long long>(mesh.num_hexes()), threads, runs,
                  1e3 * m.topology_s, 1e3 * m.structure_s, 1e3 * m.topology_cpu_s, 1e3 * m.structure_cpu_s, m.peak_bytes, m.held_bytes,
                  static_cast<long long>(m.structure.singularity.num_edges()),
                  static_cast<long long>(bc.num_nodes()), static_cast<long long>(bc.num_edges()),
                  static_cast<long long>(bc.num_patches()), static_cast<long long>(bc.num_components()));
    } catch (const std::exception& e) {
      std::printf("{\"file\": %s, \"error\": %s}\n", json_string(file).c_str(), json_string(e.what()).c_str());
      ++failures;
    }
    std::fflush(stdout);
  }
  return failures == 0 ? 0 : 1;
}

size_t peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<size_t>(usage.ru_maxrss) * 1024;
}

// Prints "stage: NN%" on stderr when the percentage or the stage changes.
hxs::Progress printing_progress() {
  auto last = std::make_shared<std::pair<std::string, int>>("", -1);
  return hxs::Progress([last](double fraction, const char* stage) {
    const int percent = static_cast<int>(100 * fraction);
    if (last->first != stage || percent / 10 != last->second / 10) {
      std::fprintf(stderr, "  %s: %d%%\n", stage, percent);
      *last = {stage, percent};
    }
    return false;
  });
}

int run_pipeline(const std::string& file, int threads) {
  const auto t_all = std::chrono::steady_clock::now();
  auto stage = [&](const char* name, const std::function<std::string()>& work) {
    std::fprintf(stderr, "%s\n", name);
    g_peak.store(g_in_use.load());
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const std::string result = work();
    std::printf("{\"stage\": \"%s\", \"wall_s\": %.3f, \"cpu_s\": %.3f, \"alloc_peak_bytes\": %zu, "
                "\"peak_rss_bytes\": %zu%s}\n",
                name, seconds_since(t0), cpu_seconds() - c0, g_peak.load(), peak_rss_bytes(), result.c_str());
    std::fflush(stdout);
  };
  hxs::HexMesh mesh;
  stage("read", [&] {
    hxs::ReadOptions options;
    options.accept_hex_as_cell_type_10 = true;
    mesh = hxs::read_hex_mesh(file, options).mesh;
    return ", \"hexes\": " + std::to_string(mesh.num_hexes()) + ", \"vertices\": " + std::to_string(mesh.num_vertices());
  });
  stage("validate", [&] {
    const hxs::ValidationReport r = hxs::validate_mesh(mesh);
    return std::string(", \"valid\": ") + (r.valid() ? "true" : "false");
  });
  stage("structure", [&] {
    hxs::StructureOptions options;
    options.threads = threads;
    options.progress = printing_progress();
    const hxs::Structure s = hxs::extract_structure(mesh, options);
    return ", \"components\": " + std::to_string(s.base_complex.num_components()) +
           ", \"singular_edges\": " + std::to_string(s.singularity.num_edges());
  });
  stage("quality", [&] {
    hxs::QualityOptions options;
    options.threads = threads;
    options.progress = printing_progress();
    const hxs::QualityReport q = hxs::evaluate_mesh_quality(mesh, options);
    (void)q;
    return std::string();
  });
  std::printf("{\"stage\": \"total\", \"wall_s\": %.3f, \"peak_rss_bytes\": %zu}\n", seconds_since(t_all),
              peak_rss_bytes());
  return 0;
}

struct Row {
  double hexes = 0, seconds = 0;
};

Row table_row(const std::string& name, const hxs::HexMesh& source, const Row& previous, int threads) {
  const int runs = source.num_hexes() > 2000000 ? 1 : source.num_hexes() > 200000 ? 3 : 5;
  const Measurement m = measure(source, threads, runs);
  const double total = m.topology_s + m.structure_s;
  const double hexes = static_cast<double>(source.num_hexes());
  double per_doubling = 0;
  if (previous.hexes > 0 && hexes > previous.hexes)
    per_doubling = std::pow(total / previous.seconds, 1.0 / std::log2(hexes / previous.hexes));
  std::printf("%-24s %9.0f %7.3f %7.3f %7.3f %7.3f %7.2f %6.0f %6.0f %5lld %6lld %5.2f\n", name.c_str(), hexes,
              m.topology_s, m.structure_s, total, m.topology_cpu_s + m.structure_cpu_s, hexes / total / 1e6, static_cast<double>(m.held_bytes) / hexes,
              static_cast<double>(m.peak_bytes) / hexes,
              static_cast<long long>(m.structure.base_complex.num_components()),
              static_cast<long long>(m.structure.base_complex.num_patches()), per_doubling);
  std::fflush(stdout);
  return {hexes, total};
}

int run_table(double max_hexes, int threads) {
  std::printf("threads %d; topo/str s: topology build / structure extraction (median of 1-5 runs); Mhex/s: hexes\n"
              "per second for both; cpu s: CPU time of both, all threads; B/hex: mesh + topology + structure as held; peakB/h: the mesh plus the\n"
              "allocation peak of both; x/dbl: time ratio per doubling of the input (2.00 = linear)\n\n",
              threads);
  std::printf("%-24s %9s %7s %7s %7s %7s %7s %6s %6s %5s %6s %5s\n", "input", "hexes", "topo s", "str s", "total",
              "cpu s", "Mhex/s", "B/hex", "peakB/h", "comps", "patch", "x/dbl");
  Row previous;
  for (int k : {4, 5, 6, 8, 10, 13, 16, 20, 25, 32, 40, 50, 64, 72}) {
    if (27.0 * k * k * k > max_hexes) break;
    const hxs::HexMesh mesh = hxs::fixtures::pillowed_grid(k);
    previous = table_row("pillowed grid k=" + std::to_string(k), mesh, previous, threads);
  }
  for (const char* file : {"/hex/xu2019_weighted_ranking_simplified/octree__bird_input_tri_hexa_simplified_opt.vtk",
                           "/hex/huang2014_l1polycube/rod.vtk", "/hex/gao2019_octree/swivel2_7494.mesh"}) {
    std::printf("\n");
    hxs::HexMesh mesh = hxs::read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + file).mesh;
    const std::string stem = std::string(file).substr(std::string(file).find_last_of('/') + 1, 14);
    previous = Row{};
    for (int level = 0; mesh.num_hexes() <= max_hexes; ++level) {
      previous = table_row(stem + " x8^" + std::to_string(level), mesh, previous, threads);
      if (8.0 * static_cast<double>(mesh.num_hexes()) > max_hexes) break;
      mesh = hxs::fixtures::refine(mesh);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  std::string pipeline;
  int threads = 0, runs = 5;
  double max_hexes = 1e7;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--pipeline" && i + 1 < argc) {
      pipeline = argv[++i];
    } else if ((a == "--threads" || a == "--runs") && i + 1 < argc) {
      (a == "--threads" ? threads : runs) = std::atoi(argv[++i]);
    } else if (!json && std::atof(a.c_str()) > 0) {
      max_hexes = std::atof(a.c_str());
    } else if (json) {
      files.push_back(a);
    } else {
      std::fprintf(stderr, "usage: bench_structure --json FILE... [--threads N] [--runs R]\n"
                           "       bench_structure --pipeline FILE [--threads N]\n"
                           "       bench_structure [--threads N] [max_hexes]\n");
      return 2;
    }
  }
  if (runs < 1) runs = 1;
  if (!pipeline.empty()) return run_pipeline(pipeline, threads);
  if (json) return run_json(files, threads, runs);
  return run_table(max_hexes, threads);
}
