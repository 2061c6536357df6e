/* SPDX-License-Identifier: BSD-3-Clause */
/* Helpers for the CMocka C ABI tests. CMocka 1.1.5's assert_float_equal is single precision,
 * so doubles are compared here. */
#ifndef HXS_TEST_SUPPORT_H
#define HXS_TEST_SUPPORT_H

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "hexstruct/hexstruct.h"

/* |a - b| <= abs_tol + rel_tol * |b| */
#define assert_double_near(a, b, abs_tol, rel_tol)                                              \
  do {                                                                                          \
    const double hxs_a_ = (a), hxs_b_ = (b);                                                    \
    if (!(fabs(hxs_a_ - hxs_b_) <= (abs_tol) + (rel_tol)*fabs(hxs_b_))) {                       \
      print_error("%.17g is not near %.17g\n", hxs_a_, hxs_b_);                                 \
      fail();                                                                                   \
    }                                                                                           \
  } while (0)

/* A failed call must leave a message. */
#define assert_status(call, expected)                                                           \
  do {                                                                                          \
    const hxs_status hxs_s_ = (call);                                                           \
    if (hxs_s_ != (expected)) {                                                                 \
      print_error("%s returned %s, expected %s: %s\n", #call, hxs_status_string(hxs_s_),        \
                  hxs_status_string(expected), hxs_last_error());                               \
      fail();                                                                                   \
    }                                                                                           \
    if ((expected) != HXS_OK) assert_true(strlen(hxs_last_error()) > 0);                       \
  } while (0)

/* The unit cube, and a 2x1x1 grid, as C arrays. */
static const double hxs_test_cube_xyz[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
                                             0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
static const hxs_id hxs_test_cube_hex[8] = {0, 1, 2, 3, 4, 5, 6, 7};

static inline hxs_mesh_t* hxs_test_cube(void) {
  hxs_mesh_t* mesh = NULL;
  if (hxs_mesh_create(hxs_test_cube_xyz, 8, hxs_test_cube_hex, 1, &mesh) != HXS_OK) return NULL;
  return mesh;
}

/* An nx x ny x nz grid of unit cubes (ids as tests/fixtures/mesh_fixtures.hpp). */
static inline hxs_mesh_t* hxs_test_grid(hxs_id nx, hxs_id ny, hxs_id nz) {
  const hxs_id nv = (nx + 1) * (ny + 1) * (nz + 1), nh = nx * ny * nz;
  double* xyz = (double*)malloc(sizeof(double) * 3 * (size_t)nv);
  hxs_id* hex = (hxs_id*)malloc(sizeof(hxs_id) * 8 * (size_t)nh);
  hxs_mesh_t* mesh = NULL;
  hxs_id i, j, k, n = 0;
  for (k = 0; k <= nz; ++k)
    for (j = 0; j <= ny; ++j)
      for (i = 0; i <= nx; ++i) {
        xyz[n++] = (double)i;
        xyz[n++] = (double)j;
        xyz[n++] = (double)k;
      }
  n = 0;
#define HXS_V(a, b, c) ((a) + (nx + 1) * ((b) + (ny + 1) * (c)))
  for (k = 0; k < nz; ++k)
    for (j = 0; j < ny; ++j)
      for (i = 0; i < nx; ++i) {
        hex[n++] = HXS_V(i, j, k);
        hex[n++] = HXS_V(i + 1, j, k);
        hex[n++] = HXS_V(i + 1, j + 1, k);
        hex[n++] = HXS_V(i, j + 1, k);
        hex[n++] = HXS_V(i, j, k + 1);
        hex[n++] = HXS_V(i + 1, j, k + 1);
        hex[n++] = HXS_V(i + 1, j + 1, k + 1);
        hex[n++] = HXS_V(i, j + 1, k + 1);
      }
#undef HXS_V
  if (hxs_mesh_create(xyz, nv, hex, nh, &mesh) != HXS_OK) mesh = NULL;
  free(xyz);
  free(hex);
  return mesh;
}

#endif /* HXS_TEST_SUPPORT_H */
