/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: reading and writing meshes, data arrays, read notes, surfaces. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

#define EXAMPLE_GRID HXS_TEST_DATA_DIR "/examples/grid_2x2x2.vtk"
#define EXAMPLE_ELLIPSOID HXS_TEST_DATA_DIR "/examples/ellipsoid.mesh"

static void test_read_example(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_id n = 0;
  (void)state;
  assert_status(hxs_mesh_read(EXAMPLE_GRID, NULL, &mesh), HXS_OK);
  assert_status(hxs_mesh_num_hexes(mesh, &n), HXS_OK);
  assert_int_equal(n, 8);
  assert_status(hxs_mesh_num_vertices(mesh, &n), HXS_OK);
  assert_int_equal(n, 27);
  hxs_mesh_destroy(mesh);
  assert_status(hxs_mesh_read(EXAMPLE_ELLIPSOID, NULL, &mesh), HXS_OK);
  assert_status(hxs_mesh_num_hexes(mesh, &n), HXS_OK);
  assert_int_equal(n, 6816);
  hxs_mesh_destroy(mesh);
}

static void test_read_bad_arguments_and_files(void** state) {
  hxs_mesh_t* mesh = (hxs_mesh_t*)&mesh;
  hxs_read_options options;
  (void)state;
  assert_status(hxs_mesh_read(NULL, NULL, &mesh), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(mesh);
  assert_status(hxs_mesh_read(EXAMPLE_GRID, NULL, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_read("/nonexistent/dir/mesh.vtk", NULL, &mesh), HXS_ERROR_IO);
  assert_non_null(strstr(hxs_last_error(), "/nonexistent/dir/mesh.vtk"));
  assert_null(mesh);
  /* A text file that is no mesh. */
  assert_status(hxs_mesh_read(HXS_TEST_DATA_DIR "/examples/README.md", NULL, &mesh), HXS_ERROR_FORMAT);
  assert_null(mesh);
  /* Options: struct_size 0 and too large, unknown format. */
  hxs_read_options_init(&options);
  options.struct_size = 0;
  assert_status(hxs_mesh_read(EXAMPLE_GRID, &options, &mesh), HXS_ERROR_VERSION_MISMATCH);
  options.struct_size = sizeof(options) + 16;
  assert_status(hxs_mesh_read(EXAMPLE_GRID, &options, &mesh), HXS_ERROR_VERSION_MISMATCH);
  hxs_read_options_init(&options);
  options.format = 77;
  assert_status(hxs_mesh_read(EXAMPLE_GRID, &options, &mesh), HXS_ERROR_OUT_OF_RANGE);
  /* Forcing the wrong format is a format error. */
  hxs_read_options_init(&options);
  options.format = HXS_FORMAT_MEDIT;
  assert_status(hxs_mesh_read(EXAMPLE_GRID, &options, &mesh), HXS_ERROR_FORMAT);
  /* NULL options are the defaults. */
  assert_status(hxs_mesh_read(EXAMPLE_GRID, NULL, &mesh), HXS_OK);
  hxs_mesh_destroy(mesh);
}

static void test_write_and_read_back_with_arrays(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 1, 1);
  hxs_mesh_t* back = NULL;
  hxs_write_options options;
  hxs_data_array arrays[2];
  double cell_values[2] = {3.5, -1.25};
  double point_values[12 * 3];
  double got[36];
  hxs_id n = 0, required = 0, i;
  const char* name = NULL;
  int32_t on_cells = -1, components = -1;
  int found = 0;
  const char* path = HXS_TEST_OUTPUT_DIR "/io_test_arrays.vtk";
  (void)state;
  memset(arrays, 0, sizeof arrays); /* type and later fields: their defaults */
  for (i = 0; i < 36; ++i) point_values[i] = (double)i / 7.0;
  arrays[0].name = "component";
  arrays[0].on_cells = 1;
  arrays[0].components = 1;
  arrays[0].num_entries = 2;
  arrays[0].values = cell_values;
  arrays[1].name = "displacement";
  arrays[1].on_cells = 0;
  arrays[1].components = 3;
  arrays[1].num_entries = 12;
  arrays[1].values = point_values;
  hxs_write_options_init(&options);
  options.arrays = arrays;
  options.num_arrays = 2;
  assert_status(hxs_mesh_write(mesh, path, &options), HXS_OK);
  assert_status(hxs_mesh_read(path, NULL, &back), HXS_OK);
  assert_status(hxs_mesh_num_arrays(back, &n), HXS_OK);
  assert_int_equal(n, 2);
  for (i = 0; i < n; ++i) {
    assert_status(hxs_mesh_get_array_info(back, i, &name, &on_cells, &components), HXS_OK);
    if (strcmp(name, "component") == 0) {
      assert_int_equal(on_cells, 1);
      assert_int_equal(components, 1);
      assert_status(hxs_mesh_copy_array(back, i, got, 36, &required), HXS_OK);
      assert_int_equal(required, 2);
      assert_double_near(got[0], 3.5, 0, 0);
      assert_double_near(got[1], -1.25, 0, 0);
      ++found;
    } else if (strcmp(name, "displacement") == 0) {
      assert_int_equal(on_cells, 0);
      assert_int_equal(components, 3);
      assert_status(hxs_mesh_copy_array(back, i, got, 36, &required), HXS_OK);
      assert_int_equal(required, 36);
      assert_double_near(got[35], 5.0, 0, 0);
      assert_status(hxs_mesh_copy_array(back, i, got, 35, &required), HXS_ERROR_BUFFER_TOO_SMALL);
      ++found;
    }
  }
  assert_int_equal(found, 2);
  assert_status(hxs_mesh_get_array_info(back, 2, &name, &on_cells, &components), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_mesh_get_array_info(back, -1, &name, &on_cells, &components), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_mesh_get_array_info(back, 0, NULL, &on_cells, &components), HXS_ERROR_INVALID_ARGUMENT);
  hxs_mesh_destroy(back);
  {
    /* keep_arrays 0 drops them after reading. */
    hxs_read_options ro;
    hxs_read_options_init(&ro);
    assert_int_equal(ro.keep_arrays, 1);
    ro.keep_arrays = 0;
    assert_status(hxs_mesh_read(path, &ro, &back), HXS_OK);
    assert_status(hxs_mesh_num_arrays(back, &n), HXS_OK);
    assert_int_equal(n, 0);
    hxs_mesh_destroy(back);
  }
  hxs_mesh_destroy(mesh);
}

/* Regression (issue 7, defect 2): an array whose length does not match the mesh is refused
 * before anything is read from it. The short buffers are heap blocks of exactly their length,
 * so reading past them would be an ASan error in the sanitizer build. */
static void test_write_refuses_arrays_of_the_wrong_length(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 1, 1); /* 12 vertices, 2 hexes */
  hxs_write_options options;
  hxs_data_array array;
  double* short_points = (double*)malloc(3 * sizeof(double));
  double* short_cells = (double*)malloc(1 * sizeof(double));
  const char* path = HXS_TEST_OUTPUT_DIR "/io_test_wrong_length.vtk";
  (void)state;
  assert_non_null(short_points);
  assert_non_null(short_cells);
  short_points[0] = short_points[1] = short_points[2] = 1.0;
  short_cells[0] = 2.0;
  remove(path);
  hxs_write_options_init(&options);
  memset(&array, 0, sizeof array);
  options.arrays = &array;
  options.num_arrays = 1;
  /* A 3-value point array for 12 vertices: one entry of 3 components. */
  array.name = "p";
  array.on_cells = 0;
  array.components = 3;
  array.num_entries = 1;
  array.values = short_points;
  assert_status(hxs_mesh_write(mesh, path, &options), HXS_ERROR_INVALID_ARGUMENT);
  assert_non_null(strstr(hxs_last_error(), "12 vertices"));
  /* 1 cell entry for 2 hexes is refused too. */
  array.name = "c";
  array.on_cells = 1;
  array.components = 1;
  array.num_entries = 1;
  array.values = short_cells;
  assert_status(hxs_mesh_write(mesh, path, &options), HXS_ERROR_INVALID_ARGUMENT);
  assert_non_null(strstr(hxs_last_error(), "2 hexes"));
  /* Nothing was written. */
  assert_null(fopen(path, "r"));
  free(short_points);
  free(short_cells);
  hxs_mesh_destroy(mesh);
}

