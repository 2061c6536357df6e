/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests of the Quality section: metric and statistic info, hxs_quality_evaluate[_with],
 * hxs_quality_per_hex[_with|_all], hxs_quality_hex_metrics. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

static const double kCube24[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};

/* ---- progress callbacks ---- */
typedef struct {
  int calls;
  int cancel_at; /* cancel on this call (1-based); 0 = never */
  double last;
  int monotone;
} progress_state;

static int32_t track_progress(double fraction, const char* stage, void* user_data) {
  progress_state* s = (progress_state*)user_data;
  ++s->calls;
  if (fraction < s->last || fraction < 0 || fraction > 1 || stage == NULL) s->monotone = 0;
  s->last = fraction;
  return s->cancel_at != 0 && s->calls >= s->cancel_at;
}

/* ---- metric and statistic info ---- */

static void metric_info_describes_every_metric(void** state) {
  hxs_metric_info info;
  double cube[HXS_METRIC_COUNT];
  hxs_metric m;
  (void)state;
  assert_status(hxs_quality_hex_metrics(kCube24, 1.0, cube), HXS_OK);
  for (m = 0; m < HXS_METRIC_COUNT; ++m) {
    hxs_metric_info_init(&info);
    assert_status(hxs_metric_get_info(m, &info), HXS_OK);
    assert_non_null(info.name);
    assert_non_null(info.title);
    assert_non_null(info.vtk_name);
    assert_true(info.trend == 1 || info.trend == -1);
    assert_true(info.acceptable_min <= info.acceptable_max);
    assert_true(info.range_min <= info.range_max);
    assert_double_near(cube[m], info.unit_cube_value, 1e-15, 0);
  }
  hxs_metric_info_init(&info);
  assert_status(hxs_metric_get_info(HXS_METRIC_SCALED_JACOBIAN, &info), HXS_OK);
  assert_string_equal(info.name, "scaled_jacobian");
  assert_string_equal(info.vtk_name, "ScaledJacobian");
  assert_double_near(info.range_min, -1, 0, 0);
  assert_double_near(info.bounds_min, 0, 0, 0);
  assert_double_near(info.acceptable_min, 0.5, 0, 0);
  assert_int_equal(info.trend, 1);
  assert_status(hxs_metric_get_info(HXS_METRIC_TAPER, &info), HXS_OK);
  assert_int_equal(info.trend, -1);
  assert_true(isinf(info.range_max));
  hxs_metric_info_init(NULL);
}

static void metric_info_bad_arguments(void** state) {
  hxs_metric_info info;
  (void)state;
  hxs_metric_info_init(&info);
  assert_status(hxs_metric_get_info(-1, &info), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_metric_get_info(HXS_METRIC_COUNT, &info), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_metric_get_info(HXS_METRIC_SHAPE, NULL), HXS_ERROR_INVALID_ARGUMENT);
  info.struct_size = 0;
  assert_status(hxs_metric_get_info(HXS_METRIC_SHAPE, &info), HXS_ERROR_VERSION_MISMATCH);
  info.struct_size = sizeof(info) + 8;
  assert_status(hxs_metric_get_info(HXS_METRIC_SHAPE, &info), HXS_ERROR_VERSION_MISMATCH);
}

