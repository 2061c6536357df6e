/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: library basics, mesh creation, counts, copies, validation. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

/* hxs_set_error: the bindings' way to report their own argument errors through
 * hxs_last_error(); it returns the status it is given. */
static void test_set_error_records_the_message(void** state) {
  (void)state;
  assert_int_equal(hxs_set_error(HXS_ERROR_INVALID_ARGUMENT, "hexes has shape (7, 2), expected (8, n)"),
                   HXS_ERROR_INVALID_ARGUMENT);
  assert_string_equal(hxs_last_error(), "hexes has shape (7, 2), expected (8, n)");
  assert_int_equal(hxs_set_error(HXS_OK, NULL), HXS_OK);
  assert_string_equal(hxs_last_error(), "unknown error");
}

static void test_version_matches_header(void** state) {
  (void)state;
  assert_int_equal(hxs_version(), HXS_VERSION);
  assert_string_equal(hxs_version_string(), HXS_VERSION_STRING);
  assert_int_equal(HXS_VERSION, HXS_VERSION_MAJOR * 10000 + HXS_VERSION_MINOR * 100 + HXS_VERSION_PATCH);
}

static void test_every_status_has_a_string(void** state) {
  hxs_status s;
  (void)state;
  for (s = HXS_OK; s <= HXS_ERROR_INTERNAL; ++s) {
    assert_non_null(hxs_status_string(s));
    assert_string_not_equal(hxs_status_string(s), "HXS_ERROR_UNKNOWN");
  }
  assert_string_equal(hxs_status_string(HXS_ERROR_FORMAT), "HXS_ERROR_FORMAT");
  assert_string_equal(hxs_status_string(999), "HXS_ERROR_UNKNOWN");
  assert_string_equal(hxs_status_string(-1), "HXS_ERROR_UNKNOWN");
}

static void test_features(void** state) {
  (void)state;
  /* the build configuration says which parts are in */
  assert_int_equal(hxs_has_feature(HXS_FEATURE_VTU), HXS_EXPECT_VTU);
  assert_int_equal(hxs_has_feature(HXS_FEATURE_SURFACES), HXS_EXPECT_SURFACES);
  assert_int_equal(hxs_has_feature(0), 0);
  assert_int_equal(hxs_has_feature(12345), 0);
}

static void test_destroy_null_is_harmless(void** state) {
  (void)state;
  hxs_mesh_destroy(NULL);
  hxs_surface_destroy(NULL);
  hxs_free(NULL);
  hxs_read_options_init(NULL);
  hxs_write_options_init(NULL);
  hxs_validation_report_init(NULL);
}

static void test_create_and_count(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 3, 4);
  hxs_id n = -1;
  (void)state;
  assert_non_null(mesh);
  assert_status(hxs_mesh_num_vertices(mesh, &n), HXS_OK);
  assert_int_equal(n, 3 * 4 * 5);
  assert_status(hxs_mesh_num_hexes(mesh, &n), HXS_OK);
  assert_int_equal(n, 24);
  assert_status(hxs_mesh_num_edges(mesh, &n), HXS_OK);
  assert_int_equal(n, 2 * 4 * 5 + 3 * 3 * 5 + 3 * 4 * 4);
  assert_status(hxs_mesh_num_quads(mesh, &n), HXS_OK);
  assert_int_equal(n, 3 * 3 * 4 + 2 * 4 * 4 + 2 * 3 * 5);
  assert_status(hxs_mesh_num_boundary_quads(mesh, &n), HXS_OK);
  assert_int_equal(n, 2 * (2 * 3 + 3 * 4 + 2 * 4));
  hxs_mesh_destroy(mesh);
}