/* Integer point and cell data written from C come back as integers where the format types its
 * arrays (legacy VTK ASCII and binary, VTU), and with their values (as doubles) in Exodus,
 * whose variables are real. */
static void test_integer_arrays_keep_their_type(void** state) {
  static const char* const paths[] = {HXS_TEST_OUTPUT_DIR "/io_int.vtk", HXS_TEST_OUTPUT_DIR "/io_int_binary.vtk",
                                      HXS_TEST_OUTPUT_DIR "/io_int.vtu", HXS_TEST_OUTPUT_DIR "/io_int.exo"};
  hxs_mesh_t* mesh = hxs_test_grid(2, 1, 1); /* 12 vertices, 2 hexes */
  int32_t material[2] = {7, -3};
  int64_t node_ids[12 * 2];
  hxs_data_array arrays[2];
  hxs_write_options options;
  size_t k;
  hxs_id i;
  (void)state;
  for (i = 0; i < 24; ++i) node_ids[i] = (int64_t)1 << 40 | i; /* beyond int32 */
  memset(arrays, 0, sizeof arrays);
  arrays[0].name = "material";
  arrays[0].on_cells = 1;
  arrays[0].components = 1;
  arrays[0].num_entries = 2;
  arrays[0].type = HXS_DATA_INT32;
  arrays[0].int32_values = material;
  arrays[1].name = "global_id";
  arrays[1].on_cells = 0;
  arrays[1].components = 2;
  arrays[1].num_entries = 12;
  arrays[1].type = HXS_DATA_INT64;
  arrays[1].int64_values = node_ids;
  for (k = 0; k < sizeof paths / sizeof paths[0]; ++k) {
    const int exodus = strstr(paths[k], ".exo") != NULL;
    hxs_mesh_t* back = NULL;
    hxs_id n = 0, found = 0;
    if ((strstr(paths[k], ".vtu") && !hxs_has_feature(HXS_FEATURE_VTU)) ||
        (exodus && !hxs_has_feature(HXS_FEATURE_EXODUS)))
      continue;
    hxs_write_options_init(&options);
    options.binary = strstr(paths[k], "binary") != NULL;
    options.arrays = arrays;
    options.num_arrays = 2;
    assert_status(hxs_mesh_write(mesh, paths[k], &options), HXS_OK);
    assert_status(hxs_mesh_read(paths[k], NULL, &back), HXS_OK);
    assert_status(hxs_mesh_num_arrays(back, &n), HXS_OK);
    for (i = 0; i < n; ++i) {
      const char* name = NULL;
      int32_t on_cells = -1, components = -1;
      hxs_data_type type = -1;
      int64_t ints[24];
      double reals[24];
      hxs_id required = 0, j;
      assert_status(hxs_mesh_get_array_info(back, i, &name, &on_cells, &components), HXS_OK);
      assert_status(hxs_mesh_get_array_type(back, i, &type), HXS_OK);
      if (strcmp(name, "material") == 0) {
        assert_int_equal(type, exodus ? HXS_DATA_FLOAT64 : HXS_DATA_INT32);
        assert_status(hxs_mesh_copy_array(back, i, reals, 24, &required), HXS_OK);
        assert_int_equal(required, 2);
        assert_double_near(reals[0], 7.0, 0, 0);
        assert_double_near(reals[1], -3.0, 0, 0);
        if (!exodus) {
          assert_status(hxs_mesh_copy_array_int64(back, i, ints, 24, &required), HXS_OK);
          assert_int_equal(ints[1], -3);
        } else {
          assert_status(hxs_mesh_copy_array_int64(back, i, ints, 24, &required), HXS_ERROR_INVALID_ARGUMENT);
        }
        ++found;
      } else if (!exodus && strcmp(name, "global_id") == 0) {
        assert_int_equal(type, HXS_DATA_INT64);
        assert_int_equal(components, 2);
        assert_status(hxs_mesh_copy_array_int64(back, i, ints, 24, &required), HXS_OK);
        assert_int_equal(required, 24);
        for (j = 0; j < 24; ++j) assert_true(ints[j] == node_ids[j]);
        ++found;
      } else if (exodus && strcmp(name, "global_id_1") == 0) {
        assert_status(hxs_mesh_copy_array(back, i, reals, 24, &required), HXS_OK);
        assert_int_equal(required, 12);
        for (j = 0; j < 12; ++j) assert_double_near(reals[j], (double)node_ids[2 * j + 1], 0, 0);
        ++found;
      }
    }
    assert_int_equal(found, 2);
    hxs_mesh_destroy(back);
  }
  /* An unknown type, a missing integer pointer and an int64 beyond 2^53 are refused. */
  hxs_write_options_init(&options);
  options.arrays = arrays;
  options.num_arrays = 1;
  arrays[0].type = 3;
  assert_status(hxs_mesh_write(mesh, paths[0], &options), HXS_ERROR_OUT_OF_RANGE);
  arrays[0].type = HXS_DATA_INT64;
  assert_status(hxs_mesh_write(mesh, paths[0], &options), HXS_ERROR_INVALID_ARGUMENT);
  assert_non_null(strstr(hxs_last_error(), "int64_values"));
  node_ids[1] = ((int64_t)1 << 53) + 1;
  arrays[0].int64_values = node_ids;
  assert_status(hxs_mesh_write(mesh, paths[0], &options), HXS_ERROR_INVALID_ARGUMENT);
  assert_non_null(strstr(hxs_last_error(), "2^53"));
  hxs_mesh_destroy(mesh);
}

