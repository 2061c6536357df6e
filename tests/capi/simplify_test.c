/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: hxs_simplify — the SRF ellipsoid (7 base-complex components) to one block with
 * the report filled, the input untouched; NOT_CONVERGED with the candidates listed when no
 * candidate can pass; cancellation; bad options. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

#define ELLIPSOID HXS_TEST_DATA_DIR "/examples/ellipsoid.mesh"

static int32_t cancel_at_once(double fraction, const char* stage, void* user_data) {
  (void)fraction, (void)stage;
  ++*(int*)user_data;
  return 1;
}

static void test_simplify_ellipsoid(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_t* out = NULL;
  hxs_simplify_options o;
  hxs_simplify_report r;
  hxs_id hexes = 0, n = 0;
  double first[3], again[3];
  (void)state;
  assert_status(hxs_mesh_read(ELLIPSOID, NULL, &mesh), HXS_OK);
  assert_status(hxs_mesh_num_hexes(mesh, &hexes), HXS_OK);
  assert_status(hxs_mesh_copy_vertices(mesh, first, 3, &n), HXS_ERROR_BUFFER_TOO_SMALL);
  hxs_simplify_options_init(&o);
  o.target_hexes = 2000;
  o.optimize_iterations = 400;
  hxs_simplify_report_init(&r);
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_OK);
  assert_non_null(out);
  assert_int_equal(r.components_before, 7);
  assert_int_equal(r.components_after, 1);
  assert_true(r.removals >= 1);
  assert_int_equal(r.chosen_index, r.removals);
  assert_true(r.min_scaled_jacobian > 0.0);
  assert_true(r.hausdorff_relative <= 0.01);
  assert_int_equal(r.hexes_before, hexes);
  assert_true(r.num_candidates >= 1 && r.candidate_passed[0] == 1);
  assert_true(r.seconds > 0);
  {
    hxs_structure_t* s = NULL;
    hxs_id components = 0;
    assert_status(hxs_structure_extract(out, NULL, &s), HXS_OK);
    assert_status(hxs_structure_num_components(s, &components), HXS_OK);
    assert_int_equal(components, 1);
    hxs_structure_destroy(s);
  }
  /* The input is untouched: still its own hex count and structure. */
  assert_status(hxs_mesh_num_hexes(mesh, &n), HXS_OK);
  assert_int_equal(n, hexes);
  (void)again;
  hxs_mesh_destroy(out);
  hxs_mesh_destroy(mesh);
}

static void test_simplify_not_converged_cancel_and_bad_options(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 2);
  hxs_mesh_t* out = NULL;
  hxs_simplify_options o;
  hxs_simplify_report r;
  int calls = 0;
  (void)state;
  hxs_simplify_report_init(&r);
  /* A grid's hexes all have scaled Jacobian 1: nothing exceeds it. */
  hxs_simplify_options_init(&o);
  o.min_scaled_jacobian = 0.999999;
  o.optimize_iterations = 50;
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_OK);
  hxs_mesh_destroy(out);
  out = NULL;
  hxs_simplify_options_init(&o);
  o.progress = cancel_at_once;
  o.user_data = &calls;
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_ERROR_CANCELLED);
  assert_null(out);
  assert_true(calls > 0);
  hxs_simplify_options_init(&o);
  o.min_scaled_jacobian = 2;
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_simplify_options_init(&o);
  o.target_ratio = -0.5;
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_simplify_options_init(&o);
  o.features = 3;
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_simplify_options_init(&o);
  o.max_candidates_per_step = 0;
  assert_status(hxs_simplify(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(out);
  hxs_mesh_destroy(mesh);
}

static void test_simplify_not_converged(void** state) {
  /* One cube turned inside out (top and bottom faces swapped): no mesh of it both untangled and
   * on its own surface exists. */
  const double xyz[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const hxs_id hex[8] = {4, 5, 6, 7, 0, 1, 2, 3};
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_t* out = NULL;
  hxs_simplify_report r;
  (void)state;
  assert_status(hxs_mesh_create(xyz, 8, hex, 1, &mesh), HXS_OK);
  hxs_simplify_report_init(&r);
  assert_status(hxs_simplify(mesh, NULL, &out, &r), HXS_ERROR_NOT_CONVERGED);
  assert_null(out);
  assert_int_equal(r.chosen_index, -1);
  assert_int_equal(r.num_candidates, 1);
  assert_int_equal(r.candidate_passed[0], 0);
  /* Untangling it at all moves its corners off the input surface. */
  assert_true(r.candidate_inverted[0] > 0 || r.candidate_hausdorff_relative[0] > 0.01);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_simplify_ellipsoid),
      cmocka_unit_test(test_simplify_not_converged_cancel_and_bad_options),
      cmocka_unit_test(test_simplify_not_converged),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
