// SPDX-License-Identifier: BSD-3-Clause
// Cancellation and the memory budget (issue 14, item 13). Every long operation of the C API
// is run once to count its progress calls, then cancelled at the middle one: it must return
// HXS_ERROR_CANCELLED with no output and the input untouched (leaks are what the ASan/LSan
// stage of scripts/test checks on this same test). Then its memory_limit_bytes: a limit below
// the estimate fails cleanly with HXS_ERROR_OUT_OF_MEMORY, a generous one changes nothing.
#include <gtest/gtest.h>

#include <functional>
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

struct Counter {
  int calls = 0;
  int cancel_at = -1;  // cancel on this call (0-based); -1: never
};

int32_t count_and_cancel(double, const char*, void* data) {
  Counter& c = *static_cast<Counter*>(data);
  return c.calls++ == c.cancel_at ? 1 : 0;
}

// An operation with its progress hooked to `c` and its memory limit; returns its status and
// whether it produced an output (a handle or written values).
struct Outcome {
  hxs_status status;
  bool output;
};
using LongOperation = std::function<Outcome(Counter& c, size_t memory_limit)>;

// A mesh-to-mesh operation (optimise, remesh) with 300 iterations on 2 threads, `tune`d.
template <class Options, class Report, class Call>
Outcome mesh_operation(const hxs_mesh_t* mesh, Counter& c, size_t limit, void (*init)(Options*),
                       void (*init_report)(Report*), void (*tune)(Options&), Call call) {
  Options o;
  init(&o);
  o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
  o.max_iterations = 300, o.threads = 2;
  tune(o);
  Report r;
  init_report(&r);
  hxs_mesh_t* out = nullptr;
  const hxs_status st = call(mesh, &o, &out, &r);
  const bool made = out != nullptr;
  hxs_mesh_destroy(out);
  return Outcome{st, made};
}

struct Case {
  std::string name;
  LongOperation run;
};

std::vector<Case> cases(const hxs_mesh_t* mesh) {
  std::vector<Case> all;
  all.push_back({"structure", [mesh](Counter& c, size_t limit) {
                   hxs_structure_options o;
                   hxs_structure_options_init(&o);
                   o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
                   hxs_structure_t* s = nullptr;
                   const hxs_status st = hxs_structure_extract(mesh, &o, &s);
                   const bool made = s != nullptr;
                   hxs_structure_destroy(s);
                   return Outcome{st, made};
                 }});
  all.push_back({"quality", [mesh](Counter& c, size_t limit) {
                   hxs_quality_options o;
                   hxs_quality_options_init(&o);
                   o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit, o.threads = 2;
                   hxs_quality_report r;
                   hxs_quality_report_init(&r);
                   r.num_hexes = -7;  // untouched unless the call succeeds
                   const hxs_status st = hxs_quality_evaluate(mesh, &o, &r);
                   return Outcome{st, r.num_hexes != -7};
                 }});
  all.push_back({"quality_per_hex", [mesh](Counter& c, size_t limit) {
                   hxs_quality_options o;
                   hxs_quality_options_init(&o);
                   o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
                   hxs_id n = 0;
                   hxs_quality_copy_per_hex(mesh, HXS_METRIC_SCALED_JACOBIAN, nullptr, nullptr, 0, &n);
                   std::vector<double> v(static_cast<size_t>(n), -7.0);
                   const hxs_status st = hxs_quality_copy_per_hex(mesh, HXS_METRIC_SCALED_JACOBIAN, &o, v.data(), n, &n);
                   return Outcome{st, v[0] != -7.0};
                 }});
  all.push_back({"optimize", [mesh](Counter& c, size_t limit) {
                   return mesh_operation(mesh, c, limit, hxs_optimize_options_init, hxs_optimize_report_init,
                                         +[](hxs_optimize_options&) {}, hxs_optimize);
                 }});
  all.push_back({"remesh", [mesh](Counter& c, size_t limit) {
                   return mesh_operation(mesh, c, limit, hxs_remesh_options_init, hxs_remesh_report_init,
                                         +[](hxs_remesh_options& o) { o.target_hexes = 2000; }, hxs_remesh);
                 }});
  all.push_back({"dataset", [mesh](Counter& c, size_t limit) {
                   hxs_dataset_options o;
                   hxs_dataset_options_init(&o);
                   o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
                   o.alpha = 2, o.beta = 1, o.threads = 2;
                   hxs_dataset_t* d = nullptr;
                   const hxs_status st = hxs_dataset_generate(mesh, &o, &d);
                   const bool made = d != nullptr;
                   hxs_dataset_destroy(d);
                   return Outcome{st, made};
                 }});
  if (hxs_has_feature(HXS_FEATURE_STUDY_EIGENVALUES))
    all.push_back({"dataset_evaluate", [mesh](Counter& c, size_t limit) {
                     hxs_dataset_options d;
                     hxs_dataset_options_init(&d);
                     d.alpha = 1, d.beta = 0;
                     hxs_dataset_t* data = nullptr;
                     EXPECT_EQ(hxs_dataset_generate(mesh, &d, &data), HXS_OK);
                     hxs_study_options o;
                     hxs_study_options_init(&o);
                     o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
                     o.applications = "poisson", o.threads = 2;
                     hxs_id rows = 0, n = 0;
                     hxs_dataset_num_samples(data, &rows);
                     rows = rows < 3 ? rows : 3;
                     hxs_dataset_evaluate(data, 0, rows, &o, nullptr, 0, &n);
                     std::vector<double> v(static_cast<size_t>(n), -7.0);
                     const hxs_status st = hxs_dataset_evaluate(data, 0, rows, &o, v.data(), n, &n);
                     hxs_dataset_destroy(data);
                     return Outcome{st, !v.empty() && v[0] != -7.0};
                   }});
  return all;
}