static void test_write_every_format(void** state) {
  static const char* const paths[] = {HXS_TEST_OUTPUT_DIR "/io_test.vtk", HXS_TEST_OUTPUT_DIR "/io_test.vtu",
                                      HXS_TEST_OUTPUT_DIR "/io_test.mesh", HXS_TEST_OUTPUT_DIR "/io_test.ovm"};
  hxs_mesh_t* mesh = hxs_test_grid(3, 2, 1);
  hxs_id hexes[8 * 6], back_hexes[8 * 6], required = 0;
  size_t k;
  (void)state;
  assert_status(hxs_mesh_copy_hexes(mesh, hexes, 48, &required), HXS_OK);
  for (k = 0; k < sizeof paths / sizeof paths[0]; ++k) {
    hxs_mesh_t* back = NULL;
    hxs_validation_report report;
    if (strstr(paths[k], ".vtu") && !hxs_has_feature(HXS_FEATURE_VTU)) {
      assert_status(hxs_mesh_write(mesh, paths[k], NULL), HXS_ERROR_UNSUPPORTED);
      continue;
    }
    assert_status(hxs_mesh_write(mesh, paths[k], NULL), HXS_OK);
    assert_status(hxs_mesh_read(paths[k], NULL, &back), HXS_OK);
    assert_status(hxs_mesh_copy_hexes(back, back_hexes, 48, &required), HXS_OK);
    assert_int_equal(required, 48);
    hxs_validation_report_init(&report);
    assert_status(hxs_mesh_validate(back, &report), HXS_OK);
    assert_int_equal(report.valid, 1);
    assert_int_equal(report.num_boundary_quads, 2 * (6 + 3 + 2));
    hxs_mesh_destroy(back);
  }
  hxs_mesh_destroy(mesh);
}