static void statistic_info_matches_table_3_1(void** state) {
  hxs_statistic_info info;
  int32_t s;
  (void)state;
  for (s = 0; s < HXS_STATISTIC_COUNT; ++s) {
    hxs_statistic_info_init(&info);
    assert_status(hxs_statistic_get_info(s, &info), HXS_OK);
    assert_non_null(info.key);
    assert_int_equal(info.metric, s / 2);
  }
  assert_status(hxs_statistic_get_info(0, &info), HXS_OK);
  assert_string_equal(info.key, "min_diagonal");
  assert_int_equal(info.kind, HXS_STATISTIC_MIN);
  assert_status(hxs_statistic_get_info(20, &info), HXS_OK);
  assert_string_equal(info.key, "min_scaled_jacobian");
  assert_status(hxs_statistic_get_info(37, &info), HXS_OK);
  assert_string_equal(info.key, "max_volume");
  assert_int_equal(info.kind, HXS_STATISTIC_MAX);
  assert_status(hxs_statistic_get_info(21, &info), HXS_OK);
  assert_int_equal(info.kind, HXS_STATISTIC_AVERAGE);
  assert_status(hxs_statistic_get_info(38, &info), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_statistic_get_info(-1, &info), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_statistic_get_info(0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  info.struct_size = 0;
  assert_status(hxs_statistic_get_info(0, &info), HXS_ERROR_VERSION_MISMATCH);
  info.struct_size = sizeof(info) * 2;
  assert_status(hxs_statistic_get_info(0, &info), HXS_ERROR_VERSION_MISMATCH);
  hxs_statistic_info_init(NULL);
}

/* ---- evaluate ---- */

static void evaluate_unit_grid(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(3, 2, 2);
  hxs_quality_report r;
  int32_t s;
  (void)state;
  assert_non_null(mesh);
  hxs_quality_report_init(&r);
  assert_status(hxs_quality_evaluate(mesh, NULL, &r), HXS_OK);
  assert_int_equal(r.num_hexes, 12);
  assert_double_near(r.reference_volume, 1, 1e-15, 0);
  assert_double_near(r.min[HXS_METRIC_SCALED_JACOBIAN], 1, 1e-15, 0);
  assert_double_near(r.mean[HXS_METRIC_VOLUME], 1, 1e-15, 0);
  assert_double_near(r.max[HXS_METRIC_ODDY], 0, 1e-15, 0);
  assert_int_equal(r.min_hex[HXS_METRIC_SHAPE], 0); /* all equal: the first hex */
  assert_int_equal(r.num_degenerate[HXS_METRIC_SCALED_JACOBIAN], 0);
  for (s = 0; s < HXS_STATISTIC_COUNT; ++s) {
    hxs_statistic_info info;
    hxs_statistic_info_init(&info);
    assert_status(hxs_statistic_get_info(s, &info), HXS_OK);
    if (info.kind == HXS_STATISTIC_AVERAGE) {
      assert_double_near(r.statistics[s], r.mean[info.metric], 0, 0);
      assert_int_equal(r.statistic_hex[s], HXS_ID_INVALID);
    } else if (info.kind == HXS_STATISTIC_MIN) {
      assert_double_near(r.statistics[s], r.min[info.metric], 0, 0);
      assert_int_equal(r.statistic_hex[s], r.min_hex[info.metric]);
    } else {
      assert_double_near(r.statistics[s], r.max[info.metric], 0, 0);
      assert_int_equal(r.statistic_hex[s], r.max_hex[info.metric]);
    }
  }
  /* The fixed capacities past the counts hold nothing: 0 values, no hex. */
  assert_true((int)HXS_METRIC_CAPACITY >= (int)HXS_METRIC_COUNT && (int)HXS_STATISTIC_CAPACITY >= (int)HXS_STATISTIC_COUNT);
  for (s = HXS_METRIC_COUNT; s < HXS_METRIC_CAPACITY; ++s) {
    assert_double_near(r.min[s], 0, 0, 0);
    assert_int_equal(r.min_hex[s], HXS_ID_INVALID);
    assert_int_equal(r.max_hex[s], HXS_ID_INVALID);
    assert_int_equal(r.num_degenerate[s], 0);
  }
  for (s = HXS_STATISTIC_COUNT; s < HXS_STATISTIC_CAPACITY; ++s) {
    assert_double_near(r.statistics[s], 0, 0, 0);
    assert_int_equal(r.statistic_hex[s], HXS_ID_INVALID);
  }
  hxs_mesh_destroy(mesh);
}

static void evaluate_bad_arguments(void** state) {
  hxs_mesh_t* mesh = hxs_test_cube();
  hxs_quality_report r;
  (void)state;
  hxs_quality_report_init(&r);
  assert_status(hxs_quality_evaluate(NULL, NULL, &r), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_quality_evaluate(mesh, NULL, NULL), HXS_ERROR_INVALID_ARGUMENT);
  r.struct_size = 0;
  r.num_hexes = 77;
  assert_status(hxs_quality_evaluate(mesh, NULL, &r), HXS_ERROR_VERSION_MISMATCH);
  r.struct_size = sizeof(r) + 16;
  assert_status(hxs_quality_evaluate(mesh, NULL, &r), HXS_ERROR_VERSION_MISMATCH);
  assert_int_equal(r.num_hexes, 77); /* untouched */
  hxs_mesh_destroy(mesh);
}

static void evaluate_with_options(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(20, 20, 12); /* 4800 hexes: two chunks of work */
  hxs_quality_options o;
  hxs_quality_report a, b;
  progress_state p = {0, 0, 0.0, 1};
  (void)state;
  hxs_quality_options_init(&o);
  assert_int_equal(o.threads, 0);
  assert_null(o.progress);
  hxs_quality_report_init(&a);
  hxs_quality_report_init(&b);
  assert_status(hxs_quality_evaluate(mesh, NULL, &a), HXS_OK);
  o.threads = 1;
  o.progress = track_progress;
  o.user_data = &p;
  assert_status(hxs_quality_evaluate(mesh, &o, &b), HXS_OK);
  assert_memory_equal(&a, &b, sizeof a); /* same bits for any thread count */
  assert_true(p.calls >= 2);
  assert_true(p.monotone);
  assert_double_near(p.last, 1.0, 0, 0);

  o.use_reference_volume = 1;
  o.reference_volume = 2.0;
  o.progress = NULL;
  assert_status(hxs_quality_evaluate(mesh, &o, &b), HXS_OK);
  assert_double_near(b.reference_volume, 2.0, 0, 0);
  assert_true(b.max[HXS_METRIC_RELATIVE_SIZE_SQUARED] < 0.26); /* (1/2)^2 with Verdict's weight */
  assert_double_near(b.max[HXS_METRIC_RELATIVE_SIZE_SQUARED], 0.25, 1e-9, 0);
  hxs_mesh_destroy(mesh);
}

static void evaluate_with_bad_options(void** state) {
  hxs_mesh_t* mesh = hxs_test_cube();
  hxs_quality_options o;
  hxs_quality_report r;
  (void)state;
  hxs_quality_report_init(&r);
  hxs_quality_options_init(&o);
  o.threads = -1;
  assert_status(hxs_quality_evaluate(mesh, &o, &r), HXS_ERROR_INVALID_ARGUMENT);
  hxs_quality_options_init(&o);
  o.struct_size = 0;
  assert_status(hxs_quality_evaluate(mesh, &o, &r), HXS_ERROR_VERSION_MISMATCH);
  o.struct_size = sizeof(o) + 8;
  assert_status(hxs_quality_evaluate(mesh, &o, &r), HXS_ERROR_VERSION_MISMATCH);
  assert_int_equal(r.num_hexes, 0);
  hxs_quality_options_init(NULL);
  hxs_quality_report_init(NULL);
  hxs_mesh_destroy(mesh);
}

static void evaluate_cancels(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(4, 4, 4);
  hxs_quality_options o;
  hxs_quality_report r;
  progress_state p = {0, 1, 0.0, 1};
  (void)state;
  hxs_quality_options_init(&o);
  o.progress = track_progress;
  o.user_data = &p;
  hxs_quality_report_init(&r);
  assert_status(hxs_quality_evaluate(mesh, &o, &r), HXS_ERROR_CANCELLED);
  assert_int_equal(p.calls, 1);
  assert_int_equal(r.num_hexes, 0); /* no partial output */
  hxs_mesh_destroy(mesh);
}

/* ---- per hex ---- */

static void per_hex_size_query_and_values(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 1);
  hxs_id required = -1;
  double values[4];
  int i;
  (void)state;
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_VOLUME, NULL, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 4);
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_VOLUME, NULL, values, 4, &required), HXS_OK);
  for (i = 0; i < 4; ++i) assert_double_near(values[i], 1, 1e-15, 0);
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_SKEW, NULL, values, 4, NULL), HXS_OK);
  for (i = 0; i < 4; ++i) assert_double_near(values[i], 0, 1e-15, 0);
  hxs_mesh_destroy(mesh);
}