void check_cancel_and_budget(const std::string& name, const LongOperation& run, const hxs_mesh_t* mesh) {
  SCOPED_TRACE(name);
  const uint64_t before = mesh ? mesh_hash(mesh) : 0;
  Counter warm, full;  // the first run may also build the mesh's cached topology (with progress)
  run(warm, 0);
  const Outcome done = run(full, 0);
  ASSERT_EQ(done.status, HXS_OK) << hxs_last_error();
  ASSERT_TRUE(done.output);
  ASSERT_GE(full.calls, 2) << "no progress to cancel in the middle of";

  Counter middle;
  middle.cancel_at = full.calls / 2;
  const Outcome cancelled = run(middle, 0);
  EXPECT_EQ(cancelled.status, HXS_ERROR_CANCELLED) << "cancelled at call " << middle.cancel_at << " of " << full.calls;
  EXPECT_FALSE(cancelled.output);
  EXPECT_NE(std::string(hxs_last_error()).find("cancel"), std::string::npos) << hxs_last_error();
  EXPECT_EQ(middle.calls, middle.cancel_at + 1) << "the call went on reporting after it was cancelled";

  Counter small;
  const Outcome refused = run(small, 1024);
  EXPECT_EQ(refused.status, HXS_ERROR_OUT_OF_MEMORY);
  EXPECT_FALSE(refused.output);
  EXPECT_NE(std::string(hxs_last_error()).find("memory limit"), std::string::npos) << hxs_last_error();
  EXPECT_EQ(small.calls, 0) << "work started before the memory check";

  Counter roomy;
  EXPECT_EQ(run(roomy, size_t{8} << 30).status, HXS_OK) << hxs_last_error();
  if (mesh) EXPECT_EQ(mesh_hash(mesh), before);
}

TEST(Cancellation, EveryLongOperationStopsInTheMiddleAndHonoursItsMemoryLimit) {
  const Mesh mesh = read(kData + "/examples/cube_216.vtk");
  ASSERT_TRUE(mesh) << hxs_last_error();
  for (const Case& c : cases(mesh.get())) check_cancel_and_budget(c.name, c.run, mesh.get());
}

// Simplify and align need a mesh with something to do: the shipped lens (7 components, two
// misaligned singular edges).
TEST(Cancellation, SimplifyAndAlignStopInTheMiddleAndHonourTheirMemoryLimit) {
  const Mesh lens = read(kData + "/examples/misaligned_lens.vtk");
  ASSERT_TRUE(lens) << hxs_last_error();
  const hxs_mesh_t* mesh = lens.get();
  check_cancel_and_budget("simplify", [mesh](Counter& c, size_t limit) {
    hxs_simplify_options o;
    hxs_simplify_options_init(&o);
    o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
    o.max_removals = 2, o.optimize_iterations = 200, o.threads = 2;
    hxs_simplify_report r;
    hxs_simplify_report_init(&r);
    hxs_mesh_t* out = nullptr;
    const hxs_status st = hxs_simplify(mesh, &o, &out, &r);
    const bool made = out != nullptr;
    hxs_mesh_destroy(out);
    return Outcome{st, made};
  }, mesh);
  check_cancel_and_budget("align", [mesh](Counter& c, size_t limit) {
    return mesh_operation(mesh, c, limit, hxs_align_options_init, hxs_align_report_init,
                          +[](hxs_align_options&) {}, hxs_align);
  }, mesh);
}

TEST(MemoryLimit, TheMessageSaysWhatWasNeeded) {
  const Mesh mesh = read(kData + "/examples/ellipsoid.mesh");
  ASSERT_TRUE(mesh);
  hxs_dataset_options o;
  hxs_dataset_options_init(&o);  // defaults: 11 * 8 * (1 + 10 * 8) samples of 7293 vertices
  o.memory_limit_bytes = size_t{256} << 20;
  hxs_dataset_t* d = nullptr;
  EXPECT_EQ(hxs_dataset_generate(mesh.get(), &o, &d), HXS_ERROR_OUT_OF_MEMORY);
  EXPECT_EQ(d, nullptr);
  const std::string message = hxs_last_error();
  EXPECT_NE(message.find("the perturbed dataset needs about"), std::string::npos) << message;
  EXPECT_NE(message.find("memory limit of 256 MiB"), std::string::npos) << message;
}

#if HXS_TEST_GENERATE
TEST(Cancellation, GenerationStopsInTheMiddleAndHonoursItsMemoryLimit) {
  const hxs::TriangleSurface tube = hxs::fixtures::cylinder(3.0, 24, 20);
  check_cancel_and_budget(
      "generate",
      [&](Counter& c, size_t limit) {
        hxs_generate_options o;
        hxs_generate_options_init(&o);
        o.progress = count_and_cancel, o.user_data = &c, o.memory_limit_bytes = limit;
        o.edge_fraction = 0.05, o.target_hexes = 300, o.slices = 16, o.optimize_seconds = 0;
        hxs_generate_report r;
        hxs_generate_report_init(&r);
        hxs_mesh_t* out = nullptr;
        const hxs_status st = hxs_generate_sweep_arrays(tube.coordinates.data(), tube.num_vertices(),
                                                        reinterpret_cast<const hxs_id*>(tube.triangles.data()),
                                                        tube.num_triangles(), &o, &out, &r);
        const bool made = out != nullptr;
        hxs_mesh_destroy(out);
        return Outcome{st, made};
      },
      nullptr);
}
#endif

}  // namespace
}  // namespace robustness
