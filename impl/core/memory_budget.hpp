// SPDX-License-Identifier: BSD-3-Clause
// An optional memory budget for one long operation (the memory_limit_bytes of its options):
// the operation estimates its peak working memory from the input's counts and its options
// before the large allocations, and a request over the budget fails cleanly with
// Error(OutOfMemory) saying how much it would need. The estimates are upper-bound formulas
// calibrated by measuring peak resident memory (the measurements are in memory_budget.cpp;
// tests/robustness/cancellation_test.cpp checks every long operation honours its limit).
// Memory the caller already holds (the input mesh, a topology cached in it) is not counted.
#pragma once
#include <cstdint>

namespace hxs {

class MemoryBudget {
 public:
  /// limit_bytes 0: no limit.
  explicit MemoryBudget(uint64_t limit_bytes = 0) : limit_(limit_bytes) {}
  uint64_t limit_bytes() const { return limit_; }
  /// Throws Error(OutOfMemory, "<what> needs about N MiB, more than the memory limit of M MiB
  /// (memory_limit_bytes)") when `bytes` exceeds the limit.
  void require(double bytes, const char* what) const;

 private:
  uint64_t limit_;
};

/// Peak working memory estimates (bytes) of the long operations, from counts.
struct MemoryEstimate {
  /// Topology (when not yet built), vertex-edge incidences and the structure of a mesh.
  static double structure(int64_t vertices, int64_t hexes);
  /// The quality pass: 32 bytes per hex kept for the size metrics, plus `per_hex_values`
  /// doubles returned by a per-hex copy.
  static double quality(int64_t hexes, int64_t per_hex_values);
  /// Validation, surface model and optimiser state of optimize_mesh().
  static double optimize(int64_t vertices, int64_t hexes);
  /// remesh(): the input's structure, then the re-sampled mesh of about `target_hexes` hexes
  /// and its optimisation.
  static double remesh(int64_t vertices, int64_t hexes, int64_t target_hexes);
  /// simplify_mesh()'s working set without its stored sequence: remesh()'s (one re-laid state and
  /// its optimisation at about `target_hexes` hexes; not calibrated on its own).
  static double simplify_working(int64_t vertices, int64_t hexes, int64_t target_hexes);
  /// One stored state of simplify's sequence of about `hexes` hexes (mesh and constraints).
  static double simplify_state(int64_t hexes);
  /// A perturbed dataset of `samples` samples (each a copy of the coordinates).
  static double dataset(int64_t vertices, int64_t hexes, int64_t samples);
  /// FEM eigenvalues of one application with `dofs_per_vertex` unknowns per vertex.
  static double fem(int64_t vertices, int64_t hexes, int dofs_per_vertex);
  /// Sweep generation: the tet mesh of about `tets` tets and the hex mesh of `hexes` hexes.
  static double generate(double tets, double hexes);
};

}  // namespace hxs