static void per_hex_bad_arguments(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 1);
  hxs_id required = -1;
  double values[4] = {-7, -7, -7, -7};
  hxs_quality_options o;
  progress_state p = {0, 1, 0.0, 1};
  int i;
  (void)state;
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_VOLUME, NULL, values, 3, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_int_equal(required, 4);
  for (i = 0; i < 4; ++i) assert_double_near(values[i], -7, 0, 0); /* untouched */
  assert_status(hxs_quality_copy_per_hex(NULL, HXS_METRIC_VOLUME, NULL, values, 4, &required), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_VOLUME, NULL, NULL, 0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_COUNT, NULL, values, 4, &required), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_quality_copy_per_hex(mesh, -3, NULL, values, 4, &required), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_VOLUME, NULL, values, -1, &required), HXS_ERROR_BUFFER_TOO_SMALL);

  hxs_quality_options_init(&o);
  o.progress = track_progress;
  o.user_data = &p;
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_SHAPE, &o, values, 4, &required), HXS_ERROR_CANCELLED);
  for (i = 0; i < 4; ++i) assert_double_near(values[i], -7, 0, 0);
  o.progress = NULL;
  o.struct_size = 0;
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_SHAPE, &o, values, 4, &required), HXS_ERROR_VERSION_MISMATCH);
  o.struct_size = sizeof(o) + 4;
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_SHAPE, &o, values, 4, &required), HXS_ERROR_VERSION_MISMATCH);
  hxs_quality_options_init(&o);
  o.threads = 2;
  assert_status(hxs_quality_copy_per_hex(mesh, HXS_METRIC_SHAPE, &o, values, 4, &required), HXS_OK);
  for (i = 0; i < 4; ++i) assert_double_near(values[i], 1, 1e-15, 0);
  hxs_mesh_destroy(mesh);
}

