// SPDX-License-Identifier: BSD-3-Clause
// Determinism (issue 14, item 12): the same input and options give byte-identical outputs on
// every run and for 1, 2 and 4 threads, for every capability of the C API. Each capability's
// outputs (arrays, reports without their timings, written files) are hashed; the hashes of all
// runs must be equal. (Across processes: tests/cli/test_harden.py runs the CLI twice.)
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fixtures/surface_fixtures.hpp"
#include "robustness_support.hpp"
#if HXS_TEST_GENERATE
#include "hexstruct/generate.h"
#endif

namespace robustness {
namespace {

const std::string kData = HXS_TEST_DATA_DIR;

uint64_t file_hash(const std::string& path, uint64_t h = 1469598103934665603ull) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_FALSE(bytes.empty()) << path;
  return hash_values(bytes, h);
}

std::string out(const std::string& name) { return std::string(HXS_TEST_OUTPUT_DIR) + "/determinism_" + name; }

// Runs f(threads) for 1, 2 and 4 threads, `rounds` times each, and expects one hash.
void expect_deterministic(const char* what, const std::function<uint64_t(int threads)>& f, int rounds = 2) {
  std::map<uint64_t, std::vector<int>> seen;
  for (int r = 0; r < rounds; ++r)
    for (int threads : {1, 2, 4}) seen[f(threads)].push_back(threads);
  EXPECT_EQ(seen.size(), 1u) << what << ": " << seen.size() << " different outputs";
}

uint64_t structure_hash(const hxs_mesh_t* mesh) {
  hxs_structure_t* raw = nullptr;
  EXPECT_EQ(hxs_structure_extract(mesh, nullptr, &raw), HXS_OK) << hxs_last_error();
  const Structure s(raw);
  uint64_t h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_hex_components));
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_hex_ijk), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_singular_edge_values), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_singular_edge_vertices), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_edge_nodes), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_edge_vertices), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_patch_nodes), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_sheets), h);
  h = hash_values(copy_all<hxs_id>(s.get(), hxs_structure_copy_chords), h);
  const std::string wire = out("wireframe.vtk");
  EXPECT_EQ(hxs_structure_write_wireframe(s.get(), mesh, wire.c_str()), HXS_OK) << hxs_last_error();
  return file_hash(wire, h);
}

TEST(Determinism, Structure) {
  for (const char* file : {"/examples/ellipsoid.mesh", "/examples/cube_216.vtk"}) {
    const Mesh m = read(kData + file);
    ASSERT_TRUE(m) << hxs_last_error();
    expect_deterministic(file, [&](int) { return structure_hash(m.get()); });
  }
}

TEST(Determinism, Quality) {
  const Mesh m = read(kData + "/examples/ellipsoid.mesh");
  ASSERT_TRUE(m);
  expect_deterministic("quality", [&](int threads) {
    hxs_quality_options o;
    hxs_quality_options_init(&o);
    o.threads = threads;
    hxs_quality_report r;
    hxs_quality_report_init(&r);
    EXPECT_EQ(hxs_quality_evaluate(m.get(), &o, &r), HXS_OK);
    hxs_id n = 0;
    hxs_quality_copy_per_hex_all(m.get(), &o, nullptr, 0, &n);
    std::vector<double> v(static_cast<size_t>(n));
    EXPECT_EQ(hxs_quality_copy_per_hex_all(m.get(), &o, v.data(), n, &n), HXS_OK);
    return hash_values(v, hash_bytes(&r, sizeof r));
  });
}

