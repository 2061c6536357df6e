// SPDX-License-Identifier: BSD-3-Clause
#include "quality/evaluate_per_hex_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

#include "core/huge_page_allocator.hpp"
#include "quality/hex_metric_kernel.hpp"
#include "quality/metric_scale.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {

void evaluate_per_hex_metrics(const HexMesh& mesh, const std::vector<HexMetric>& metrics, const QualityOptions& options,
                              double* out) {
  const int64_t n = mesh.num_hexes();
  if (n == 0 || metrics.empty()) return;
  for (HexMetric m : metrics) hex_metric_info(m);  // rejects unknown metrics before any work
  auto is_size = [](HexMetric m) {
    return m == HexMetric::RelativeSizeSquared || m == HexMetric::ShapeAndSize || m == HexMetric::ShearAndSize;
  };
  const bool sized = std::any_of(metrics.begin(), metrics.end(), is_size);
  const bool need_mean = sized && !options.reference_volume;
  const size_t un = static_cast<size_t>(n);

  // One read of the corners. The size metrics need the mean volume, known only after the pass
  // when it is not given: then the pass keeps what they need (per hex: volume, corner-Jacobian
  // sum, shape, shear) and a light second pass finishes them.
  std::unique_ptr<double, std::function<void(double*)>> kept;
  double *volume = nullptr, *det_sum = nullptr, *shape = nullptr, *shear = nullptr;
  if (need_mean) {
    const size_t bytes = 4 * un * sizeof(double);
    kept = {static_cast<double*>(allocate_large_block(bytes)), [bytes](double* p) { free_large_block(p, bytes); }};
    volume = kept.get(), det_sum = volume + un, shape = volume + 2 * un, shear = volume + 3 * un;
  }
  const int exponent = metric_scale_exponent(mesh);  // 0 for ordinary meshes (metric_scale.hpp)
  const double given_detw =
      verdict_reference_determinant(std::ldexp(options.reference_volume.value_or(0.0), 3 * exponent));
  const Progress pass1 = options.progress.slice(0.0, need_mean ? 0.95 : 1.0);
  const Progress pass2 = options.progress.slice(0.95, 1.0);
  const int64_t chunks = (n + kQualityChunkHexes - 1) / kQualityChunkHexes;
  parallel_chunks(chunks, options.threads, pass1, "hex metrics", [&](int64_t chunk) {
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    HexCornerBlock block;
    HexValueBlock result;
    for (int64_t first = chunk * kQualityChunkHexes; first < end; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<int64_t>(kHexBlockLanes, end - first));
      gather_hex_block(mesh, first, count, block);
      if (exponent != 0) scale_hex_block(block, exponent);
      evaluate_hex_block(block, given_detw, result);
      if (need_mean)  // the reference's volumes stay scaled
        for (int l = 0; l < count; ++l)
          volume[static_cast<size_t>(first + l)] = result.value[static_cast<int>(HexMetric::Volume)][l];
      unscale_hex_block(result, exponent);
      for (size_t k = 0; k < metrics.size(); ++k) {
        if (need_mean && is_size(metrics[k])) continue;  // finished below
        const double* v = result.value[static_cast<int>(metrics[k])];
        double* o = out + static_cast<int64_t>(k) * n + first;
        for (int l = 0; l < count; ++l) o[l] = v[l];
      }
      if (!need_mean) continue;
      for (int l = 0; l < count; ++l) {
        const size_t h = static_cast<size_t>(first + l);
        det_sum[h] = result.det_sum[l];
        shape[h] = result.value[static_cast<int>(HexMetric::Shape)][l];
        shear[h] = result.value[static_cast<int>(HexMetric::Shear)][l];
      }
    }
  });
  if (!need_mean) return;

  double sum = 0;  // in hex order, as vtkMeshQuality sums
  for (size_t h = 0; h < un; ++h) sum += volume[h];
  const double detw = verdict_reference_determinant(sum / static_cast<double>(n));
  parallel_chunks(chunks, options.threads, pass2, "size metrics", [&](int64_t chunk) {
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    for (int64_t h = chunk * kQualityChunkHexes; h < end; ++h) {
      const size_t i = static_cast<size_t>(h);
      const double size = verdict_relative_size_squared(det_sum[i], detw);
      for (size_t k = 0; k < metrics.size(); ++k) {
        double* o = out + static_cast<int64_t>(k) * n + h;
        if (metrics[k] == HexMetric::RelativeSizeSquared) *o = size;
        if (metrics[k] == HexMetric::ShapeAndSize) *o = verdict_clamp(size * shape[i]);
        if (metrics[k] == HexMetric::ShearAndSize) *o = verdict_clamp(shear[i] * size);
      }
    }
  });
}

std::vector<double> evaluate_per_hex_metrics(const HexMesh& mesh, const std::vector<HexMetric>& metrics,
                                             const QualityOptions& options) {
  std::vector<double> out(metrics.size() * static_cast<size_t>(mesh.num_hexes()));
  evaluate_per_hex_metrics(mesh, metrics, options, out.data());
  return out;
}

}  // namespace hxs
