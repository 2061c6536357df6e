// SPDX-License-Identifier: BSD-3-Clause
#include "quality/evaluate_per_hex_metrics.hpp"

#include <algorithm>

#include "quality/hex_metric_kernel.hpp"
#include "quality/mean_hex_volume.hpp"
#include "quality/parallel_chunks.hpp"

namespace hxs {

void evaluate_per_hex_metrics(const HexMesh& mesh, const std::vector<HexMetric>& metrics, const QualityOptions& options,
                              double* out) {
  const int64_t n = mesh.num_hexes();
  if (n == 0 || metrics.empty()) return;
  for (HexMetric m : metrics) hex_metric_info(m);  // rejects unknown metrics before any work
  const bool sized = std::any_of(metrics.begin(), metrics.end(), [](HexMetric m) {
    return m == HexMetric::RelativeSizeSquared || m == HexMetric::ShapeAndSize || m == HexMetric::ShearAndSize;
  });
  const bool volume_pass = sized && !options.reference_volume;
  const Progress volumes = progress_range(options.progress, 0.0, 0.1);
  const Progress values = progress_range(options.progress, volume_pass ? 0.1 : 0.0, 1.0);
  const double reference = options.reference_volume ? *options.reference_volume
                           : volume_pass            ? mean_hex_volume(mesh, options.threads, volumes)
                                                    : 0.0;
  const double detw = verdict_reference_determinant(reference);
  const int64_t chunks = (n + kQualityChunkHexes - 1) / kQualityChunkHexes;
  parallel_chunks(chunks, options.threads, values, "hex metrics", [&](int64_t chunk) {
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    HexCornerBlock block;
    HexValueBlock result;
    for (int64_t first = chunk * kQualityChunkHexes; first < end; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<int64_t>(kHexBlockLanes, end - first));
      gather_hex_block(mesh, first, count, block);
      evaluate_hex_block(block, detw, result);
      for (size_t k = 0; k < metrics.size(); ++k) {
        const double* v = result.value[static_cast<int>(metrics[k])];
        double* o = out + static_cast<int64_t>(k) * n + first;
        for (int l = 0; l < count; ++l) o[l] = v[l];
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