uint64_t optimize_hash(const hxs_mesh_t* m, int threads, bool remesh) {
  hxs_mesh_t* raw = nullptr;
  double report[4] = {0, 0, 0, 0};
  if (remesh) {
    hxs_remesh_options o;
    hxs_remesh_options_init(&o);
    o.threads = threads;
    o.max_iterations = 200;  // an iteration bound, never a time limit: the result stays fixed
    o.target_hexes = 1000;
    hxs_remesh_report r;
    hxs_remesh_report_init(&r);
    EXPECT_EQ(hxs_remesh(m, &o, &raw, &r), HXS_OK) << hxs_last_error();
    report[0] = r.min_scaled_jacobian, report[1] = r.avg_scaled_jacobian, report[2] = r.hausdorff_relative;
    report[3] = static_cast<double>(r.hexes);
  } else {
    hxs_optimize_options o;
    hxs_optimize_options_init(&o);
    o.threads = threads;
    o.max_iterations = 200;
    hxs_optimize_report r;
    hxs_optimize_report_init(&r);
    EXPECT_EQ(hxs_optimize(m, &o, &raw, &r), HXS_OK) << hxs_last_error();
    report[0] = r.min_scaled_jacobian, report[1] = r.avg_scaled_jacobian, report[2] = r.hausdorff_relative;
    report[3] = static_cast<double>(r.iterations);
  }
  const Mesh result(raw);
  if (!result) return 0;
  return hash_bytes(report, sizeof report, mesh_hash(result.get()));
}

TEST(Determinism, OptimizeAndRemesh) {
  const Mesh m = read(kData + "/examples/cube_216.vtk");
  ASSERT_TRUE(m);
  expect_deterministic("optimize", [&](int threads) { return optimize_hash(m.get(), threads, false); });
  expect_deterministic("remesh", [&](int threads) { return optimize_hash(m.get(), threads, true); });
}

TEST(Determinism, StudyDatasetEvaluationAndAnalysis) {
  const Mesh m = read(kData + "/examples/grid_2x2x2.vtk");
  ASSERT_TRUE(m);
  expect_deterministic("study", [&](int threads) {
    hxs_dataset_options o;
    hxs_dataset_options_init(&o);
    o.alpha = 2;
    o.beta = 1;
    o.threads = threads;
    hxs_dataset_t* d = nullptr;
    EXPECT_EQ(hxs_dataset_generate(m.get(), &o, &d), HXS_OK) << hxs_last_error();
    hxs_id samples = 0;
    hxs_dataset_num_samples(d, &samples);
    uint64_t h = 0;
    for (hxs_id s = 0; s < samples; ++s) {
      hxs_id n = 0;
      hxs_dataset_copy_sample_coordinates(d, s, nullptr, 0, &n);
      std::vector<double> xyz(static_cast<size_t>(n));
      hxs_dataset_copy_sample_coordinates(d, s, xyz.data(), n, &n);
      h = hash_values(xyz, h);
    }
    const std::string file = out("dataset.bin");
    EXPECT_EQ(hxs_dataset_write(d, file.c_str()), HXS_OK);
    h = file_hash(file, h);
    hxs_study_options so;
    hxs_study_options_init(&so);
    so.threads = threads;
    so.applications = hxs_has_feature(HXS_FEATURE_STUDY_EIGENVALUES) ? "poisson" : "";
    hxs_id n = 0;
    std::vector<double> values;
    if (hxs_has_feature(HXS_FEATURE_STUDY_EIGENVALUES)) {
      EXPECT_EQ(hxs_dataset_evaluate(d, 0, samples, &so, nullptr, 0, &n), HXS_OK);
      values.resize(static_cast<size_t>(n));
      EXPECT_EQ(hxs_dataset_evaluate(d, 0, samples, &so, values.data(), n, &n), HXS_OK) << hxs_last_error();
      h = hash_values(values, h);
      hxs_study_t* study = nullptr;
      EXPECT_EQ(hxs_study_create(4, &so, &study), HXS_OK) << hxs_last_error();
      hxs_id minimum = 0;
      hxs_dataset_num_minimum_samples(d, &minimum);
      EXPECT_EQ(hxs_study_add_model(study, "grid", 8, minimum, values.data(), n), HXS_OK) << hxs_last_error();
      h = hash_values(copy_all<double>(study, [](hxs_study_t* s, double* o, hxs_id c, hxs_id* r) {
                        return hxs_study_copy_correlation(s, o, c, r);
                      }),
                      h);
      hxs_study_destroy(study);
    }
    hxs_dataset_destroy(d);
    return h;
  });
}