static void per_hex_all_matches_single_metrics_and_the_pure_function(void** state) {
  /* One perturbed hex beside a unit cube. */
  const double xyz[36] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.1, -0.05, 1, 1, 0, 1, 1.2, 1.1, 0.9, 0, 1, 1,
                          2, 0, 0, 2, 1, 0, 2, 0, 1, 2, 1, 1};
  const hxs_id hexes[16] = {0, 1, 2, 3, 4, 5, 6, 7, 1, 8, 9, 2, 5, 10, 11, 6};
  hxs_mesh_t* mesh = NULL;
  hxs_id required = 0;
  double all[2 * HXS_METRIC_COUNT], one[2], pure[HXS_METRIC_COUNT], corners[24];
  hxs_quality_report r;
  hxs_metric m;
  int k;
  (void)state;
  assert_status(hxs_mesh_create(xyz, 12, hexes, 2, &mesh), HXS_OK);
  assert_status(hxs_quality_copy_per_hex_all(mesh, NULL, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 2 * HXS_METRIC_COUNT);
  assert_status(hxs_quality_copy_per_hex_all(mesh, NULL, all, 2 * HXS_METRIC_COUNT - 1, &required),
                HXS_ERROR_BUFFER_TOO_SMALL);
  assert_status(hxs_quality_copy_per_hex_all(NULL, NULL, all, 2 * HXS_METRIC_COUNT, &required), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_quality_copy_per_hex_all(mesh, NULL, all, 2 * HXS_METRIC_COUNT, &required), HXS_OK);
  hxs_quality_report_init(&r);
  assert_status(hxs_quality_evaluate(mesh, NULL, &r), HXS_OK);
  for (k = 0; k < 24; ++k) corners[k] = xyz[k];
  assert_status(hxs_quality_hex_metrics(corners, r.reference_volume, pure), HXS_OK);
  for (m = 0; m < HXS_METRIC_COUNT; ++m) {
    assert_status(hxs_quality_copy_per_hex(mesh, m, NULL, one, 2, &required), HXS_OK);
    assert_double_near(all[m * 2], one[0], 0, 0);
    assert_double_near(all[m * 2 + 1], one[1], 0, 0);
    assert_double_near(pure[m], one[0], 0, 0);
  }
  assert_true(all[HXS_METRIC_SCALED_JACOBIAN * 2] < 1.0); /* the perturbed hex */
  hxs_mesh_destroy(mesh);
}

static void hex_metrics_bad_arguments(void** state) {
  double out[HXS_METRIC_COUNT];
  (void)state;
  assert_status(hxs_quality_hex_metrics(NULL, 1.0, out), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_quality_hex_metrics(kCube24, 1.0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_quality_hex_metrics(kCube24, 0.0, out), HXS_OK);
  assert_double_near(out[HXS_METRIC_RELATIVE_SIZE_SQUARED], 0, 0, 0); /* Verdict: no reference, no size */
}

static void degenerate_hexes_are_counted(void** state) {
  /* A unit cube and one with corner 6 on corner 2 (a collapsed edge). */
  const double xyz[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  const hxs_id hexes[16] = {0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 2, 7};
  hxs_mesh_t* mesh = NULL;
  hxs_quality_report r;
  (void)state;
  assert_status(hxs_mesh_create(xyz, 8, hexes, 2, &mesh), HXS_OK);
  hxs_quality_report_init(&r);
  assert_status(hxs_quality_evaluate(mesh, NULL, &r), HXS_OK);
  assert_int_equal(r.num_degenerate[HXS_METRIC_SCALED_JACOBIAN], 1);
  assert_double_near(r.max[HXS_METRIC_SCALED_JACOBIAN], 1e30, 0, 0);
  assert_int_equal(r.max_hex[HXS_METRIC_SCALED_JACOBIAN], 1);
  assert_int_equal(r.num_degenerate[HXS_METRIC_MEAN_ASPECT_FROBENIUS], 1);
  assert_int_equal(r.num_degenerate[HXS_METRIC_VOLUME], 0);
  assert_double_near(r.min[HXS_METRIC_SHEAR], 0, 0, 0);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(metric_info_describes_every_metric),
      cmocka_unit_test(metric_info_bad_arguments),
      cmocka_unit_test(statistic_info_matches_table_3_1),
      cmocka_unit_test(evaluate_unit_grid),
      cmocka_unit_test(evaluate_bad_arguments),
      cmocka_unit_test(evaluate_with_options),
      cmocka_unit_test(evaluate_with_bad_options),
      cmocka_unit_test(evaluate_cancels),
      cmocka_unit_test(per_hex_size_query_and_values),
      cmocka_unit_test(per_hex_bad_arguments),
      cmocka_unit_test(per_hex_all_matches_single_metrics_and_the_pure_function),
      cmocka_unit_test(hex_metrics_bad_arguments),
      cmocka_unit_test(degenerate_hexes_are_counted),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
