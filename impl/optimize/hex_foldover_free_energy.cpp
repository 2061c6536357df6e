// SPDX-License-Identifier: BSD-3-Clause
#include "optimize/hex_foldover_free_energy.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/hex_reference.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {
namespace {

constexpr int64_t kHexChunk = 2048;
constexpr int64_t kVertexChunk = 4096;

}  // namespace

double regularised_determinant(double det, double eps) {
  const double r = std::sqrt(eps * eps + det * det);
  return det > 0 ? 0.5 * (det + r) : 0.5 * eps * eps / (r - det);
}

double inverse_cube_root(double x) {
  if (!(x >= 1e-300 && x <= 1e300)) return 1.0 / std::cbrt(x);
  // log2(y) = −log2(x)/3 on the bit pattern (exponent and mantissa read as one fixed-point
  // log2): within about 6 % of x^(-1/3).
  uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  constexpr uint64_t kThirdOfBias = 0x5540000000000000ull;  // 4/3 · 1023 · 2^52
  bits = kThirdOfBias - bits / 3;
  double y;
  std::memcpy(&y, &bits, sizeof y);
  // Newton on y⁻³ = x: relative error e → −2e²; five steps reach a few ulp (measured: at most
  // 8e-16 relative over 1e-300…1e300, four leave 2e-13).
  for (int k = 0; k < 5; ++k) y = y * (4.0 - x * y * y * y) * (1.0 / 3.0);
  return y;
}

HexFoldoverFreeEnergy::HexFoldoverFreeEnergy(const std::vector<int64_t>& hexes, int64_t num_vertices,
                                             std::vector<double> hex_size, double theta, int threads)
    : hexes_(hexes), num_vertices_(num_vertices), size_(std::move(hex_size)), theta_(theta), threads_(threads) {
  const int64_t nh = static_cast<int64_t>(size_.size());
  incidence_offsets_.assign(static_cast<size_t>(num_vertices + 1), 0);
  for (int64_t k = 0; k < 8 * nh; ++k) ++incidence_offsets_[static_cast<size_t>(hexes_[k] + 1)];
  for (int64_t v = 0; v < num_vertices; ++v) incidence_offsets_[v + 1] += incidence_offsets_[v];
  incidence_.resize(static_cast<size_t>(8 * nh));
  std::vector<int64_t> fill(incidence_offsets_.begin(), incidence_offsets_.end() - 1);
  for (int64_t k = 0; k < 8 * nh; ++k) incidence_[static_cast<size_t>(fill[hexes_[k]]++)] = k;
  hex_gradient_.assign(static_cast<size_t>(24 * nh), 0.0);
}

HexFoldoverFreeEnergy::Value HexFoldoverFreeEnergy::evaluate(const std::vector<double>& x, double eps,
                                                             std::vector<double>* gradient) const {
  const int64_t nh = num_hexes();
  const int64_t chunks = (nh + kHexChunk - 1) / kHexChunk;
  struct ChunkValue {
    double energy = 0, min_det = std::numeric_limits<double>::infinity();
    int64_t inverted = 0;
  };
  std::vector<ChunkValue> partial(static_cast<size_t>(chunks));
  const double theta = theta_;
  parallel_chunks(chunks, threads_, Progress(), "energy", [&](int64_t chunk) {
    ChunkValue cv;
    for (int64_t h = chunk * kHexChunk; h < std::min(nh, (chunk + 1) * kHexChunk); ++h) {
      const int64_t* v = &hexes_[static_cast<size_t>(8 * h)];
      const double inv_h = 1.0 / size_[static_cast<size_t>(h)];
      double* gh = &hex_gradient_[static_cast<size_t>(24 * h)];
      if (gradient) std::fill(gh, gh + 24, 0.0);
      for (int c = 0; c < 8; ++c) {
        const auto& tri = hex_ref::kCornerTripod[c];
        const double* p = &x[static_cast<size_t>(3 * v[c])];
        double J[3][3];  // J[i] = column i = (x_tri[i] - x_c) / h
        for (int i = 0; i < 3; ++i) {
          const double* q = &x[static_cast<size_t>(3 * v[tri[i]])];
          for (int d = 0; d < 3; ++d) J[i][d] = (q[d] - p[d]) * inv_h;
        }
        // Cofactor columns: d det / d J[i] = J[i+1] × J[i+2].
        double K[3][3];
        for (int i = 0; i < 3; ++i) {
          const double* a = J[(i + 1) % 3];
          const double* b = J[(i + 2) % 3];
          K[i][0] = a[1] * b[2] - a[2] * b[1];
          K[i][1] = a[2] * b[0] - a[0] * b[2];
          K[i][2] = a[0] * b[1] - a[1] * b[0];
        }
        const double det = J[0][0] * K[0][0] + J[0][1] * K[0][1] + J[0][2] * K[0][2];
        cv.min_det = std::min(cv.min_det, det);
        cv.inverted += det <= 0;
        double frob = 0;
        for (int i = 0; i < 3; ++i)
          for (int d = 0; d < 3; ++d) frob += J[i][d] * J[i][d];
        const double c1 = regularised_determinant(det, eps);
        const double inv_c2 = inverse_cube_root(c1 * c1);  // χ^(-2/3)
        const double c3 = 0.5 + det / (2.0 * std::sqrt(eps * eps + det * det));  // χ'(D)
        const double shape = frob * inv_c2;
        const double volume = (1.0 + det * det) / c1;
        cv.energy += ((1.0 - theta) * shape + theta * volume) * 0.125;
        if (!gradient) continue;
        const double ks = (1.0 - theta) * 0.125;
        const double kv = theta * 0.125;
        const double cof_coeff = -ks * (2.0 * shape * c3) / (3.0 * c1) + kv * (2.0 * det - volume * c3) / c1;
        for (int i = 0; i < 3; ++i)
          for (int d = 0; d < 3; ++d) {
            const double g = (ks * 2.0 * inv_c2 * J[i][d] + cof_coeff * K[i][d]) * inv_h;
            gh[3 * tri[i] + d] += g;
            gh[3 * c + d] -= g;
          }
      }
    }
    partial[static_cast<size_t>(chunk)] = cv;
  });
  Value value;
  value.min_det = std::numeric_limits<double>::infinity();
  for (const ChunkValue& cv : partial) {
    value.energy += cv.energy;
    value.min_det = std::min(value.min_det, cv.min_det);
    value.inverted_corners += cv.inverted;
  }
  if (gradient) {
    gradient->assign(static_cast<size_t>(3 * num_vertices_), 0.0);
    const int64_t vchunks = (num_vertices_ + kVertexChunk - 1) / kVertexChunk;
    parallel_chunks(vchunks, threads_, Progress(), "gradient", [&](int64_t chunk) {
      for (int64_t vtx = chunk * kVertexChunk; vtx < std::min(num_vertices_, (chunk + 1) * kVertexChunk); ++vtx) {
        double g[3] = {0, 0, 0};
        for (int64_t k = incidence_offsets_[vtx]; k < incidence_offsets_[vtx + 1]; ++k) {
          const int64_t slot = incidence_[static_cast<size_t>(k)];  // 8·hex + corner
          const double* gh = &hex_gradient_[static_cast<size_t>(24 * (slot / 8) + 3 * (slot % 8))];
          g[0] += gh[0], g[1] += gh[1], g[2] += gh[2];
        }
        for (int d = 0; d < 3; ++d) (*gradient)[static_cast<size_t>(3 * vtx + d)] = g[d];
      }
    });
  }
  return value;
}

}  // namespace hxs
