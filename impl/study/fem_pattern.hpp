// SPDX-License-Identifier: BSD-3-Clause
// The sparsity pattern of a vertex-based FEM matrix over a fixed hex connectivity, with the
// position of every element-matrix entry in the matrix's value array. The study's samples
// share one connectivity, so the pattern is built once per model and each sample's matrix is
// assembled by adding element matrices into a copy of it: no triplet list, sort or merge per
// sample (those were a third of the elasticity time on big_buddy.mesh).
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <vector>

namespace hxs {

class FemPattern {
 public:
  using Matrix = Eigen::SparseMatrix<double>;

  /// `hexes`: #hexes × 8 vertex ids in [0, num_vertices); `components` dofs per vertex, dof
  /// components·v + c. The pattern couples every two dofs of vertices sharing a hex.
  FemPattern(const std::vector<int64_t>& hexes, int64_t num_vertices, int components);

  int components() const { return components_; }
  int64_t num_hexes() const { return num_hexes_; }
  const std::vector<int64_t>& hexes() const { return hexes_; }

  /// Σ_h element(h): `element(h)` returns the (8c × 8c) element matrix of hex h, local dof
  /// c·a + i for corner a, component i (a fixed-size column-major Eigen matrix).
  template <class Element>
  Matrix assemble(const Element& element) const {
    Matrix m = zero_;
    double* values = m.valuePtr();
    const int64_t n = 8 * components_;
    for (int64_t h = 0; h < num_hexes_; ++h) {
      const auto ke = element(h);
      const int32_t* slot = slots_.data() + h * n * n;
      const double* k = ke.data();
      for (int64_t i = 0; i < n * n; ++i) values[slot[i]] += k[i];
    }
    return m;
  }

 private:
  int components_ = 1;
  int64_t num_hexes_ = 0;
  std::vector<int64_t> hexes_;
  Matrix zero_;                 // the pattern, compressed, every value 0
  std::vector<int32_t> slots_;  // #hexes × (8c)²: value index of local entry (i, j), column-major
};

}  // namespace hxs
