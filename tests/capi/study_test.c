/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests of the Metric study section: datasets, evaluation, eigenvalues, correlation,
 * Ward clustering and the study handle. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

static int32_t cancel_now(double fraction, const char* stage, void* user_data) {
  (void)fraction;
  (void)stage;
  (void)user_data;
  return 1;
}

static hxs_dataset_t* small_dataset(hxs_mesh_t* mesh) {
  hxs_dataset_options o;
  hxs_dataset_t* d = NULL;
  hxs_dataset_options_init(&o);
  o.alpha = 3;
  o.beta = 2;
  o.seed = 9;
  if (hxs_dataset_generate(mesh, &o, &d) != HXS_OK) return NULL;
  return d;
}

static void dataset_happy_path(void** state) {
  hxs_mesh_t* mesh;
  if (!HXS_EXPECT_STUDY_EIGENVALUES) skip();
  mesh = hxs_test_grid(2, 2, 2);
  hxs_dataset_t* d = small_dataset(mesh);
  hxs_id samples = 0, minimum = 0, vertices = 0, required = 0, columns = 0, i;
  int32_t level = 0, statistic = -1, sub = -1;
  hxs_id parent = 0;
  double* xyz;
  double* values;
  hxs_study_options so;
  const char* key = NULL;
  (void)state;
  assert_non_null(d);
  assert_status(hxs_dataset_num_samples(d, &samples), HXS_OK);
  assert_status(hxs_dataset_num_minimum_samples(d, &minimum), HXS_OK);
  assert_true(minimum > 0 && samples > minimum);
  assert_status(hxs_mesh_num_vertices(mesh, &vertices), HXS_OK);
  assert_int_equal(vertices, 27);
  assert_status(hxs_dataset_get_sample(d, 0, &level, &statistic, &sub, &parent), HXS_OK);
  assert_int_equal(level, 1);
  assert_int_equal(parent, HXS_ID_INVALID);
  assert_status(hxs_dataset_get_sample(d, samples - 1, &level, &statistic, &sub, &parent), HXS_OK);
  assert_int_equal(level, 2);
  assert_true(parent >= 0 && parent < minimum);
  assert_true(statistic >= 0 && statistic < HXS_STATISTIC_COUNT);
  /* Coordinates: size query, too small (untouched), then the copy. */
  assert_status(hxs_dataset_copy_sample_coordinates(d, 0, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 81);
  xyz = (double*)malloc(sizeof(double) * 81);
  xyz[0] = -7;
  assert_status(hxs_dataset_copy_sample_coordinates(d, 0, xyz, 80, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_double_near(xyz[0], -7, 0, 0);
  assert_status(hxs_dataset_copy_sample_coordinates(d, 0, xyz, 81, &required), HXS_OK);
  assert_true(xyz[0] >= -0.5 && xyz[0] <= 0.5); /* vertex 0 stays in its bounding sphere */
  free(xyz);
  /* Evaluation: 38 statistics + 2 per application. */
  hxs_study_options_init(&so);
  so.applications = "poisson";
  assert_status(hxs_study_num_columns(&so, &columns), HXS_OK);
  assert_int_equal(columns, 40);
  assert_status(hxs_study_column_key(39, &so, &key), HXS_OK);
  assert_string_equal(key, "min_eigen_poisson");
  assert_status(hxs_study_column_key(20, &so, &key), HXS_OK);
  assert_string_equal(key, "min_scaled_jacobian");
  values = (double*)malloc(sizeof(double) * 2 * 40);
  assert_status(hxs_dataset_evaluate(d, minimum, 2, &so, values, 80, &required), HXS_OK);
  for (i = 0; i < 2; ++i) {
    assert_true(values[40 * i + 20] > 0); /* min scaled Jacobian */
    assert_true(values[40 * i + 39] > 0 && values[40 * i + 38] > values[40 * i + 39]);
  }
  assert_status(hxs_dataset_evaluate(d, samples - 1, 2, &so, values, 80, &required), HXS_ERROR_OUT_OF_RANGE);
  free(values);
  assert_status(hxs_dataset_write(d, HXS_TEST_OUTPUT_DIR "/study_test.hxsd"), HXS_OK);
  assert_status(hxs_dataset_write(d, "/nonexistent-folder/x.hxsd"), HXS_ERROR_IO);
  hxs_dataset_destroy(d);
  hxs_mesh_destroy(mesh);
}

static void dataset_bad_arguments(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 1, 1);
  hxs_dataset_options o;
  hxs_dataset_t* d = (hxs_dataset_t*)&o; /* must be set to NULL on failure */
  hxs_id n = 0;
  (void)state;
  assert_status(hxs_dataset_generate(NULL, NULL, &d), HXS_ERROR_INVALID_HANDLE);
  assert_null(d);
  assert_status(hxs_dataset_generate(mesh, NULL, NULL), HXS_ERROR_INVALID_ARGUMENT);
  hxs_dataset_options_init(&o);
  o.struct_size = 0;
  assert_status(hxs_dataset_generate(mesh, &o, &d), HXS_ERROR_VERSION_MISMATCH);
  o.struct_size = sizeof(o) + 8;
  assert_status(hxs_dataset_generate(mesh, &o, &d), HXS_ERROR_VERSION_MISMATCH);
  hxs_dataset_options_init(&o);
  o.alpha = 0;
  assert_status(hxs_dataset_generate(mesh, &o, &d), HXS_ERROR_INVALID_ARGUMENT);
  hxs_dataset_options_init(&o);
  o.threads = -1;
  assert_status(hxs_dataset_generate(mesh, &o, &d), HXS_ERROR_INVALID_ARGUMENT);
  hxs_dataset_options_init(&o);
  o.progress = cancel_now;
  assert_status(hxs_dataset_generate(mesh, &o, &d), HXS_ERROR_CANCELLED);
  assert_null(d);
  assert_status(hxs_dataset_num_samples(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_dataset_copy_sample_coordinates(NULL, 0, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
  hxs_dataset_options_init(&o);
  o.alpha = 2;
  o.beta = 1;
  assert_status(hxs_dataset_generate(mesh, &o, &d), HXS_OK);
  {
    int32_t level, statistic, sub;
    hxs_id parent;
    assert_status(hxs_dataset_get_sample(d, -1, &level, &statistic, &sub, &parent), HXS_ERROR_OUT_OF_RANGE);
    assert_status(hxs_dataset_get_sample(d, 0, NULL, &statistic, &sub, &parent), HXS_ERROR_INVALID_ARGUMENT);
  }
  assert_status(hxs_dataset_copy_sample_coordinates(d, 1 << 20, NULL, 0, &n), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_dataset_copy_sample_coordinates(d, 0, NULL, 0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_dataset_write(d, NULL), HXS_ERROR_INVALID_ARGUMENT);
  hxs_dataset_destroy(d);
  hxs_dataset_destroy(NULL);
  hxs_dataset_options_init(NULL);
  hxs_mesh_destroy(mesh);
}

static void eigenvalues_of_a_cube(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 2);
  hxs_study_options so;
  double lo = 0, hi = 0;
  (void)state;
  assert_int_equal(hxs_has_feature(HXS_FEATURE_STUDY_EIGENVALUES), HXS_EXPECT_STUDY_EIGENVALUES);
  if (!HXS_EXPECT_STUDY_EIGENVALUES) {
    assert_status(hxs_mesh_fem_eigenvalues(mesh, HXS_FEM_POISSON, NULL, &lo, &hi), HXS_ERROR_UNSUPPORTED);
    hxs_mesh_destroy(mesh);
    skip();
  }
  hxs_study_options_init(&so);
  so.tolerance = 1e-10;
  /* Poisson, plain Rayleigh quotient on a uniform grid of unit cubes: the smallest non-trivial
   * eigenvalue of the assembled Q1 Laplacian; the largest is at most 8 x 2/3 (Gershgorin:
   * diagonal 2/3, off-diagonal row sum 2/3 per hex share). */
  assert_status(hxs_mesh_fem_eigenvalues(mesh, HXS_FEM_POISSON, &so, &lo, &hi), HXS_OK);
  assert_true(lo > 0.05 && lo < hi);
  assert_true(hi <= 8.0 * 2.0 / 3.0 + 1e-9);
  assert_status(hxs_mesh_fem_eigenvalues(mesh, HXS_FEM_STOKES, &so, &lo, &hi), HXS_OK);
  assert_true(lo > 0 && lo < hi);
  assert_status(hxs_mesh_fem_eigenvalues(mesh, 7, &so, &lo, &hi), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_mesh_fem_eigenvalues(NULL, HXS_FEM_POISSON, &so, &lo, &hi), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_mesh_fem_eigenvalues(mesh, HXS_FEM_POISSON, &so, NULL, &hi), HXS_ERROR_INVALID_ARGUMENT);
  so.lame_mu = 0;
  assert_status(hxs_mesh_fem_eigenvalues(mesh, HXS_FEM_ELASTICITY, &so, &lo, &hi), HXS_ERROR_INVALID_ARGUMENT);
  hxs_study_options_init(&so);
  so.applications = "heat";
  assert_status(hxs_study_num_columns(&so, &(hxs_id){0}), HXS_ERROR_INVALID_ARGUMENT);
  hxs_study_options_init(&so);
  so.struct_size = 3;
  assert_status(hxs_mesh_fem_eigenvalues(mesh, HXS_FEM_POISSON, &so, &lo, &hi), HXS_ERROR_VERSION_MISMATCH);
  hxs_mesh_destroy(mesh);
}

static void correlation_and_clustering(void** state) {
  /* Columns x, 2x, -x, y with r(x, y) = 0.8 (Σ(x-3)(y-3) = 8, Σ(x-3)² = Σ(y-3)² = 10). */
  const double v[20] = {1, 2, -1, 2, 2, 4, -2, 1, 3, 6, -3, 4, 4, 8, -4, 3, 5, 10, -5, 5};
  double c[16];
  int32_t groups[4] = {9, 9, 9, 9};
  hxs_id required = 0;
  double feat[8] = {0, 0, 0.1, 0, 5, 5, 5.2, 5};
  (void)state;
  assert_status(hxs_correlation_matrix(v, 20, 4, c, 16, &required), HXS_OK);
  assert_double_near(c[1], 1, 1e-15, 0);
  assert_double_near(c[2], -1, 1e-15, 0);
  assert_double_near(c[3], 0.8, 1e-15, 0);
  assert_double_near(c[15], 1, 0, 0);
  assert_status(hxs_correlation_matrix(v, 4, 4, c, 16, &required), HXS_ERROR_INVALID_ARGUMENT); /* 1 sample */
  assert_status(hxs_correlation_matrix(v, 19, 4, c, 16, &required), HXS_ERROR_INVALID_ARGUMENT); /* not a multiple */
  assert_status(hxs_correlation_matrix(v, 20, 4, c, 15, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_int_equal(required, 16);
  assert_status(hxs_correlation_matrix(NULL, 20, 4, c, 16, &required), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_ward_clustering(feat, 8, 2, 2, groups, 4, &required), HXS_OK);
  assert_int_equal(groups[0], 0);
  assert_int_equal(groups[1], 0);
  assert_int_equal(groups[2], 1);
  assert_int_equal(groups[3], 1);
  assert_status(hxs_ward_clustering(feat, 8, 2, 5, groups, 4, &required), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_ward_clustering(feat, -2, 2, 1, groups, 4, &required), HXS_ERROR_INVALID_ARGUMENT);
}

static void study_handle(void** state) {
  hxs_mesh_t* mesh;
  hxs_dataset_t* d;
  hxs_study_t* s = NULL;
  hxs_study_options so;
  hxs_id samples = 0, minimum = 0, required = 0;
  double* values;
  double c[40 * 40];
  int32_t groups[40];
  (void)state;
  if (!HXS_EXPECT_STUDY_EIGENVALUES) skip();
  mesh = hxs_test_grid(2, 2, 1);
  d = small_dataset(mesh);
  hxs_study_options_init(&so);
  so.applications = "poisson";
  assert_status(hxs_study_create(0, &so, &s), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(s);
  assert_status(hxs_study_create(6, &so, &s), HXS_OK);
  assert_status(hxs_study_copy_correlation(s, c, 1600, &required), HXS_ERROR_INVALID_ARGUMENT); /* no model yet */
  assert_status(hxs_dataset_num_samples(d, &samples), HXS_OK);
  assert_status(hxs_dataset_num_minimum_samples(d, &minimum), HXS_OK);
  values = (double*)malloc(sizeof(double) * (size_t)(samples - minimum) * 40);
  assert_status(hxs_dataset_evaluate(d, minimum, samples - minimum, &so, values, (samples - minimum) * 40, &required), HXS_OK);
  assert_status(hxs_study_add_model(s, NULL, 4, minimum, values, (samples - minimum) * 40), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_study_add_model(s, "grid", 4, minimum, values, 41), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_study_add_model(s, "grid", 4, minimum, values, (samples - minimum) * 40), HXS_OK);
  assert_status(hxs_study_copy_correlation(s, c, 1600, &required), HXS_OK);
  assert_double_near(c[20 * 40 + 20], 1, 0, 0);
  assert_status(hxs_study_copy_groups(s, groups, 39, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_status(hxs_study_copy_groups(s, groups, 40, &required), HXS_OK);
  assert_true(groups[0] >= 0 && groups[0] < 6);
  assert_status(hxs_study_write(s, HXS_TEST_OUTPUT_DIR, 0.5), HXS_OK);
  assert_status(hxs_study_write(s, "/nonexistent-folder", 0.5), HXS_ERROR_IO);
  assert_status(hxs_study_write(NULL, HXS_TEST_OUTPUT_DIR, 0.5), HXS_ERROR_INVALID_HANDLE);
  free(values);
  hxs_study_destroy(s);
  hxs_study_destroy(NULL);
  hxs_dataset_destroy(d);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(dataset_happy_path),
      cmocka_unit_test(dataset_bad_arguments),
      cmocka_unit_test(eigenvalues_of_a_cube),
      cmocka_unit_test(correlation_and_clustering),
      cmocka_unit_test(study_handle),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
