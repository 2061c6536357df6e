// SPDX-License-Identifier: BSD-3-Clause
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "core/ids.hpp"
#include "core/progress.hpp"

namespace hxs {

class HexTopology;

/// An all-hex mesh: vertex coordinates and hex connectivity (VTK_HEXAHEDRON order, see
/// core/hex_reference.hpp). Immutable once built; derived topology is built on first use
/// and cached, so const access is safe from many threads.
class HexMesh {
 public:
  HexMesh();
  /// coordinates: #vertices × 3 (xyz interleaved); hexes: #hexes × 8 vertex ids.
  /// Throws Error(InvalidArgument) if coordinates.size() is not a multiple of 3 or hexes.size()
  /// not a multiple of 8, Error(OutOfRange) for a vertex id outside [0, #vertices) and
  /// Error(InvalidMesh) for a NaN or infinite coordinate. Degenerate and inverted hexes are
  /// accepted; validate_mesh() reports them.
  HexMesh(std::vector<double> coordinates, std::vector<int64_t> hexes);
  HexMesh(const HexMesh& other);
  HexMesh& operator=(const HexMesh& other);
  HexMesh(HexMesh&&) noexcept;
  HexMesh& operator=(HexMesh&&) noexcept;
  ~HexMesh();

  int64_t num_vertices() const { return static_cast<int64_t>(coordinates_.size() / 3); }
  int64_t num_hexes() const { return static_cast<int64_t>(hexes_.size() / 8); }

  /// #vertices × 3 doubles.
  const std::vector<double>& coordinates() const { return coordinates_; }
  /// #hexes × 8 vertex ids.
  const std::vector<int64_t>& hexes() const { return hexes_; }

  std::array<double, 3> point(VertexId v) const {
    const double* p = &coordinates_[3 * v.value()];
    return {p[0], p[1], p[2]};
  }
  VertexId hex_vertex(HexId h, int corner) const { return VertexId(hexes_[8 * h.value() + corner]); }

  /// Edges, quads, incidences, fans, boundary; built once on first call (linear time) on
  /// `threads` threads (0 = all hardware threads; the result does not depend on it), reporting
  /// to `progress`. Throws Error(InvalidMesh) if a hex uses one vertex twice (topology is
  /// undefined there) and Error(Cancelled) if the progress callback cancels (a later call
  /// builds it again).
  const HexTopology& topology(int threads = 0, const Progress& progress = {}) const;

 private:
  struct TopologyCache;
  std::vector<double> coordinates_;
  std::vector<int64_t> hexes_;
  std::unique_ptr<TopologyCache> cache_;
};

}  // namespace hxs
