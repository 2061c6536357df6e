// SPDX-License-Identifier: BSD-3-Clause
// Options shared by the mesh-level quality evaluations.
#pragma once
#include <optional>

#include "core/progress.hpp"

namespace hxs {

struct QualityOptions {
  /// Worker threads; 0 = all hardware threads. Results are bit for bit the same for any count.
  int threads = 0;
  /// Called on the calling thread between chunks of work; returning true cancels.
  Progress progress;
  /// Reference volume of the size metrics (relative size squared, shape and size, shear and
  /// size). Unset (the default): the mean of the signed hex volumes, as vtkMeshQuality takes it.
  std::optional<double> reference_volume;
};

}  // namespace hxs
