/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI of libhexstruct_generate: hxs_generate_sweep_arrays on a closed box-like tube, and
 * every bad input: NULL out-pointer, NULL arrays, negative counts, struct_size 0 and too
 * large, a cancelling callback, an open surface, a bad handle. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "hexstruct/generate.h"
#include "hexstruct/hexstruct.h"

#define AROUND 16
#define ALONG 12
#define NV (AROUND * ALONG + 2)
#define NT (2 * AROUND * (ALONG - 1) + 2 * AROUND)

static double xyz[3 * NV];
static hxs_id tri[3 * NT];

/* A closed cylinder of radius 1 and length 3 along z, fan caps, outward. */
static void build_cylinder(void) {
  int i, k, t = 0;
  const double pi = 3.14159265358979323846;
  for (i = 0; i < ALONG; ++i)
    for (k = 0; k < AROUND; ++k) {
      const double a = 2 * pi * k / AROUND;
      xyz[3 * (i * AROUND + k)] = cos(a);
      xyz[3 * (i * AROUND + k) + 1] = sin(a);
      xyz[3 * (i * AROUND + k) + 2] = 3.0 * i / (ALONG - 1);
    }
  xyz[3 * (NV - 2)] = 0, xyz[3 * (NV - 2) + 1] = 0, xyz[3 * (NV - 2) + 2] = 0;
  xyz[3 * (NV - 1)] = 0, xyz[3 * (NV - 1) + 1] = 0, xyz[3 * (NV - 1) + 2] = 3.0;
  for (i = 0; i + 1 < ALONG; ++i)
    for (k = 0; k < AROUND; ++k) {
      const hxs_id a = i * AROUND + k, b = i * AROUND + (k + 1) % AROUND, c = b + AROUND, d = a + AROUND;
      tri[3 * t] = a, tri[3 * t + 1] = b, tri[3 * t + 2] = c, ++t;
      tri[3 * t] = a, tri[3 * t + 1] = c, tri[3 * t + 2] = d, ++t;
    }
  for (k = 0; k < AROUND; ++k) {
    tri[3 * t] = (k + 1) % AROUND, tri[3 * t + 1] = k, tri[3 * t + 2] = NV - 2, ++t;
    tri[3 * t] = (ALONG - 1) * AROUND + k, tri[3 * t + 1] = (ALONG - 1) * AROUND + (k + 1) % AROUND;
    tri[3 * t + 2] = NV - 1, ++t;
  }
}

static void options_for_test(hxs_generate_options* o) {
  static const double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 3};
  hxs_generate_options_init(o);
  o->min_points = lo, o->num_min_points = 1, o->min_radius = 1.001;
  o->max_points = hi, o->num_max_points = 1, o->max_radius = 1.001;
  o->edge_fraction = 0.05;
  o->resolution[0] = 4, o->resolution[1] = 4, o->resolution[2] = 8;
}

static void expect_failure(hxs_status got, hxs_status want) {
  assert_int_equal(got, want);
  assert_true(strlen(hxs_last_error()) > 0);
}

static void sweep_arrays_gives_a_checked_mesh(void** state) {
  hxs_generate_options o;
  hxs_generate_report r;
  hxs_mesh_t* mesh = NULL;
  hxs_id n = 0;
  hxs_validation_report v;
  (void)state;
  options_for_test(&o);
  hxs_generate_report_init(&r);
  assert_int_equal(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_OK);
  assert_non_null(mesh);
  assert_int_equal(hxs_mesh_num_hexes(mesh, &n), HXS_OK);
  /* nR = round((4 + 4) / 8) = 1: 8 layers of 4*4 + 2*1*(4 + 4) quads */
  assert_int_equal(n, 8 * (16 + 16));
  assert_int_equal(r.hexes, n);
  assert_int_equal(r.components, 5);
  assert_true(r.min_scaled_jacobian > 0.2);
  assert_true(r.hausdorff_relative < 0.01);
  assert_int_equal(r.resolution[2], 8);
  hxs_validation_report_init(&v);
  assert_int_equal(hxs_mesh_validate(mesh, &v), HXS_OK);
  assert_int_equal(v.valid, 1);
  assert_int_equal(v.boundary_components, 1);
  hxs_mesh_destroy(mesh);
}

