// SPDX-License-Identifier: BSD-3-Clause
// The opaque handles' definitions: only capi/src sees them.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/build_once.hpp"
#include "core/hex_mesh.hpp"
#include "core/io/mesh_io.hpp"
#include "core/triangle_surface.hpp"
#include "core/validate_mesh.hpp"
#include "structure/structure.hpp"

struct hxs_mesh_s {
  static constexpr uint64_t kMagic = 0x6878736d65736831ull;  // "hxsmesh1"
  static constexpr const char* kTypeName = "mesh";
  uint64_t magic = kMagic;
  hxs::HexMesh mesh;
  std::vector<hxs::DataArray> arrays;
  hxs::MeshSets sets;
  std::string read_notes;

  explicit hxs_mesh_s(hxs::HexMesh m) : mesh(std::move(m)) {}
  /// Validation is computed once per handle.
  const hxs::ValidationReport& validation() const {
    return validation_.get([this] { return std::make_unique<hxs::ValidationReport>(hxs::validate_mesh(mesh)); });
  }

 private:
  hxs::BuildOnce<hxs::ValidationReport> validation_;
};

struct hxs_surface_s {
  static constexpr uint64_t kMagic = 0x6878737375726631ull;  // "hxssurf1"
  static constexpr const char* kTypeName = "surface";
  uint64_t magic = kMagic;
  hxs::TriangleSurface surface;
};

struct hxs_structure_s {
  static constexpr uint64_t kMagic = 0x6878737374727531ull;  // "hxsstru1"
  static constexpr const char* kTypeName = "structure";
  uint64_t magic = kMagic;
  hxs::Structure structure;
  explicit hxs_structure_s(hxs::Structure s) : structure(std::move(s)) {}
};