// Simplify and align on the shipped lens (7 components): the mesh and the reported figures
// are the same for every run and thread count (iteration bounds only, no time limits).
TEST(Determinism, SimplifyAndAlign) {
  const Mesh m = read(kData + "/examples/misaligned_lens.vtk");
  ASSERT_TRUE(m) << hxs_last_error();
  expect_deterministic("simplify", [&](int threads) {
    hxs_simplify_options o;
    hxs_simplify_options_init(&o);
    o.threads = threads;
    o.max_removals = 3;
    o.optimize_iterations = 200;
    hxs_simplify_report r;
    hxs_simplify_report_init(&r);
    hxs_mesh_t* raw = nullptr;
    EXPECT_EQ(hxs_simplify(m.get(), &o, &raw, &r), HXS_OK) << hxs_last_error();
    const Mesh result(raw);
    const double figures[] = {static_cast<double>(r.components_after), static_cast<double>(r.chosen_index),
                              static_cast<double>(r.removals), r.min_scaled_jacobian, r.avg_scaled_jacobian,
                              r.hausdorff_relative};
    return result ? hash_bytes(figures, sizeof figures, mesh_hash(result.get())) : 0;
  });
  expect_deterministic("align", [&](int threads) {
    hxs_align_options o;
    hxs_align_options_init(&o);
    o.threads = threads;
    o.max_iterations = 200;
    hxs_align_report r;
    hxs_align_report_init(&r);
    hxs_mesh_t* raw = nullptr;
    EXPECT_EQ(hxs_align(m.get(), &o, &raw, &r), HXS_OK) << hxs_last_error();
    const Mesh result(raw);
    const double figures[] = {static_cast<double>(r.corrections), static_cast<double>(r.components_after),
                              static_cast<double>(r.hexes), r.min_scaled_jacobian, r.hausdorff_relative};
    return result ? hash_bytes(figures, sizeof figures, mesh_hash(result.get())) : 0;
  });
}

TEST(Determinism, EveryWriter) {
  const Mesh m = read(kData + "/examples/ellipsoid.mesh");
  ASSERT_TRUE(m);
  std::vector<std::string> formats = {"vtk", "mesh", "ovm", "msh", "inp"};
  if (hxs_has_feature(HXS_FEATURE_VTU)) formats.push_back("vtu");
  if (hxs_has_feature(HXS_FEATURE_EXODUS)) formats.push_back("exo");
  if (hxs_has_feature(HXS_FEATURE_CGNS)) formats.push_back("cgns");
  for (const std::string& ext : formats)
    expect_deterministic(ext.c_str(), [&](int) {
      const std::string path = out("mesh." + ext);
      EXPECT_EQ(hxs_mesh_write(m.get(), path.c_str(), nullptr), HXS_OK) << hxs_last_error();
      // HDF5 (under CGNS) stamps every object header with the time it was written, which the
      // CGNS API cannot switch off: for .cgns the content read back is what must not vary.
      if (ext == "cgns") {
        const Mesh back = read(path);
        return back ? mesh_hash(back.get()) : 0;
      }
      return file_hash(path);
    });
}

#if HXS_TEST_GENERATE
TEST(Determinism, Generate) {
  const hxs::TriangleSurface tube = hxs::fixtures::cylinder(3.0, 24, 20);
  expect_deterministic("generate", [&](int threads) {
    hxs_generate_options o;
    hxs_generate_options_init(&o);
    o.threads = threads;
    o.edge_fraction = 0.05;  // a small tet mesh: this checks determinism, not quality
    o.target_hexes = 300;
    o.slices = 16;
    o.optimize_seconds = 0;  // the optimiser pass is time-limited: skipped to keep the result fixed
    hxs_generate_report r;
    hxs_generate_report_init(&r);
    hxs_mesh_t* raw = nullptr;
    EXPECT_EQ(hxs_generate_sweep_arrays(tube.coordinates.data(), tube.num_vertices(),
                                        reinterpret_cast<const hxs_id*>(tube.triangles.data()), tube.num_triangles(),
                                        &o, &raw, &r),
              HXS_OK)
        << hxs_last_error();
    const Mesh result(raw);
    return result ? hash_bytes(&r.min_scaled_jacobian, sizeof(double), mesh_hash(result.get())) : 0;
  }, 1);
}
#endif

}  // namespace
}  // namespace robustness