static void test_create_bad_arguments(void** state) {
  hxs_mesh_t* mesh = (hxs_mesh_t*)&mesh; /* must be reset to NULL on failure */
  double xyz[24];
  hxs_id hex[8] = {0, 1, 2, 3, 4, 5, 6, 8};
  (void)state;
  memcpy(xyz, hxs_test_cube_xyz, sizeof xyz);
  assert_status(hxs_mesh_create(xyz, 8, hex, 1, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_create(NULL, 8, hxs_test_cube_hex, 1, &mesh), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(mesh);
  assert_status(hxs_mesh_create(xyz, 8, NULL, 1, &mesh), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_create(xyz, -1, hxs_test_cube_hex, 1, &mesh), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_create(xyz, 8, hxs_test_cube_hex, -5, &mesh), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_create(xyz, 8, hex, 1, &mesh), HXS_ERROR_OUT_OF_RANGE);
  assert_non_null(strstr(hxs_last_error(), "vertex 8"));
  hex[7] = -3;
  assert_status(hxs_mesh_create(xyz, 8, hex, 1, &mesh), HXS_ERROR_OUT_OF_RANGE);
  xyz[4] = NAN;
  assert_status(hxs_mesh_create(xyz, 8, hxs_test_cube_hex, 1, &mesh), HXS_ERROR_INVALID_MESH);
  assert_non_null(strstr(hxs_last_error(), "vertex 1"));
  xyz[4] = INFINITY;
  assert_status(hxs_mesh_create(xyz, 8, hxs_test_cube_hex, 1, &mesh), HXS_ERROR_INVALID_MESH);
  assert_null(mesh);
  /* An empty mesh is legal. */
  assert_status(hxs_mesh_create(NULL, 0, NULL, 0, &mesh), HXS_OK);
  assert_non_null(mesh);
  hxs_mesh_destroy(mesh);
}

static void test_input_arrays_are_copied(void** state) {
  double xyz[24];
  hxs_id hex[8];
  double out[24];
  hxs_id out_hex[8];
  hxs_id required = 0;
  hxs_mesh_t* mesh = NULL;
  (void)state;
  memcpy(xyz, hxs_test_cube_xyz, sizeof xyz);
  memcpy(hex, hxs_test_cube_hex, sizeof hex);
  assert_status(hxs_mesh_create(xyz, 8, hex, 1, &mesh), HXS_OK);
  xyz[0] = 42.0;
  hex[0] = 7;
  assert_status(hxs_mesh_copy_vertices(mesh, out, 24, &required), HXS_OK);
  assert_int_equal(required, 24);
  assert_double_near(out[0], 0.0, 0.0, 0.0);
  assert_status(hxs_mesh_copy_hexes(mesh, out_hex, 8, &required), HXS_OK);
  assert_int_equal(out_hex[0], 0);
  hxs_mesh_destroy(mesh);
}

static void test_copy_protocol(void** state) {
  hxs_mesh_t* mesh = hxs_test_cube();
  hxs_id required = -1;
  hxs_id ids[32];
  double xyz[24];
  (void)state;
  /* size query */
  assert_status(hxs_mesh_copy_hexes(mesh, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 8);
  /* too small: status, required size, buffer untouched */
  memset(ids, 0x5a, sizeof ids);
  required = -1;
  assert_status(hxs_mesh_copy_hexes(mesh, ids, 7, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_int_equal(required, 8);
  assert_int_equal(ids[0], 0x5a5a5a5a5a5a5a5aLL);
  assert_status(hxs_mesh_copy_vertices(mesh, xyz, -1, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  /* both NULL */
  assert_status(hxs_mesh_copy_hexes(mesh, NULL, 0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  /* buffer with NULL out_required is fine */
  assert_status(hxs_mesh_copy_hexes(mesh, ids, 8, NULL), HXS_OK);
  assert_int_equal(ids[7], 7);
  /* boundary quads: 6 faces of the cube, outward */
  assert_status(hxs_mesh_copy_boundary_quads(mesh, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 24);
  assert_status(hxs_mesh_copy_boundary_quads(mesh, ids, 32, &required), HXS_OK);
  hxs_mesh_destroy(mesh);
}

static void test_null_handles(void** state) {
  hxs_id n = 0;
  double box[6];
  size_t size = 0;
  hxs_validation_report report;
  hxs_mesh_t* mesh = hxs_test_cube();
  (void)state;
  assert_status(hxs_mesh_num_vertices(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_num_hexes(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_num_edges(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_num_quads(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_num_boundary_quads(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_copy_vertices(NULL, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_copy_hexes(NULL, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_copy_boundary_quads(NULL, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_get_bounding_box(NULL, box), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_copy_read_notes(NULL, NULL, 0, &size), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_num_arrays(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  hxs_validation_report_init(&report);
  assert_status(hxs_mesh_validate(NULL, &report), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_copy_problems(NULL, 0, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_write(NULL, "x.vtk", NULL), HXS_ERROR_INVALID_HANDLE);
  /* a foreign pointer */
  assert_status(hxs_mesh_num_vertices((const hxs_mesh_t*)box, &n), HXS_ERROR_INVALID_HANDLE);
  /* NULL out pointers */
  assert_status(hxs_mesh_num_vertices(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_num_hexes(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_num_edges(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_num_quads(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_num_boundary_quads(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_get_bounding_box(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_num_arrays(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_validate(mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_write(mesh, NULL, NULL), HXS_ERROR_INVALID_ARGUMENT);
  hxs_mesh_destroy(mesh);
}

static void test_bounding_box(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(3, 1, 2);
  double box[6];
  (void)state;
  assert_status(hxs_mesh_get_bounding_box(mesh, box), HXS_OK);
  assert_double_near(box[0], 0, 0, 0);
  assert_double_near(box[3], 3, 0, 0);
  assert_double_near(box[4], 1, 0, 0);
  assert_double_near(box[5], 2, 0, 0);
  hxs_mesh_destroy(mesh);
}

static void test_validation_report(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 2);
  hxs_validation_report report;
  hxs_id ids[4];
  hxs_id required = 0;
  int k;
  (void)state;
  hxs_validation_report_init(&report);
  assert_status(hxs_mesh_validate(mesh, &report), HXS_OK);
  assert_int_equal(report.valid, 1);
  assert_int_equal(report.topology_checked, 1);
  for (k = 0; k < HXS_PROBLEM_COUNT; ++k) {
    assert_int_equal(report.num_problems[k], 0);
    assert_non_null(hxs_problem_string(k));
  }
  assert_null(hxs_problem_string(HXS_PROBLEM_COUNT));
  assert_int_equal(report.euler_volume, 1);
  assert_int_equal(report.euler_boundary, 2);
  assert_int_equal(report.genus, 0);
  assert_int_equal(report.num_boundary_quads, 24);
  assert_status(hxs_mesh_copy_problems(mesh, HXS_PROBLEM_INVERTED_HEX, ids, 4, &required), HXS_OK);
  assert_int_equal(required, 0);
  assert_status(hxs_mesh_copy_problems(mesh, HXS_PROBLEM_COUNT, ids, 4, &required), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_mesh_copy_problems(mesh, -1, ids, 4, &required), HXS_ERROR_OUT_OF_RANGE);
  /* struct_size 0 and too large */
  report.struct_size = 0;
  assert_status(hxs_mesh_validate(mesh, &report), HXS_ERROR_VERSION_MISMATCH);
  report.struct_size = sizeof(report) + 8;
  assert_status(hxs_mesh_validate(mesh, &report), HXS_ERROR_VERSION_MISMATCH);
  hxs_mesh_destroy(mesh);
}

static void test_inverted_mesh_is_reported(void** state) {
  static const hxs_id flipped[8] = {4, 5, 6, 7, 0, 1, 2, 3};
  hxs_mesh_t* mesh = NULL;
  hxs_validation_report report;
  hxs_id ids[2];
  hxs_id required = 0;
  (void)state;
  assert_status(hxs_mesh_create(hxs_test_cube_xyz, 8, flipped, 1, &mesh), HXS_OK);
  hxs_validation_report_init(&report);
  assert_status(hxs_mesh_validate(mesh, &report), HXS_OK);
  assert_int_equal(report.valid, 0);
  assert_int_equal(report.num_problems[HXS_PROBLEM_INVERTED_HEX], 1);
  assert_status(hxs_mesh_copy_problems(mesh, HXS_PROBLEM_INVERTED_HEX, ids, 2, &required), HXS_OK);
  assert_int_equal(required, 1);
  assert_int_equal(ids[0], 0);
  hxs_mesh_destroy(mesh);
}

static void test_repeated_vertex_topology_fails_cleanly(void** state) {
  static const hxs_id repeated[8] = {0, 1, 2, 3, 4, 5, 6, 6};
  hxs_mesh_t* mesh = NULL;
  hxs_id n = 0;
  hxs_validation_report report;
  (void)state;
  assert_status(hxs_mesh_create(hxs_test_cube_xyz, 8, repeated, 1, &mesh), HXS_OK);
  assert_status(hxs_mesh_num_edges(mesh, &n), HXS_ERROR_INVALID_MESH);
  assert_non_null(strstr(hxs_last_error(), "hex 0"));
  hxs_validation_report_init(&report);
  assert_status(hxs_mesh_validate(mesh, &report), HXS_OK);
  assert_int_equal(report.topology_checked, 0);
  assert_int_equal(report.num_problems[HXS_PROBLEM_DEGENERATE_HEX], 1);
  hxs_mesh_destroy(mesh);
}

static void test_last_error_is_kept_on_success(void** state) {
  hxs_mesh_t* mesh = hxs_test_cube();
  hxs_id n = 0;
  (void)state;
  assert_status(hxs_mesh_num_vertices(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_num_vertices(mesh, &n), HXS_OK);
  assert_non_null(strstr(hxs_last_error(), "NULL"));
  hxs_mesh_destroy(mesh);
}

static void test_read_notes_and_arrays_of_created_mesh(void** state) {
  hxs_mesh_t* mesh = hxs_test_cube();
  char text[4];
  size_t required = 0;
  hxs_id n = -1;
  const char* name = NULL;
  int32_t on_cells = 0, components = 0;
  (void)state;
  assert_status(hxs_mesh_copy_read_notes(mesh, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 1);
  assert_status(hxs_mesh_copy_read_notes(mesh, text, sizeof text, &required), HXS_OK);
  assert_string_equal(text, "");
  assert_status(hxs_mesh_copy_read_notes(mesh, text, 0, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_status(hxs_mesh_num_arrays(mesh, &n), HXS_OK);
  assert_int_equal(n, 0);
  assert_status(hxs_mesh_get_array_info(mesh, 0, &name, &on_cells, &components), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_mesh_copy_array(mesh, 0, NULL, 0, &n), HXS_ERROR_OUT_OF_RANGE);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_version_matches_header),
      cmocka_unit_test(test_set_error_records_the_message),
      cmocka_unit_test(test_every_status_has_a_string),
      cmocka_unit_test(test_features),
      cmocka_unit_test(test_destroy_null_is_harmless),
      cmocka_unit_test(test_create_and_count),
      cmocka_unit_test(test_create_bad_arguments),
      cmocka_unit_test(test_input_arrays_are_copied),
      cmocka_unit_test(test_copy_protocol),
      cmocka_unit_test(test_null_handles),
      cmocka_unit_test(test_bounding_box),
      cmocka_unit_test(test_validation_report),
      cmocka_unit_test(test_inverted_mesh_is_reported),
      cmocka_unit_test(test_repeated_vertex_topology_fails_cleanly),
      cmocka_unit_test(test_last_error_is_kept_on_success),
      cmocka_unit_test(test_read_notes_and_arrays_of_created_mesh),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
