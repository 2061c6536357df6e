// SPDX-License-Identifier: BSD-3-Clause
// A PerturbedDataset as one file: a text header, then the shared connectivity and every
// sample's coordinates as raw little-endian numbers, so that any tool (numpy.fromfile with the
// header's byte offset) reads it without ours.
//
//   hexstruct-dataset 1
//   vertices V
//   hexes H
//   samples S
//   L T R P          (S lines: level 1|2, controlled statistic, sub-range, parent or -1)
//   binary
//   8·H int64 vertex ids (VTK_HEXAHEDRON order), then S·3·V float64 coordinates
#pragma once
#include <string>

#include "study/perturbed_dataset.hpp"

namespace hxs {

/// Atomically; throws Error(Io) naming the path on failure.
void write_perturbed_dataset(const std::string& path, const PerturbedDataset& dataset);

/// Reads a file written by write_perturbed_dataset(); throws Error(Io) if it cannot be read and
/// Error(Format) naming what is wrong (header, counts, truncated body, vertex id out of range).
PerturbedDataset read_perturbed_dataset(const std::string& path);

}  // namespace hxs
