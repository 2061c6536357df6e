/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: hxs_optimize and hxs_remesh — happy paths on a tangled grid and a real mesh,
 * the report, NOT_CONVERGED without accept_inverted (no mesh, report filled), cancellation,
 * bad options, and the input left untouched. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

#define STRESS HXS_SHARED_DATA_DIR "/hex/livesu2015_edgecone/block_stresstest_in.mesh"

/* A 4x4x4 grid with interior vertex (2,2,2) pushed through its neighbours: inverted hexes. */
static hxs_mesh_t* tangled_grid(void) {
  const hxs_id n = 4;
  double xyz[3 * 125];
  hxs_id hexes[8 * 64];
  hxs_id i, j, k, h = 0, v = 0;
  hxs_mesh_t* mesh = NULL;
  for (k = 0; k <= n; ++k)
    for (j = 0; j <= n; ++j)
      for (i = 0; i <= n; ++i, ++v) {
        xyz[3 * v] = (double)i, xyz[3 * v + 1] = (double)j, xyz[3 * v + 2] = (double)k;
      }
  xyz[3 * (2 + 5 * (2 + 5 * 2))] += 1.6;
  for (k = 0; k < n; ++k)
    for (j = 0; j < n; ++j)
      for (i = 0; i < n; ++i, ++h) {
        const hxs_id a = i + 5 * (j + 5 * k);
        const hxs_id c[8] = {a, a + 1, a + 6, a + 5, a + 25, a + 26, a + 31, a + 30};
        memcpy(&hexes[8 * h], c, sizeof c);
      }
  assert_status(hxs_mesh_create(xyz, 125, hexes, 64, &mesh), HXS_OK);
  return mesh;
}

static void test_optimize_untangles(void** state) {
  hxs_mesh_t* mesh = tangled_grid();
  hxs_mesh_t* out = NULL;
  hxs_optimize_report r;
  double before[3 * 125], after[3 * 125];
  hxs_id n = 0;
  (void)state;
  assert_status(hxs_mesh_copy_vertices(mesh, before, 3 * 125, &n), HXS_OK);
  hxs_optimize_report_init(&r);
  assert_status(hxs_optimize(mesh, NULL, &out, &r), HXS_OK);
  assert_non_null(out);
  assert_true(r.inverted_before > 0);
  assert_int_equal(r.inverted, 0);
  assert_true(r.min_scaled_jacobian > 0.95);
  assert_true(r.min_scaled_jacobian_before < 0.0);
  assert_true(r.iterations > 0);
  assert_true(r.hausdorff_relative < 1e-9);
  /* The input is untouched. */
  assert_status(hxs_mesh_copy_vertices(mesh, after, 3 * 125, &n), HXS_OK);
  assert_memory_equal(before, after, sizeof before);
  hxs_mesh_destroy(out);
  hxs_mesh_destroy(mesh);
}

static void test_optimize_not_converged_returns_no_mesh(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_t* out = (hxs_mesh_t*)&mesh; /* must be reset to NULL */
  hxs_optimize_options o;
  hxs_optimize_report r;
  (void)state;
  assert_status(hxs_mesh_read(STRESS, NULL, &mesh), HXS_OK);
  hxs_optimize_options_init(&o);
  o.max_iterations = 1;
  hxs_optimize_report_init(&r);
  assert_status(hxs_optimize(mesh, &o, &out, &r), HXS_ERROR_NOT_CONVERGED);
  assert_null(out);
  assert_true(r.inverted > 0); /* the report is filled anyway */
  assert_true(r.stopped_by_limit == 1);
  assert_true(strstr(hxs_last_error(), "still inverted") != NULL);
  o.accept_inverted = 1;
  assert_status(hxs_optimize(mesh, &o, &out, &r), HXS_OK);
  assert_non_null(out);
  hxs_mesh_destroy(out);
  hxs_mesh_destroy(mesh);
}

static int32_t cancel_at_once(double fraction, const char* stage, void* user_data) {
  (void)fraction, (void)stage;
  ++*(int*)user_data;
  return 1;
}

static void test_cancel_and_bad_options(void** state) {
  hxs_mesh_t* mesh = tangled_grid();
  hxs_mesh_t* out = NULL;
  hxs_optimize_options o;
  hxs_remesh_options ro;
  hxs_optimize_report r;
  hxs_remesh_report rr;
  int calls = 0;
  (void)state;
  hxs_optimize_report_init(&r);
  hxs_remesh_report_init(&rr);
  hxs_optimize_options_init(&o);
  o.progress = cancel_at_once;
  o.user_data = &calls;
  assert_status(hxs_optimize(mesh, &o, &out, &r), HXS_ERROR_CANCELLED);
  assert_null(out);
  assert_true(calls > 0);
  hxs_optimize_options_init(&o);
  o.boundary = 7;
  assert_status(hxs_optimize(mesh, &o, &out, &r), HXS_ERROR_OUT_OF_RANGE);
  hxs_optimize_options_init(&o);
  o.feature_angle_degrees = -1;
  assert_status(hxs_optimize(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_optimize_options_init(&o);
  o.max_iterations = 0;
  assert_status(hxs_optimize(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_remesh_options_init(&ro);
  ro.target_hexes = -5;
  assert_status(hxs_remesh(mesh, &ro, &out, &rr), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(out);
  hxs_mesh_destroy(mesh);
}

static void test_remesh_grid_to_target(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 2);
  hxs_mesh_t* out = NULL;
  hxs_remesh_options o;
  hxs_remesh_report r;
  hxs_id hexes = 0;
  (void)state;
  hxs_remesh_options_init(&o);
  assert_int_equal(o.target_hexes, 0);
  assert_int_equal(o.optimize, 1);
  assert_int_equal(o.boundary, HXS_BOUNDARY_SURFACE_FEATURES);
  o.target_hexes = 64;
  hxs_remesh_report_init(&r);
  assert_status(hxs_remesh(mesh, &o, &out, &r), HXS_OK);
  assert_status(hxs_mesh_num_hexes(out, &hexes), HXS_OK);
  assert_int_equal(hexes, 64);
  assert_int_equal(r.hexes, 64);
  assert_int_equal(r.components_before, 1);
  assert_int_equal(r.components_after, 1);
  assert_true(r.min_scaled_jacobian > 0.999);
  hxs_mesh_destroy(out);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_optimize_untangles),
      cmocka_unit_test(test_optimize_not_converged_returns_no_mesh),
      cmocka_unit_test(test_cancel_and_bad_options),
      cmocka_unit_test(test_remesh_grid_to_target),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
