// SPDX-License-Identifier: BSD-3-Clause
#include "core/hex_mesh.hpp"

#include <cmath>
#include <string>

#include "core/build_once.hpp"
#include "core/error.hpp"
#include "core/hex_topology.hpp"
#include "core/mesh_limits.hpp"

namespace hxs {

struct HexMesh::TopologyCache {
  BuildOnce<HexTopology> topology;  // a failure (a repeated vertex) is kept, never thrown through call_once
};

HexMesh::HexMesh() : cache_(std::make_unique<TopologyCache>()) {}

HexMesh::HexMesh(std::vector<double> coordinates, std::vector<int64_t> hexes)
    : coordinates_(std::move(coordinates)), hexes_(std::move(hexes)), cache_(std::make_unique<TopologyCache>()) {
  if (coordinates_.size() % 3 != 0)
    throw Error(ErrorCode::InvalidArgument,
                "coordinate array has " + std::to_string(coordinates_.size()) + " values, not a multiple of 3");
  if (hexes_.size() % 8 != 0)
    throw Error(ErrorCode::InvalidArgument,
                "hex array has " + std::to_string(hexes_.size()) + " ids, not a multiple of 8");
  require_mesh_limit(num_vertices(), "vertices");
  require_mesh_limit(num_hexes(), "hexes");
  for (size_t i = 0; i < coordinates_.size(); ++i)
    if (!std::isfinite(coordinates_[i]))
      throw Error(ErrorCode::InvalidMesh, "vertex " + std::to_string(i / 3) + " has a non-finite coordinate " +
                                              std::string(1, "xyz"[i % 3]));
  const int64_t nv = num_vertices();
  for (size_t i = 0; i < hexes_.size(); ++i)
    if (hexes_[i] < 0 || hexes_[i] >= nv)
      throw Error(ErrorCode::OutOfRange, "hex " + std::to_string(i / 8) + " uses vertex " +
                                             std::to_string(hexes_[i]) + " of " + std::to_string(nv));
}

HexMesh::HexMesh(const HexMesh& other)
    : coordinates_(other.coordinates_), hexes_(other.hexes_), cache_(std::make_unique<TopologyCache>()) {}

HexMesh& HexMesh::operator=(const HexMesh& other) {
  if (this != &other) {
    coordinates_ = other.coordinates_;
    hexes_ = other.hexes_;
    cache_ = std::make_unique<TopologyCache>();
  }
  return *this;
}

// Moving keeps the cache: the topology borrows hexes_'s buffer, which moves along.
HexMesh::HexMesh(HexMesh&&) noexcept = default;
HexMesh& HexMesh::operator=(HexMesh&&) noexcept = default;
HexMesh::~HexMesh() = default;

const HexTopology& HexMesh::topology(int threads, const Progress& progress) const {
  return cache_->topology.get([&] { return std::make_unique<HexTopology>(*this, threads, progress); });
}

}  // namespace hxs