static void test_write_bad_arguments(void** state) {
  hxs_mesh_t* mesh = hxs_test_cube();
  hxs_write_options options;
  hxs_data_array array;
  double value = 1.0;
  (void)state;
  assert_status(hxs_mesh_write(mesh, "/nonexistent/dir/out.vtk", NULL), HXS_ERROR_IO);
  assert_status(hxs_mesh_write(mesh, HXS_TEST_OUTPUT_DIR "/out.unknown-extension", NULL), HXS_ERROR_INVALID_ARGUMENT);
  hxs_write_options_init(&options);
  options.struct_size = 0;
  assert_status(hxs_mesh_write(mesh, HXS_TEST_OUTPUT_DIR "/x.vtk", &options), HXS_ERROR_VERSION_MISMATCH);
  hxs_write_options_init(&options);
  options.num_arrays = 1;
  options.arrays = NULL;
  assert_status(hxs_mesh_write(mesh, HXS_TEST_OUTPUT_DIR "/x.vtk", &options), HXS_ERROR_INVALID_ARGUMENT);
  array.name = "bad";
  array.on_cells = 1;
  array.components = 0;
  array.values = &value;
  options.arrays = &array;
  assert_status(hxs_mesh_write(mesh, HXS_TEST_OUTPUT_DIR "/x.vtk", &options), HXS_ERROR_INVALID_ARGUMENT);
  options.num_arrays = -1;
  assert_status(hxs_mesh_write(mesh, HXS_TEST_OUTPUT_DIR "/x.vtk", &options), HXS_ERROR_INVALID_ARGUMENT);
  hxs_mesh_destroy(mesh);
}

