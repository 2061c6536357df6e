/* SPDX-License-Identifier: BSD-3-Clause */
/* ABI growth: a caller built against an older, shorter options or report struct (as an
 * earlier release shipped it, tests/capi/api_old_structs.h, generated from the description)
 * still works. Options it does not know take their defaults; a report is written only up to
 * the caller's struct_size (the bytes after it stay untouched); a size no release shipped is
 * HXS_ERROR_VERSION_MISMATCH. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "api_old_structs.h"
#include "test_support.h"

#define WITH_ARRAYS HXS_TEST_OUTPUT_DIR "/old_caller_arrays.vtk"

static void write_mesh_with_an_array(void) {
  hxs_mesh_t* mesh = hxs_test_grid(1, 1, 1);
  double value = 4.0;
  hxs_data_array array = {"a", 1, 1, 1, &value, HXS_DATA_FLOAT64, NULL, NULL};
  hxs_write_options options;
  hxs_write_options_init(&options);
  options.arrays = &array;
  options.num_arrays = 1;
  assert_status(hxs_mesh_write(mesh, WITH_ARRAYS, &options), HXS_OK);
  hxs_mesh_destroy(mesh);
}

static void test_old_read_options_get_the_new_defaults(void** state) {
  hxs_read_options_0_1 old;
  hxs_mesh_t* mesh = NULL;
  hxs_id n = 0;
  (void)state;
  assert_true(sizeof(old) < sizeof(hxs_read_options));
  write_mesh_with_an_array();
  memset(&old, 0, sizeof old);
  old.struct_size = sizeof old;
  old.format = HXS_FORMAT_AUTO;
  /* keep_arrays (0.2) is not in the old struct: its default, 1, applies, although the byte
   * after the old struct is zero here. */
  {
    unsigned char buffer[sizeof(hxs_read_options)];
    memset(buffer, 0, sizeof buffer);
    memcpy(buffer, &old, sizeof old);
    assert_status(hxs_mesh_read(WITH_ARRAYS, (const hxs_read_options*)(const void*)buffer, &mesh), HXS_OK);
  }
  assert_status(hxs_mesh_num_arrays(mesh, &n), HXS_OK);
  assert_int_equal(n, 1);
  hxs_mesh_destroy(mesh);
  /* A size between the shipped ones is refused and the message lists the known sizes. */
  old.struct_size = sizeof old + 4;
  {
    unsigned char buffer[sizeof(hxs_read_options) + 8];
    memset(buffer, 0, sizeof buffer);
    memcpy(buffer, &old, sizeof old);
    assert_status(hxs_mesh_read(WITH_ARRAYS, (const hxs_read_options*)(const void*)buffer, &mesh),
                  HXS_ERROR_VERSION_MISMATCH);
  }
  assert_null(mesh);
  assert_non_null(strstr(hxs_last_error(), "(0.1)"));
}

static void test_old_report_is_written_only_up_to_its_size(void** state) {
  struct {
    hxs_metric_info_0_1 info;
    unsigned char canary[64];
  } old;
  hxs_metric_info now;
  size_t k;
  (void)state;
  assert_true(sizeof(old.info) < sizeof(hxs_metric_info));
  memset(&old, 0xa5, sizeof old);
  old.info.struct_size = sizeof old.info;
  assert_status(hxs_metric_get_info(HXS_METRIC_SCALED_JACOBIAN, (hxs_metric_info*)(void*)&old.info), HXS_OK);
  assert_int_equal(old.info.struct_size, sizeof old.info);
  assert_string_equal(old.info.name, "scaled_jacobian");
  assert_int_equal(old.info.trend, 1);
  assert_double_near(old.info.unit_cube_value, 1.0, 0, 0);
  for (k = 0; k < sizeof old.canary; ++k) assert_int_equal(old.canary[k], 0xa5);
  /* The current struct gets the 0.2 fields too. */
  hxs_metric_info_init(&now);
  assert_status(hxs_metric_get_info(HXS_METRIC_SCALED_JACOBIAN, &now), HXS_OK);
  assert_int_equal(now.worst_statistic, 2 * HXS_METRIC_SCALED_JACOBIAN);
  assert_int_equal(now.average_statistic, 2 * HXS_METRIC_SCALED_JACOBIAN + 1);
  {
    hxs_statistic_info s;
    hxs_statistic_info_init(&s);
    assert_status(hxs_statistic_get_info(now.worst_statistic, &s), HXS_OK);
    assert_string_equal(s.key, "min_scaled_jacobian");
    assert_status(hxs_statistic_get_info(now.average_statistic, &s), HXS_OK);
    assert_string_equal(s.key, "avg_scaled_jacobian");
  }
}