static void report_is_required_and_size_checked(void** state) {
  hxs_generate_options o;
  hxs_mesh_t* mesh = NULL;
  struct {
    size_t struct_size;
    hxs_id hexes;
  } old_report;
  (void)state;
  options_for_test(&o);
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(mesh);
  /* a size no release shipped */
  old_report.struct_size = sizeof old_report;
  old_report.hexes = -7;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, (hxs_generate_report*)&old_report),
                 HXS_ERROR_VERSION_MISMATCH);
  assert_int_equal(old_report.hexes, -7);
}

static void bad_arguments(void** state) {
  hxs_generate_options o;
  hxs_generate_report r;
  hxs_mesh_t* mesh = (hxs_mesh_t*)&o;
  (void)state;
  options_for_test(&o);
  hxs_generate_report_init(&r);
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, NULL, &r), HXS_ERROR_INVALID_ARGUMENT);
  expect_failure(hxs_generate_sweep_arrays(NULL, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(mesh);
  expect_failure(hxs_generate_sweep_arrays(xyz, -1, tri, NT, &o, &mesh, &r), HXS_ERROR_INVALID_ARGUMENT);
  expect_failure(hxs_generate_sweep(NULL, &o, &mesh, &r), HXS_ERROR_INVALID_HANDLE);
  o.struct_size = 0;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_VERSION_MISMATCH);
  o.struct_size = sizeof o + 8;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_VERSION_MISMATCH);
  options_for_test(&o);
  r.struct_size = 0;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_VERSION_MISMATCH);
  hxs_generate_report_init(&r);
  o.slices = 2;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_INVALID_ARGUMENT);
  options_for_test(&o);
  o.threads = -1;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(mesh);
}

static void open_surface_is_refused(void** state) {
  hxs_generate_options o;
  hxs_mesh_t* mesh = NULL;
  (void)state;
  options_for_test(&o);
  hxs_generate_report r;
  hxs_generate_report_init(&r);
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT - 1, &o, &mesh, &r), HXS_ERROR_INVALID_MESH);
  assert_non_null(strstr(hxs_last_error(), "open surface"));
  assert_null(mesh);
}

static int32_t cancel_at_slicing(double fraction, const char* stage, void* user_data) {
  (void)fraction;
  ++*(int*)user_data;
  return strcmp(stage, "slicing") == 0;
}

static void cancelling_callback(void** state) {
  hxs_generate_options o;
  hxs_mesh_t* mesh = NULL;
  int calls = 0;
  (void)state;
  options_for_test(&o);
  hxs_generate_report r;
  hxs_generate_report_init(&r);
  o.progress = cancel_at_slicing;
  o.user_data = &calls;
  expect_failure(hxs_generate_sweep_arrays(xyz, NV, tri, NT, &o, &mesh, &r), HXS_ERROR_CANCELLED);
  assert_null(mesh);
  assert_true(calls >= 3);
}

static void init_functions_accept_null(void** state) {
  hxs_generate_options o;
  (void)state;
  hxs_generate_options_init(NULL);
  hxs_generate_report_init(NULL);
  hxs_generate_options_init(&o);
  assert_int_equal(o.struct_size, sizeof o);
  assert_true(o.edge_fraction > 0);
  assert_int_equal(o.slices, 120);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(sweep_arrays_gives_a_checked_mesh), cmocka_unit_test(report_is_required_and_size_checked),
      cmocka_unit_test(bad_arguments),                     cmocka_unit_test(open_surface_is_refused),
      cmocka_unit_test(cancelling_callback),               cmocka_unit_test(init_functions_accept_null),
  };
  build_cylinder();
  return cmocka_run_group_tests(tests, NULL, NULL);
}
