// SPDX-License-Identifier: BSD-3-Clause
// Shared by the robustness tests (adversarial meshes, determinism, threads, cancellation):
// they go through the public C API only, as a solver linking the library would.
#pragma once
#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "fixtures/bad_mesh_fixtures.hpp"
#include "hexstruct/hexstruct.h"

namespace robustness {

struct MeshDeleter {
  void operator()(hxs_mesh_t* m) const { hxs_mesh_destroy(m); }
};
using Mesh = std::unique_ptr<hxs_mesh_t, MeshDeleter>;
struct StructureDeleter {
  void operator()(hxs_structure_t* s) const { hxs_structure_destroy(s); }
};
using Structure = std::unique_ptr<hxs_structure_t, StructureDeleter>;

inline Mesh create(const std::vector<double>& xyz, const std::vector<int64_t>& hexes) {
  hxs_mesh_t* m = nullptr;
  hxs_mesh_create(xyz.data(), static_cast<hxs_id>(xyz.size() / 3), reinterpret_cast<const hxs_id*>(hexes.data()),
                  static_cast<hxs_id>(hexes.size() / 8), &m);
  return Mesh(m);
}
inline Mesh create(const hxs::fixtures::BadMesh& b) { return create(b.xyz, b.hexes); }

inline Mesh read(const std::string& path) {
  hxs_mesh_t* m = nullptr;
  hxs_mesh_read(path.c_str(), nullptr, &m);
  return Mesh(m);
}

/// A value of a size-query-then-copy function f(handle, out, capacity, out_required).
template <class T, class H, class F>
std::vector<T> copy_all(H* handle, F f) {
  hxs_id n = 0;
  if (f(handle, nullptr, 0, &n) != HXS_OK) return {};
  std::vector<T> out(static_cast<size_t>(n));
  if (n > 0) f(handle, out.data(), n, &n);
  return out;
}

inline std::vector<double> coordinates(const hxs_mesh_t* m) { return copy_all<double>(m, hxs_mesh_copy_vertices); }
inline std::vector<hxs_id> hexes(const hxs_mesh_t* m) { return copy_all<hxs_id>(m, hxs_mesh_copy_hexes); }

/// FNV-1a over bytes, chained.
inline uint64_t hash_bytes(const void* data, size_t size, uint64_t h = 1469598103934665603ull) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
template <class T>
uint64_t hash_values(const std::vector<T>& v, uint64_t h = 1469598103934665603ull) {
  return hash_bytes(v.data(), v.size() * sizeof(T), h);
}

/// The mesh's vertices and hexes, hashed: an operation must leave them as they were.
inline uint64_t mesh_hash(const hxs_mesh_t* m) { return hash_values(hexes(m), hash_values(coordinates(m))); }

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace robustness