/* 0.1's hxs_data_array had no num_entries (and no type): a caller holding 0.1 write options
 * points at arrays of that layout, which the library reads as such. */
static void test_0_1_write_options_point_at_0_1_arrays(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 1, 1);
  hxs_mesh_t* back = NULL;
  double values[2] = {1.5, -2.5}, got[2] = {0, 0};
  hxs_data_array_0_1 array = {"old", 1, 1, values};
  hxs_write_options_0_1 old;
  hxs_id n = 0, required = 0;
  (void)state;
  assert_true(sizeof array < sizeof(hxs_data_array));
  memset(&old, 0, sizeof old);
  old.struct_size = sizeof old;
  old.format = HXS_FORMAT_AUTO;
  old.arrays = (const hxs_data_array*)(const void*)&array;
  old.num_arrays = 1;
  assert_status(hxs_mesh_write(mesh, WITH_ARRAYS, (const hxs_write_options*)(const void*)&old), HXS_OK);
  assert_status(hxs_mesh_read(WITH_ARRAYS, NULL, &back), HXS_OK);
  assert_status(hxs_mesh_num_arrays(back, &n), HXS_OK);
  assert_int_equal(n, 1);
  assert_status(hxs_mesh_copy_array(back, 0, got, 2, &required), HXS_OK);
  assert_double_near(got[0], 1.5, 0, 0);
  assert_double_near(got[1], -2.5, 0, 0);
  hxs_mesh_destroy(back);
  hxs_mesh_destroy(mesh);
}

/* 0.1 sized the report arrays by the enum counts of the day (10 problems, 19 metrics, 38
 * statistics); 0.2 made them fixed capacities, so the 0.1 structs are not a prefix of
 * today's. Their callers still get every field they know, and nothing past their struct. */
static void test_0_1_reports_with_shorter_arrays_are_translated(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 1, 1);
  struct {
    hxs_validation_report_0_1 report;
    unsigned char canary[64];
  } oldv;
  struct {
    hxs_quality_report_0_1 report;
    unsigned char canary[64];
  } oldq;
  hxs_validation_report nowv;
  hxs_quality_report nowq;
  size_t k;
  (void)state;
  assert_int_equal(sizeof oldv.report, 8 + 4 + 4 + 10 * 8 + 11 * 8);
  memset(&oldv, 0xa5, sizeof oldv);
  oldv.report.struct_size = sizeof oldv.report;
  hxs_validation_report_init(&nowv);
  assert_status(hxs_mesh_validate(mesh, (hxs_validation_report*)(void*)&oldv.report), HXS_OK);
  assert_status(hxs_mesh_validate(mesh, &nowv), HXS_OK);
  assert_int_equal(oldv.report.struct_size, sizeof oldv.report);
  assert_int_equal(oldv.report.valid, 1);
  assert_int_equal(oldv.report.num_hexes, 2);
  assert_int_equal(oldv.report.genus, nowv.genus);
  assert_int_equal(oldv.report.num_boundary_quads, nowv.num_boundary_quads);
  for (k = 0; k < 10; ++k) assert_int_equal(oldv.report.num_problems[k], nowv.num_problems[k]);
  for (k = 0; k < sizeof oldv.canary; ++k) assert_int_equal(oldv.canary[k], 0xa5);

  memset(&oldq, 0xa5, sizeof oldq);
  oldq.report.struct_size = sizeof oldq.report;
  hxs_quality_report_init(&nowq);
  assert_status(hxs_quality_evaluate(mesh, NULL, (hxs_quality_report*)(void*)&oldq.report), HXS_OK);
  assert_status(hxs_quality_evaluate(mesh, NULL, &nowq), HXS_OK);
  assert_int_equal(oldq.report.num_hexes, 2);
  for (k = 0; k < 19; ++k) {
    assert_double_near(oldq.report.min[k], nowq.min[k], 0, 0);
    assert_double_near(oldq.report.mean[k], nowq.mean[k], 0, 0);
    assert_int_equal(oldq.report.max_hex[k], nowq.max_hex[k]);
    assert_int_equal(oldq.report.num_degenerate[k], nowq.num_degenerate[k]);
  }
  for (k = 0; k < 38; ++k) {
    assert_double_near(oldq.report.statistics[k], nowq.statistics[k], 0, 0);
    assert_int_equal(oldq.report.statistic_hex[k], nowq.statistic_hex[k]);
  }
  for (k = 0; k < sizeof oldq.canary; ++k) assert_int_equal(oldq.canary[k], 0xa5);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_old_read_options_get_the_new_defaults),
      cmocka_unit_test(test_old_report_is_written_only_up_to_its_size),
      cmocka_unit_test(test_0_1_reports_with_shorter_arrays_are_translated),
      cmocka_unit_test(test_0_1_write_options_point_at_0_1_arrays),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
