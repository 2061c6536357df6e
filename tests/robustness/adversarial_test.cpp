// SPDX-License-Identifier: BSD-3-Clause
// Adversarial meshes (issue 14, item 10): every operation of the C API on every bad mesh of
// tests/fixtures/bad_mesh_fixtures.hpp returns a specific status, a message naming the
// problem when it fails, within a time guard, and leaves the caller's mesh untouched.
//
// How an operation joins (simplify, align, ...): append an Operation to operations() below
// with `run`, which calls it with bounded options (iteration and time limits) and returns its
// status, and `expect`, which says from the bad mesh's properties (valid_for_structure,
// inverted_or_degenerate, num_hexes) which status it must return and which phrase its
// message must contain. Nothing else changes: the table test runs every row on every mesh.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "fixtures/surface_fixtures.hpp"
#include "robustness_support.hpp"
#if HXS_TEST_GENERATE
#include "hexstruct/generate.h"
#endif

namespace robustness {
namespace {

using hxs::fixtures::BadMesh;
using hxs::fixtures::bad_meshes;

// A hang detector, not a speed test: every call on these tiny meshes takes milliseconds.
constexpr double kTimeGuardSeconds = 60.0;

struct Expected {
  std::set<hxs_status> statuses;  // the specific status, or the few a mesh can honestly give
  std::string phrase;             // the message of a failure contains it ("" = any non-empty)
};

struct Operation {
  std::string name;
  std::function<hxs_status(const hxs_mesh_t*)> run;
  std::function<Expected(const BadMesh&)> expect;
};

Expected ok() { return {{HXS_OK}, ""}; }
Expected fails(hxs_status s, std::string phrase) { return {{s}, std::move(phrase)}; }

// What the operations that need a mesh valid for structure must say.
Expected structure_refusal(const BadMesh& b) {
  if (!b.valid_for_structure) return fails(HXS_ERROR_INVALID_MESH, b.problem);
  return ok();
}

// A mesh-to-mesh operation (optimise, remesh, simplify, ...): its options, bounded by
// `bound`, and its report initialised; a mesh exactly when it succeeds.
template <class Options, class Report, class Call>
hxs_status run_mesh_operation(const hxs_mesh_t* m, void (*init_options)(Options*), void (*init_report)(Report*),
                              void (*bound)(Options&), Call call) {
  Options o;
  init_options(&o);
  bound(o);
  Report r;
  init_report(&r);
  hxs_mesh_t* out = nullptr;
  const hxs_status st = call(m, &o, &out, &r);
  EXPECT_EQ(st == HXS_OK, out != nullptr);
  hxs_mesh_destroy(out);
  return st;
}

std::string output_dir() {
  const std::string dir = std::string(HXS_TEST_OUTPUT_DIR) + "/adversarial";
  std::filesystem::create_directories(dir);
  return dir;
}

std::vector<Operation> operations() {
  std::vector<Operation> ops;
  ops.push_back({"validate",
                 [](const hxs_mesh_t* m) {
                   hxs_validation_report r;
                   hxs_validation_report_init(&r);
                   return hxs_mesh_validate(m, &r);
                 },
                 [](const BadMesh&) { return ok(); }});
  ops.push_back({"structure",
                 [](const hxs_mesh_t* m) {
                   hxs_structure_t* s = nullptr;
                   const hxs_status st = hxs_structure_extract(m, nullptr, &s);
                   hxs_structure_destroy(s);
                   return st;
                 },
                 structure_refusal});
  ops.push_back({"quality",
                 [](const hxs_mesh_t* m) {
                   hxs_quality_report r;
                   hxs_quality_report_init(&r);
                   const hxs_status st = hxs_quality_evaluate(m, nullptr, &r);
                   // Finite wherever Verdict's definitions are (a point-hex's dimension is 0/0).
                   for (int k = 0; st == HXS_OK && k < HXS_METRIC_COUNT; ++k)
                     if (k != HXS_METRIC_DIMENSION && k != HXS_METRIC_DISTORTION)
                       EXPECT_TRUE(std::isfinite(r.min[k]) && std::isfinite(r.max[k])) << "metric " << k;
                   return st;
                 },
                 [](const BadMesh&) { return ok(); }});
  ops.push_back({"quality_per_hex",
                 [](const hxs_mesh_t* m) {
                   hxs_id n = 0;
                   hxs_status st = hxs_quality_copy_per_hex_all(m, nullptr, nullptr, 0, &n);
                   std::vector<double> v(static_cast<size_t>(n));
                   if (st == HXS_OK && n > 0) st = hxs_quality_copy_per_hex_all(m, nullptr, v.data(), n, &n);
                   return st;
                 },
                 [](const BadMesh&) { return ok(); }});
  ops.push_back({"optimize",
                 [](const hxs_mesh_t* m) {
                   return run_mesh_operation(m, hxs_optimize_options_init, hxs_optimize_report_init,
                                             +[](hxs_optimize_options& o) {
                                               o.max_iterations = 300;
                                               o.time_limit_seconds = 10;
                                               o.threads = 2;
                                             },
                                             hxs_optimize);
                 },
                 [](const BadMesh& b) {
                   if (b.num_hexes() == 0) return fails(HXS_ERROR_INVALID_MESH, "no hexes");
                   if (!b.valid_for_structure) return structure_refusal(b);
                   // An inverted or flat hex may stay inverted within the limits: NOT_CONVERGED.
                   if (b.inverted_or_degenerate) return Expected{{HXS_OK, HXS_ERROR_NOT_CONVERGED}, "inverted"};
                   return ok();
                 }});
  ops.push_back({"remesh",
                 [](const hxs_mesh_t* m) {
                   return run_mesh_operation(m, hxs_remesh_options_init, hxs_remesh_report_init,
                                             +[](hxs_remesh_options& o) {
                                               o.max_iterations = 300;
                                               o.time_limit_seconds = 10;
                                               o.threads = 2;
                                             },
                                             hxs_remesh);
                 },
                 [](const BadMesh& b) {
                   if (b.num_hexes() == 0) return fails(HXS_ERROR_INVALID_MESH, "no hexes");
                   if (!b.valid_for_structure) return structure_refusal(b);
                   if (b.inverted_or_degenerate)
                     return Expected{{HXS_OK, HXS_ERROR_NOT_CONVERGED, HXS_ERROR_INVALID_MESH}, ""};
                   return ok();
                 }});
  ops.push_back({"simplify",
                 [](const hxs_mesh_t* m) {
                   return run_mesh_operation(m, hxs_simplify_options_init, hxs_simplify_report_init,
                                             +[](hxs_simplify_options& o) {
                                               o.max_removals = 2;
                                               o.optimize_iterations = 100;
                                               o.time_limit_seconds = 10;
                                               o.optimize_time_limit_seconds = 5;
                                               o.threads = 2;
                                             },
                                             hxs_simplify);
                 },
                 [](const BadMesh& b) {
                   if (b.num_hexes() == 0) return fails(HXS_ERROR_INVALID_MESH, "");
                   if (!b.valid_for_structure) return fails(HXS_ERROR_INVALID_MESH, "");
                   // No candidate may pass the quality test (inverted input, one flat hex).
                   return Expected{{HXS_OK, HXS_ERROR_NOT_CONVERGED}, ""};
                 }});
  ops.push_back({"align",
                 [](const hxs_mesh_t* m) {
                   return run_mesh_operation(m, hxs_align_options_init, hxs_align_report_init,
                                             +[](hxs_align_options& o) {
                                               o.max_corrections = 2;
                                               o.max_iterations = 300;
                                               o.time_limit_seconds = 10;
                                               o.threads = 2;
                                             },
                                             hxs_align);
                 },
                 [](const BadMesh& b) {
                   if (b.num_hexes() == 0) return fails(HXS_ERROR_INVALID_MESH, "no hexes");
                   if (!b.valid_for_structure) return structure_refusal(b);
                   if (b.inverted_or_degenerate)
                     return Expected{{HXS_OK, HXS_ERROR_NOT_CONVERGED, HXS_ERROR_INVALID_MESH}, ""};
                   // A grid scaled by 1e300 or 1e-160 aligns as the unit grid does (exactly
                   // rescaled coordinates, core/unit_scale.hpp).
                   return ok();
                 }});
  ops.push_back({"dataset",
                 [](const hxs_mesh_t* m) {
                   hxs_dataset_options o;
                   hxs_dataset_options_init(&o);
                   o.alpha = 1;
                   o.beta = 1;
                   o.max_trials = 2;
                   o.threads = 2;
                   hxs_dataset_t* d = nullptr;
                   const hxs_status st = hxs_dataset_generate(m, &o, &d);
                   hxs_dataset_destroy(d);
                   return st;
                 },
                 [](const BadMesh& b) {
                   if (b.num_hexes() == 0) return fails(HXS_ERROR_INVALID_ARGUMENT, "no hexes");
                   if (b.name == "repeated_vertex") return fails(HXS_ERROR_INVALID_MESH, "twice");
                   return ok();
                 }});
  ops.push_back({"fem_eigenvalues",
                 [](const hxs_mesh_t* m) {
                   double lo = 0, hi = 0;
                   return hxs_mesh_fem_eigenvalues(m, HXS_FEM_POISSON, nullptr, &lo, &hi);
                 },
                 [](const BadMesh& b) {
                   if (!hxs_has_feature(HXS_FEATURE_STUDY_EIGENVALUES)) return fails(HXS_ERROR_UNSUPPORTED, "");
                   if (b.num_hexes() == 0) return fails(HXS_ERROR_INVALID_MESH, "without hexes");
                   if (b.name.rfind("huge", 0) == 0 || b.name.rfind("tiny", 0) == 0)
                     return fails(HXS_ERROR_UNSUPPORTED, "scale it");
                   if (b.name == "repeated_vertex") return fails(HXS_ERROR_INVALID_MESH, "twice");
                   if (b.name == "zero_volume_hex") return fails(HXS_ERROR_INVALID_MESH, "Jacobian");
                   // The FEM needs positive Jacobians at its Gauss points only: a hex inverted
                   // or collapsed at a corner may still have them.
                   if (b.inverted_or_degenerate) return Expected{{HXS_OK, HXS_ERROR_INVALID_MESH}, ""};
                   // Pieces joined at an edge or vertex, or apart, have a multiple zero
                   // eigenvalue: the smallest non-trivial one is not found (NOT_CONVERGED).
                   if (b.name == "shared_edge_only" || b.name == "shared_vertex_only" || b.name == "disconnected_pieces")
                     return fails(HXS_ERROR_NOT_CONVERGED, "not converged");
                   return ok();
                 }});
  // Every writer, then the file read back: the same vertices and hexes, exactly.
  std::vector<std::string> formats = {"vtk", "mesh", "ovm", "msh", "inp"};
  if (hxs_has_feature(HXS_FEATURE_VTU)) formats.push_back("vtu");
  if (hxs_has_feature(HXS_FEATURE_EXODUS)) formats.push_back("exo");
  if (hxs_has_feature(HXS_FEATURE_CGNS)) formats.push_back("cgns");
  for (const std::string& ext : formats)
    ops.push_back({"write_" + ext,
                   [ext](const hxs_mesh_t* m) {
                     const std::string path = output_dir() + "/bad." + ext;
                     const hxs_status st = hxs_mesh_write(m, path.c_str(), nullptr);
                     if (st != HXS_OK || ext == "inp") return st;  // (Abaqus is written only)
                     hxs_id nh = 0;
                     hxs_mesh_num_hexes(m, &nh);
                     const Mesh back = read(path);
                     if (nh == 0 && !back) return st;  // some formats cannot hold an empty mesh
                     EXPECT_TRUE(back) << path << ": " << hxs_last_error();
                     if (back) {
                       EXPECT_EQ(coordinates(back.get()), coordinates(m)) << path;
                       EXPECT_EQ(hexes(back.get()), hexes(m)) << path;
                     }
                     return st;
                   },
                   [ext](const BadMesh& b) {
                     if (ext == "ovm" && b.name == "repeated_vertex")
                       return fails(HXS_ERROR_INVALID_MESH, "repeats a vertex");
                     return ok();
                   }});
  return ops;
}

TEST(Adversarial, EveryOperationOnEveryBadMesh) {
  const std::vector<Operation> ops = operations();
  for (const BadMesh& b : bad_meshes()) {
    const Mesh mesh = create(b);
    ASSERT_TRUE(mesh) << b.name << ": " << hxs_last_error();
    const uint64_t before = mesh_hash(mesh.get());
    for (const Operation& op : ops) {
      SCOPED_TRACE(b.name + " / " + op.name);
      hxs_set_error(HXS_OK, "");
      const auto start = std::chrono::steady_clock::now();
      const hxs_status st = op.run(mesh.get());
      const double seconds = seconds_since(start);
      const std::string message = st == HXS_OK ? "" : hxs_last_error();
      const Expected want = op.expect(b);
      EXPECT_TRUE(want.statuses.count(st)) << "status " << hxs_status_string(st) << ": " << message;
      if (st != HXS_OK) {
        EXPECT_FALSE(message.empty() || message == "unknown error") << hxs_status_string(st);
        EXPECT_NE(message.find(want.phrase), std::string::npos) << "message: " << message;
        EXPECT_NE(st, HXS_ERROR_INTERNAL) << message;
      }
      EXPECT_LT(seconds, kTimeGuardSeconds);
      EXPECT_EQ(mesh_hash(mesh.get()), before) << "the input mesh changed";
    }
  }
}

// The same meshes as files, for the CLI and for anyone replaying them: tests/data/bad/meshes/
// <name>.vtk (a subfolder: the files of bad/ itself are all refused by the readers).
// HXS_WRITE_BAD_MESHES=1 (re)writes them from the fixtures first.
TEST(Adversarial, BadMeshFilesHoldTheFixtures) {
  const bool write = std::getenv("HXS_WRITE_BAD_MESHES") != nullptr;
  for (const BadMesh& b : bad_meshes()) {
    const std::string path = std::string(HXS_TEST_DATA_DIR) + "/bad/meshes/" + b.name + ".vtk";
    if (write) {
      const Mesh m = create(b);
      ASSERT_EQ(hxs_mesh_write(m.get(), path.c_str(), nullptr), HXS_OK) << hxs_last_error();
    }
    const Mesh back = read(path);
    ASSERT_TRUE(back) << path << ": " << hxs_last_error();
    EXPECT_EQ(coordinates(back.get()), b.xyz) << path;
    const std::vector<hxs_id> ids = hexes(back.get());
    EXPECT_EQ(std::vector<int64_t>(ids.begin(), ids.end()), b.hexes) << path;
  }
}

// hxs_mesh_create refuses what cannot be a mesh, before copying anything.
TEST(Adversarial, CreateRefusesImpossibleArraysWithTheirOwnStatus) {
  const double xyz[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const hxs_id cube[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  const double nan = std::nan("");
  double with_nan[24];
  std::copy(xyz, xyz + 24, with_nan);
  with_nan[13] = nan;
  hxs_id out_of_range[8] = {0, 1, 2, 3, 4, 5, 6, 8};
  hxs_id negative[8] = {0, 1, 2, 3, 4, 5, 6, -1};
  struct Case {
    const char* name;
    const double* xyz;
    hxs_id nv;
    const hxs_id* hexes;
    hxs_id nh;
    hxs_status want;
    const char* phrase;
  };
  const Case cases[] = {
      {"NaN coordinate", with_nan, 8, cube, 1, HXS_ERROR_INVALID_MESH, "non-finite"},
      {"id past the end", xyz, 8, out_of_range, 1, HXS_ERROR_OUT_OF_RANGE, "vertex 8 of 8"},
      {"negative id", xyz, 8, negative, 1, HXS_ERROR_OUT_OF_RANGE, "vertex -1"},
      {"negative count", xyz, -1, cube, 1, HXS_ERROR_INVALID_ARGUMENT, "negative"},
      // 2^31 vertices or hexes: refused against the documented limit without reading the arrays.
      {"2^31 vertices", xyz, hxs_id{1} << 31, cube, 1, HXS_ERROR_UNSUPPORTED, "2^31-1"},
      {"2^31 hexes", xyz, 8, cube, hxs_id{1} << 31, HXS_ERROR_UNSUPPORTED, "2^31-1"},
      {"2^62 vertices", xyz, hxs_id{1} << 62, cube, 1, HXS_ERROR_UNSUPPORTED, "2^31-1"},
      {"NULL coordinates", nullptr, 8, cube, 1, HXS_ERROR_INVALID_ARGUMENT, "coordinates"},
  };
  for (const Case& c : cases) {
    hxs_mesh_t* m = reinterpret_cast<hxs_mesh_t*>(1);
    EXPECT_EQ(hxs_mesh_create(c.xyz, c.nv, c.hexes, c.nh, &m), c.want) << c.name;
    EXPECT_EQ(m, nullptr) << c.name;
    EXPECT_NE(std::string(hxs_last_error()).find(c.phrase), std::string::npos) << c.name << ": " << hxs_last_error();
  }
}

#if HXS_TEST_GENERATE
// Surfaces generation must refuse, each for its own reason.
struct BadSurface {
  std::string name;
  hxs::TriangleSurface surface;
  std::set<hxs_status> want;
  std::string phrase;
};

std::vector<BadSurface> bad_surfaces() {
  std::vector<BadSurface> all;
  const hxs::TriangleSurface tube = hxs::fixtures::cylinder(2.0, 16, 12);
  hxs::TriangleSurface open = tube;
  open.triangles.resize(open.triangles.size() - 3);
  all.push_back({"open", open, {HXS_ERROR_INVALID_MESH}, "open"});
  hxs::TriangleSurface flipped = tube;
  std::swap(flipped.triangles[0], flipped.triangles[1]);
  all.push_back({"one triangle flipped", flipped, {HXS_ERROR_INVALID_MESH}, "orient"});
  hxs::TriangleSurface two = tube;
  const int64_t nv = tube.num_vertices();
  for (size_t i = 0; i < tube.coordinates.size(); i += 3)
    two.coordinates.insert(two.coordinates.end(), {tube.coordinates[i] + 10, tube.coordinates[i + 1], tube.coordinates[i + 2]});
  for (int64_t t : tube.triangles) two.triangles.push_back(t + nv);
  all.push_back({"two parts", two, {HXS_ERROR_INVALID_MESH}, "part"});
  hxs::TriangleSurface crossing = tube;  // one wall vertex pushed out through the opposite wall
  int64_t side = 0;
  for (int64_t v = 0; v < nv; ++v)
    if (std::abs(tube.coordinates[3 * v + 2] - 1.0) < 0.2 && tube.coordinates[3 * v] > 0.99) side = v;
  crossing.coordinates[3 * side] = -1.6;
  all.push_back({"self-intersecting", crossing, {HXS_ERROR_INVALID_MESH}, "intersect"});
  hxs::TriangleSurface nonmanifold = tube;  // a fin: one more triangle on an existing edge
  nonmanifold.coordinates.insert(nonmanifold.coordinates.end(), {5, 5, 5});
  nonmanifold.triangles.insert(nonmanifold.triangles.end(), {tube.triangles[0], tube.triangles[1], nv});
  all.push_back({"non-manifold edge", nonmanifold, {HXS_ERROR_INVALID_MESH}, ""});
  hxs::TriangleSurface out_of_range = tube;
  out_of_range.triangles[4] = nv + 7;
  all.push_back({"id out of range", out_of_range, {HXS_ERROR_OUT_OF_RANGE}, "uses vertex"});
  hxs::TriangleSurface nan = tube;
  nan.coordinates[5] = std::nan("");
  all.push_back({"NaN coordinate", nan, {HXS_ERROR_INVALID_MESH, HXS_ERROR_INVALID_ARGUMENT}, ""});
  all.push_back({"empty", hxs::TriangleSurface{}, {HXS_ERROR_INVALID_MESH, HXS_ERROR_INVALID_ARGUMENT}, ""});
  return all;
}

TEST(Adversarial, GenerationRefusesBadSurfaces) {
  for (const BadSurface& b : bad_surfaces()) {
    SCOPED_TRACE(b.name);
    const std::vector<double> xyz = b.surface.coordinates;
    const std::vector<int64_t> tris = b.surface.triangles;
    hxs_generate_options o;
    hxs_generate_options_init(&o);
    o.target_hexes = 200;
    o.slices = 10;
    o.optimize_seconds = 1;
    hxs_generate_report r;
    hxs_generate_report_init(&r);
    hxs_mesh_t* out = nullptr;
    const auto start = std::chrono::steady_clock::now();
    const hxs_status st = hxs_generate_sweep_arrays(xyz.data(), b.surface.num_vertices(),
                                                    reinterpret_cast<const hxs_id*>(tris.data()),
                                                    b.surface.num_triangles(), &o, &out, &r);
    EXPECT_LT(seconds_since(start), kTimeGuardSeconds);
    EXPECT_TRUE(b.want.count(st)) << hxs_status_string(st) << ": " << hxs_last_error();
    EXPECT_EQ(out, nullptr);
    hxs_mesh_destroy(out);
    const std::string message = hxs_last_error();
    EXPECT_FALSE(message.empty());
    EXPECT_NE(message.find(b.phrase), std::string::npos) << message;
    EXPECT_EQ(hash_values(xyz), hash_values(b.surface.coordinates));  // (bytes: NaN != NaN)
    EXPECT_EQ(tris, b.surface.triangles);
  }
}
#endif

}  // namespace
}  // namespace robustness
