// SPDX-License-Identifier: BSD-3-Clause
#include "fuzz_mesh_ops.hpp"

#include "core/validate_mesh.hpp"
#include "quality/evaluate_mesh_quality.hpp"
#include "structure/extract_structure.hpp"

namespace hxs::fuzz {

void run_mesh_operations(const HexMesh& mesh) {
  if (mesh.num_hexes() > 512 || mesh.num_vertices() > 4096) return;
  try {
    QualityOptions q;
    q.threads = 1;
    evaluate_mesh_quality(mesh, q);
    const ValidationReport report = validate_mesh(mesh);
    if (!report.valid()) return;
    extract_structure(mesh);
  } catch (const Error& e) {
    expect_input_error(e);
  }
}

}  // namespace hxs::fuzz
