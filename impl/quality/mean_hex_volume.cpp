// SPDX-License-Identifier: BSD-3-Clause
#include "quality/mean_hex_volume.hpp"

#include <algorithm>
#include <vector>

#include "quality/hex_metric_kernel.hpp"
#include "quality/metric_scale.hpp"
#include "core/parallel_chunks.hpp"

namespace hxs {

double mean_hex_volume(const HexMesh& mesh, int threads, const Progress& progress) {
  const int64_t n = mesh.num_hexes();
  if (n == 0) return 0;
  std::vector<double> volumes(static_cast<size_t>(n));
  const int64_t chunks = (n + kQualityChunkHexes - 1) / kQualityChunkHexes;
  const int exponent = metric_scale_exponent(mesh);  // as evaluate_mesh_quality() scales
  parallel_chunks(chunks, threads, progress, "hex volumes", [&](int64_t chunk) {
    const int64_t end = std::min(n, (chunk + 1) * kQualityChunkHexes);
    HexCornerBlock block;
    for (int64_t first = chunk * kQualityChunkHexes; first < end; first += kHexBlockLanes) {
      const int count = static_cast<int>(std::min<int64_t>(kHexBlockLanes, end - first));
      gather_hex_block(mesh, first, count, block);
      if (exponent != 0) scale_hex_block(block, exponent);
      for (int l = 0; l < count; ++l) volumes[static_cast<size_t>(first + l)] = verdict_hex_volume(block, l);
    }
  });
  // Summed in hex order, as vtkMeshQuality does, whatever the number of threads.
  double sum = 0;
  for (double v : volumes) sum += v;
  return unscale_metric(sum / static_cast<double>(n), 3, exponent);
}

}  // namespace hxs
