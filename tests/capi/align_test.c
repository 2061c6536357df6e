/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: hxs_align — the shipped misaligned lens reaches its aligned twin's 4 components
 * with the same singularity graph and a valid mesh, max_corrections = 0, a mesh without
 * candidates, cancellation, bad options, non-manifold input, the input left untouched. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

#define LENS HXS_TEST_DATA_DIR "/examples/misaligned_lens.vtk"

static hxs_id components_of(const hxs_mesh_t* mesh) {
  hxs_structure_t* s = NULL;
  hxs_id n = -1;
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_OK);
  assert_status(hxs_structure_num_components(s, &n), HXS_OK);
  hxs_structure_destroy(s);
  return n;
}

static void test_lens_is_aligned(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_t* out = NULL;
  hxs_align_report r;
  hxs_id nv = 0, n = 0;
  double* before;
  double* after;
  (void)state;
  assert_status(hxs_mesh_read(LENS, NULL, &mesh), HXS_OK);
  assert_status(hxs_mesh_num_vertices(mesh, &nv), HXS_OK);
  before = (double*)malloc(sizeof(double) * 3 * (size_t)nv);
  after = (double*)malloc(sizeof(double) * 3 * (size_t)nv);
  assert_status(hxs_mesh_copy_vertices(mesh, before, 3 * nv, &n), HXS_OK);
  hxs_align_report_init(&r);
  assert_status(hxs_align(mesh, NULL, &out, &r), HXS_OK);
  assert_non_null(out);
  assert_int_equal(r.components_before, 7);
  assert_int_equal(r.components_after, 4);
  assert_int_equal(components_of(out), 4);
  assert_true(r.corrections >= 1);
  assert_true(r.candidates >= r.corrections);
  assert_int_equal(r.singularity_graph_unchanged, 1);
  assert_int_equal(r.singular_edges_before, r.singular_edges_after);
  assert_int_equal(r.inverted, 0);
  assert_true(r.min_scaled_jacobian > 0.0);
  assert_true(r.hausdorff_relative < 0.01);
  assert_true(r.seconds > 0.0);
  /* The input is untouched. */
  assert_status(hxs_mesh_copy_vertices(mesh, after, 3 * nv, &n), HXS_OK);
  assert_memory_equal(before, after, sizeof(double) * 3 * (size_t)nv);
  assert_int_equal(components_of(mesh), 7);
  free(before);
  free(after);
  hxs_mesh_destroy(out);
  hxs_mesh_destroy(mesh);
}

static void test_no_corrections(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_t* grid = hxs_test_grid(2, 2, 2);
  hxs_mesh_t* out = NULL;
  hxs_align_options o;
  hxs_align_report r;
  (void)state;
  assert_status(hxs_mesh_read(LENS, NULL, &mesh), HXS_OK);
  hxs_align_options_init(&o);
  assert_int_equal(o.max_corrections, -1);
  assert_int_equal(o.target_hexes, 0);
  assert_int_equal(o.seed, 1);
  assert_int_equal(o.optimize, 1);
  o.max_corrections = 0;
  hxs_align_report_init(&r);
  assert_status(hxs_align(mesh, &o, &out, &r), HXS_OK);
  assert_int_equal(r.corrections, 0);
  assert_int_equal(r.components_after, 7);
  hxs_mesh_destroy(out);
  /* A grid has no misalignment candidate: re-parameterised only. */
  assert_status(hxs_align(grid, NULL, &out, &r), HXS_OK);
  assert_int_equal(r.candidates, 0);
  assert_int_equal(r.corrections, 0);
  assert_int_equal(r.components_after, 1);
  hxs_mesh_destroy(out);
  hxs_mesh_destroy(grid);
  hxs_mesh_destroy(mesh);
}

static int32_t cancel_at_once(double fraction, const char* stage, void* user_data) {
  (void)fraction, (void)stage;
  ++*(int*)user_data;
  return 1;
}

static void test_cancel_bad_options_and_bad_mesh(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_t* out = NULL;
  hxs_mesh_t* bad = NULL;
  hxs_align_options o;
  hxs_align_report r;
  int calls = 0;
  /* Two unit cubes sharing one edge (vertices 1 and 5 of the first are 0 and 4 of the second
   * turned by 90 degrees): not manifold. */
  const double xyz[3 * 14] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,
                              2, 0, 0, 2, -1, 0, 1, -1, 0, 2, 0, 1, 2, -1, 1, 1, -1, 1};
  const hxs_id hexes[16] = {0, 1, 2, 3, 4, 5, 6, 7, 1, 8, 9, 10, 5, 11, 12, 13};
  (void)state;
  assert_status(hxs_mesh_read(LENS, NULL, &mesh), HXS_OK);
  hxs_align_report_init(&r);
  hxs_align_options_init(&o);
  o.progress = cancel_at_once;
  o.user_data = &calls;
  assert_status(hxs_align(mesh, &o, &out, &r), HXS_ERROR_CANCELLED);
  assert_null(out);
  assert_true(calls > 0);
  hxs_align_options_init(&o);
  o.max_corrections = -2;
  assert_status(hxs_align(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_align_options_init(&o);
  o.target_hexes = -1;
  assert_status(hxs_align(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_align_options_init(&o);
  o.optimize = 2;
  assert_status(hxs_align(mesh, &o, &out, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_align_options_init(&o);
  o.boundary = 9;
  assert_status(hxs_align(mesh, &o, &out, &r), HXS_ERROR_OUT_OF_RANGE);
  assert_null(out);
  assert_true(hxs_last_error()[0] != '\0');
  assert_status(hxs_mesh_create(xyz, 14, hexes, 2, &bad), HXS_OK);
  assert_status(hxs_align(bad, NULL, &out, &r), HXS_ERROR_INVALID_MESH);
  assert_true(strstr(hxs_last_error(), "manifold") != NULL);
  assert_null(out);
  hxs_mesh_destroy(bad);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_lens_is_aligned),
      cmocka_unit_test(test_no_corrections),
      cmocka_unit_test(test_cancel_bad_options_and_bad_mesh),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
