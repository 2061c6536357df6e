// SPDX-License-Identifier: BSD-3-Clause
// Structure extraction time and memory on growing inputs: pillowed block grids (few
// singularities, large components) from ~10k to ~1.3M hexes, and real meshes (octree-like bird,
// polycube rod) refined 2x2x2 up to ~1.9M hexes (the structure must not change). Prints
// hexes/s for topology + structure (file reading excluded), bytes/hex for mesh + topology +
// structure (as held, and at the extraction's allocation peak; the topology's own large blocks
// bypass operator new, so its held size is taken from HexTopology::memory_bytes()), and the
// time ratio per doubling of the input (2.0 = linear). Refined meshes are renumbered by first
// use, as files usually are.
// Usage: bench_structure [max_hexes]   (default 2000000)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "fixtures/structure_fixtures.hpp"
#include "structure/extract_structure.hpp"

// Allocation accounting for this program: current and peak bytes in use.
namespace {
std::atomic<size_t> g_in_use{0};
std::atomic<size_t> g_peak{0};
constexpr size_t kHeader = 16;

void* counted_alloc(size_t n) {
  void* raw = std::malloc(n + kHeader);
  if (!raw) throw std::bad_alloc();
  *static_cast<size_t*>(raw) = n;
  const size_t now = g_in_use.fetch_add(n) + n;
  size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {}
  return static_cast<char*>(raw) + kHeader;
}
void counted_free(void* p) noexcept {
  if (!p) return;
  void* raw = static_cast<char*>(p) - kHeader;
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

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Row {
  double hexes = 0, seconds = 0;
};

Row measure(const char* name, const hxs::HexMesh& source, const Row& previous) {
  // The best of a few runs (the machine is shared); each run starts from a fresh mesh.
  const int runs = source.num_hexes() > 500000 ? 2 : 3;
  double t_topology = 1e30, t_structure = 1e30;
  size_t held = 0, structure_bytes = 0, structure_peak = 0;
  int64_t components = 0, patches = 0;
  for (int run = 0; run < runs; ++run) {
    hxs::HexMesh mesh(source.coordinates(), source.hexes());  // no cached topology
    const size_t mesh_bytes =
        mesh.coordinates().capacity() * sizeof(double) + mesh.hexes().capacity() * sizeof(int64_t);
    const auto t0 = std::chrono::steady_clock::now();
    const hxs::HexTopology& topology = mesh.topology();
    t_topology = std::min(t_topology, seconds_since(t0));
    // The structure's own allocations: what it holds after, and its transient peak.
    const size_t before = g_in_use.load();
    g_peak.store(before);
    const auto t1 = std::chrono::steady_clock::now();
    const hxs::Structure s = hxs::extract_structure(mesh);
    t_structure = std::min(t_structure, seconds_since(t1));
    structure_peak = g_peak.load() - before;
    structure_bytes = s.memory_bytes();
    held = mesh_bytes + topology.memory_bytes() + structure_bytes;
    components = s.base_complex.num_components();
    patches = s.base_complex.num_patches();
  }
  const double total = t_topology + t_structure;
  const double hexes = static_cast<double>(source.num_hexes());
  double per_doubling = 0;
  if (previous.hexes > 0 && hexes > previous.hexes)
    per_doubling = std::pow(total / previous.seconds, 1.0 / std::log2(hexes / previous.hexes));
  std::printf("%-24s %8.0f %6.3f %6.3f %6.3f %7.2f %6.0f %6.0f %6.0f %6.0f %5lld %6lld %5.2f\n", name, hexes,
              t_topology, t_structure, total, hexes / total / 1e6, static_cast<double>(held) / hexes,
              static_cast<double>(structure_bytes) / hexes, static_cast<double>(structure_peak) / hexes,
              static_cast<double>(held - structure_bytes + structure_peak) / hexes, static_cast<long long>(components),
              static_cast<long long>(patches), per_doubling);
  std::fflush(stdout);
  return {hexes, total};
}

void header() {
  std::printf("%-24s %8s %6s %6s %6s %7s %6s %6s %6s %6s %5s %6s %5s\n", "input", "hexes", "topo s", "str s", "total",
              "Mhex/s", "B/hex", "strB/h", "strpk", "peakB/h", "comps", "patch", "x/dbl");
}

}  // namespace

int main(int argc, char** argv) {
  const double max_hexes = argc > 1 ? std::atof(argv[1]) : 2e6;
  std::printf("topo/str s: topology build / structure extraction (best of 2-3 runs); Mhex/s: hexes per second\n"
              "for both; B/hex: mesh + topology + structure as held; strB/h: the structure alone; strpk: the\n"
              "extraction's allocation peak; peakB/h: mesh + topology + that peak; x/dbl: time ratio per\n"
              "doubling of the input (2.00 = linear)\n\n");
  header();
  Row previous;
  for (int k : {7, 9, 11, 14, 18, 22, 28, 35}) {
    if (27.0 * k * k * k > max_hexes) break;
    const hxs::HexMesh mesh = hxs::fixtures::pillowed_grid(k);
    previous = measure(("pillowed grid k=" + std::to_string(k)).c_str(), mesh, previous);
  }
  for (const char* file : {"/hex/xu2019_weighted_ranking_simplified/octree__bird_input_tri_hexa_simplified_opt.vtk",
                           "/hex/huang2014_l1polycube/rod.vtk", "/hex/gao2019_octree/swivel2_7494.mesh"}) {
    std::printf("\n");
    hxs::HexMesh mesh = hxs::read_hex_mesh(std::string(HXS_SHARED_DATA_DIR) + file).mesh;
    const std::string stem = std::string(file).substr(std::string(file).find_last_of('/') + 1, 14);
    previous = Row{};
    for (int level = 0; mesh.num_hexes() <= max_hexes; ++level) {
      previous = measure((stem + " x8^" + std::to_string(level)).c_str(), mesh, previous);
      if (8.0 * static_cast<double>(mesh.num_hexes()) > max_hexes) break;
      mesh = hxs::fixtures::refine(mesh);
    }
  }
  return 0;
}