static void test_read_notes_report_skipped_sections(void** state) {
  hxs_mesh_t* mesh = NULL;
  char text[4096];
  size_t required = 0;
  (void)state;
  hxs_id sides = 0, set_id = 0;
  const char* set_name = NULL;
  /* knob.mesh's 708 boundary quads have reference 0: skipped and noted. */
  assert_status(hxs_mesh_read(HXS_SHARED_DATA_DIR "/hex/pz_hexalab_copies/knob.mesh", NULL, &mesh), HXS_OK);
  assert_status(hxs_mesh_copy_read_notes(mesh, NULL, 0, &required), HXS_OK);
  assert_true(required > 1);
  assert_status(hxs_mesh_copy_read_notes(mesh, text, sizeof text, &required), HXS_OK);
  assert_non_null(strstr(text, "708"));
  hxs_mesh_destroy(mesh);
  /* block_in.mesh's 1200 quads have reference 1: they become side set 1. */
  assert_status(hxs_mesh_read(HXS_SHARED_DATA_DIR "/hex/livesu2015_edgecone/block_in.mesh", NULL, &mesh), HXS_OK);
  assert_status(hxs_mesh_get_set_info(mesh, HXS_SET_SIDE, 0, &set_id, &set_name, &sides), HXS_OK);
  assert_int_equal(sides, 1200);
  assert_int_equal(set_id, 1);
  hxs_mesh_destroy(mesh);
}

static void test_surfaces(void** state) {
  hxs_surface_t* surface = (hxs_surface_t*)&surface;
  hxs_id n = 0;
  (void)state;
  assert_status(hxs_surface_read(NULL, &surface), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(surface);
  assert_status(hxs_surface_read("/nonexistent.off", NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_true(hxs_surface_read("/nonexistent/dir/x.off", &surface) != HXS_OK);
  assert_null(surface);
  if (!hxs_has_feature(HXS_FEATURE_SURFACES)) {
    assert_status(hxs_surface_read(HXS_SHARED_DATA_DIR "/surf/cinolib_torus.obj", &surface), HXS_ERROR_UNSUPPORTED);
    return;
  }
  /* cinolib's torus (MIT): 768 vertices, 1536 triangles per ../shared/data/MANIFEST.md */
  assert_status(hxs_surface_read(HXS_SHARED_DATA_DIR "/surf/cinolib_torus.obj", &surface), HXS_OK);
  assert_status(hxs_surface_num_vertices(surface, &n), HXS_OK);
  assert_int_equal(n, 768);
  assert_status(hxs_surface_num_triangles(surface, &n), HXS_OK);
  assert_int_equal(n, 1536);
  {
    hxs_id required = 0;
    hxs_id* ids = (hxs_id*)malloc(sizeof(hxs_id) * 3 * 1536);
    double* xyz = (double*)malloc(sizeof(double) * 3 * 768);
    int i;
    hxs_id max_id = -1;
    assert_status(hxs_surface_copy_triangles(surface, ids, 3 * 1536, &required), HXS_OK);
    assert_int_equal(required, 3 * 1536);
    for (i = 0; i < 3 * 1536; ++i) max_id = ids[i] > max_id ? ids[i] : max_id;
    assert_int_equal(max_id, 767);
    assert_status(hxs_surface_copy_vertices(surface, xyz, 3 * 768 - 1, &required), HXS_ERROR_BUFFER_TOO_SMALL);
    assert_int_equal(required, 3 * 768);
    assert_status(hxs_surface_copy_vertices(surface, xyz, 3 * 768, &required), HXS_OK);
    free(ids);
    free(xyz);
  }
  assert_status(hxs_surface_num_vertices(surface, NULL), HXS_ERROR_INVALID_ARGUMENT);
  hxs_surface_destroy(surface);
  assert_status(hxs_surface_num_vertices(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_surface_num_triangles(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_surface_copy_vertices(NULL, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_surface_copy_triangles(NULL, NULL, 0, &n), HXS_ERROR_INVALID_HANDLE);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_read_example),
      cmocka_unit_test(test_read_bad_arguments_and_files),
      cmocka_unit_test(test_write_and_read_back_with_arrays),
    cmocka_unit_test(test_write_refuses_arrays_of_the_wrong_length),
      cmocka_unit_test(test_integer_arrays_keep_their_type),
      cmocka_unit_test(test_write_every_format),
      cmocka_unit_test(test_write_bad_arguments),
      cmocka_unit_test(test_read_notes_report_skipped_sections),
      cmocka_unit_test(test_surfaces),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
