// SPDX-License-Identifier: BSD-3-Clause
// Topology build time and memory on growing grids: shows linear scaling and the 1M-hex time.
// Usage: bench_topology [max_n | MESH_FILE]   (grids n^3 for n = 25, 50, 100 by default; a
// file is read, then its topology built 20 times and the best time printed)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/hex_mesh.hpp"
#include "core/hex_topology.hpp"
#include "core/io/mesh_io.hpp"
#include "core/validate_mesh.hpp"
#include "fixtures/mesh_fixtures.hpp"

int main(int argc, char** argv) {
  if (argc > 1 && std::atoi(argv[1]) == 0) {
    const hxs::HexMesh mesh = hxs::read_hex_mesh(argv[1]).mesh;
    double best = 1e30;
    for (int run = 0; run < 20; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const hxs::HexTopology topology(mesh);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("%s: %lld hexes, topology best of 20 %.4f s, %.2f M hexes/s\n", argv[1],
                static_cast<long long>(mesh.num_hexes()), best, static_cast<double>(mesh.num_hexes()) / best / 1e6);
    return 0;
  }
  const int max_n = argc > 1 ? std::atoi(argv[1]) : 100;
  std::printf("%10s %12s %12s %14s %12s %14s\n", "hexes", "topology s", "Mhex/s", "bytes/hex", "validate s",
              "t / t(prev)");
  double previous = 0.0;
  for (int n = 25; n <= max_n; n *= 2) {
    const hxs::HexMesh mesh = hxs::fixtures::grid(n, n, n, 0.2);
    const auto t0 = std::chrono::steady_clock::now();
    const hxs::HexTopology topology(mesh);
    const auto t1 = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    const auto report = hxs::validate_mesh(mesh);
    const auto t2 = std::chrono::steady_clock::now();
    const double hexes = static_cast<double>(mesh.num_hexes());
    std::printf("%10.0f %12.3f %12.2f %14.1f %12.3f %14.2f%s\n", hexes, seconds, hexes / seconds / 1e6,
                static_cast<double>(topology.memory_bytes()) / hexes, std::chrono::duration<double>(t2 - t1).count(),
                previous > 0 ? seconds / previous : 0.0, report.valid() ? "" : "  (invalid!)");
    previous = seconds;
  }
  std::printf("(each row has 8x the hexes of the previous one: a ratio near 8 is linear)\n");
  return 0;
}
