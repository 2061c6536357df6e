// SPDX-License-Identifier: BSD-3-Clause
// Per-hex values of chosen Verdict metrics for a whole mesh, from the fused kernel (all 19
// metrics come from one read of each hex's corners; the others are discarded).
#pragma once
#include <vector>

#include "core/hex_mesh.hpp"
#include "quality/hex_metric.hpp"
#include "quality/quality_options.hpp"

namespace hxs {

/// Writes metric metrics[k] of hex h to out[k * #hexes + h]; `out` holds metrics.size() *
/// #hexes doubles. Multi-threaded per `options`; the values do not depend on the thread count.
/// Throws Error(Cancelled) if the progress callback cancels (out is then partly written).
void evaluate_per_hex_metrics(const HexMesh& mesh, const std::vector<HexMetric>& metrics, const QualityOptions& options,
                              double* out);

/// The same into a new vector.
std::vector<double> evaluate_per_hex_metrics(const HexMesh& mesh, const std::vector<HexMetric>& metrics,
                                             const QualityOptions& options = {});

}  // namespace hxs
