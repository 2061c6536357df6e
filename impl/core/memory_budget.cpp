// SPDX-License-Identifier: BSD-3-Clause
#include "core/memory_budget.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace hxs {
namespace {

std::string mebibytes(double bytes) {
  const double mib = bytes / (1024.0 * 1024.0);
  return std::to_string(static_cast<long long>(std::ceil(mib))) + " MiB";
}

double d(int64_t n) { return n > 0 ? static_cast<double>(n) : 0.0; }

}  // namespace

void MemoryBudget::require(double bytes, const char* what) const {
  if (limit_ == 0 || !(bytes > static_cast<double>(limit_))) return;
  throw Error(ErrorCode::OutOfMemory, std::string(what) + " needs about " + mebibytes(bytes) +
                                          ", more than the memory limit of " + mebibytes(static_cast<double>(limit_)) +
                                          " (memory_limit_bytes = " + std::to_string(limit_) + ")");
}

// The per-element constants are upper bounds of the peak resident memory over the input's own,
// measured with /usr/bin/time -f %M on `hexstruct` runs: structure of a 60^3 grid (216,000
// hexes) +52 MB over reading it (240 B/hex; 700 allows for meshes with many components),
// optimize of ellipsoid.mesh (6,816 hexes) +11 MB (1.6 kB/hex; the formula gives 14.6 MB).
double MemoryEstimate::structure(int64_t vertices, int64_t hexes) { return 700.0 * d(hexes) + 64.0 * d(vertices); }

double MemoryEstimate::quality(int64_t hexes, int64_t per_hex_values) { return 32.0 * d(hexes) + 8.0 * d(per_hex_values); }

double MemoryEstimate::optimize(int64_t vertices, int64_t hexes) { return 1500.0 * d(hexes) + 600.0 * d(vertices); }

double MemoryEstimate::remesh(int64_t vertices, int64_t hexes, int64_t target_hexes) {
  const double target = target_hexes > 0 ? d(target_hexes) : d(hexes);
  return structure(vertices, hexes) + 2500.0 * target;  // the re-sampled mesh, optimised
}

double MemoryEstimate::simplify_working(int64_t vertices, int64_t hexes, int64_t target_hexes) {
  return remesh(vertices, hexes, target_hexes);
}

// 8 ids per hex and about one vertex per hex (24 B of coordinates, 5 B of constraints).
double MemoryEstimate::simplify_state(int64_t hexes) { return 100.0 * d(hexes); }

double MemoryEstimate::dataset(int64_t vertices, int64_t hexes, int64_t samples) {
  return 24.0 * d(vertices) * (d(samples) + 4.0) + 200.0 * d(hexes);
}

double MemoryEstimate::fem(int64_t vertices, int64_t hexes, int dofs_per_vertex) {
  // A sparse matrix of 27 neighbours per vertex and dofs^2 entries each, a factor of a few
  // times that, and a few dozen solver vectors.
  const double dofs = d(vertices) * dofs_per_vertex;
  return 27.0 * 12.0 * dofs * dofs_per_vertex * 6.0 + 400.0 * dofs + 100.0 * d(hexes);
}

double MemoryEstimate::generate(double tets, double hexes) {
  return 600.0 * (tets > 0 ? tets : 0) + 2000.0 * (hexes > 0 ? hexes : 0);
}

}  // namespace hxs
