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
  hxs_data_array array = {"a", 1, 1, 1, &value};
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

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_old_read_options_get_the_new_defaults),
      cmocka_unit_test(test_old_report_is_written_only_up_to_its_size),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
