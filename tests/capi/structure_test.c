/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: structure extraction, counts, copies, sheets and chords, viewing files. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "test_support.h"

#define BIRD HXS_SHARED_DATA_DIR "/hex/xu2019_weighted_ranking_simplified/octree__bird_input_tri_hexa_simplified_opt.vtk"

static hxs_structure_t* extract_or_fail(const hxs_mesh_t* mesh) {
  hxs_structure_t* s = NULL;
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_OK);
  assert_non_null(s);
  return s;
}

static hxs_id* copy_all(hxs_status (*fn)(const hxs_structure_t*, hxs_id*, hxs_id, hxs_id*), const hxs_structure_t* s,
                        hxs_id* out_n) {
  hxs_id n = -1, again = -1;
  hxs_id* values;
  assert_status(fn(s, NULL, 0, &n), HXS_OK);
  assert_true(n >= 0);
  values = (hxs_id*)malloc(sizeof(hxs_id) * (size_t)(n + 1));
  assert_status(fn(s, values, n, &again), HXS_OK);
  assert_int_equal(again, n);
  *out_n = n;
  return values;
}

static void test_destroy_and_init_null_are_harmless(void** state) {
  (void)state;
  hxs_structure_destroy(NULL);
  hxs_structure_options_init(NULL);
}

static void test_grid_is_one_cube(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 3, 4);
  hxs_structure_t* s;
  hxs_id n = -1, i, count;
  hxs_id* v;
  int hits[3] = {0, 0, 0};
  (void)state;
  s = extract_or_fail(mesh);
  assert_status(hxs_structure_num_singular_edges(s, &n), HXS_OK);
  assert_int_equal(n, 12);
  assert_status(hxs_structure_num_singular_nodes(s, &n), HXS_OK);
  assert_int_equal(n, 8);
  assert_status(hxs_structure_num_singular_edges_of_valence(s, 1, &n), HXS_OK);
  assert_int_equal(n, 12);
  assert_status(hxs_structure_num_singular_edges_of_valence(s, 3, &n), HXS_OK);
  assert_int_equal(n, 0);
  assert_status(hxs_structure_num_nodes(s, &n), HXS_OK);
  assert_int_equal(n, 8);
  assert_status(hxs_structure_num_edges(s, &n), HXS_OK);
  assert_int_equal(n, 12);
  assert_status(hxs_structure_num_patches(s, &n), HXS_OK);
  assert_int_equal(n, 6);
  assert_status(hxs_structure_num_components(s, &n), HXS_OK);
  assert_int_equal(n, 1);
  assert_status(hxs_structure_num_sheets(s, &n), HXS_OK);
  assert_int_equal(n, 3);
  assert_status(hxs_structure_num_chords(s, &n), HXS_OK);
  assert_int_equal(n, 3);
  assert_status(hxs_structure_num_degenerate_components(s, &n), HXS_OK);
  assert_int_equal(n, 0);

  v = copy_all(hxs_structure_copy_singular_edge_values, s, &count);
  assert_int_equal(count, 3 * 12);
  for (i = 0; i < 12; ++i) {
    assert_int_equal(v[3 * i], 1);     /* valence */
    assert_int_equal(v[3 * i + 1], 1); /* boundary */
    assert_int_equal(v[3 * i + 2], 0); /* open */
  }
  free(v);
  v = copy_all(hxs_structure_copy_singular_edge_nodes, s, &count);
  assert_int_equal(count, 2 * 12);
  for (i = 0; i < 24; ++i) assert_true(v[i] >= 0 && v[i] < 8);
  free(v);
  {
    /* The summary has the same counts as the single queries. */
    hxs_structure_summary sum;
    hxs_structure_summary_init(&sum);
    assert_status(hxs_structure_get_summary(s, &sum), HXS_OK);
    assert_int_equal(sum.num_hexes, 24);
    assert_int_equal(sum.num_singular_edges, 12);
    assert_int_equal(sum.num_closed_singular_edges, 0);
    assert_int_equal(sum.num_singular_nodes, 8);
    assert_int_equal(sum.max_singular_valence, 1);
    assert_int_equal(sum.num_nodes, 8);
    assert_int_equal(sum.num_edges, 12);
    assert_int_equal(sum.num_patches, 6);
    assert_int_equal(sum.num_components, 1);
    assert_int_equal(sum.num_degenerate_components, 0);
    assert_int_equal(sum.num_sheets, 3);
    assert_int_equal(sum.num_regular_sheets, 3);
    assert_int_equal(sum.num_closed_sheets, 0);
    assert_int_equal(sum.num_chords, 3);
    assert_int_equal(sum.num_regular_chords, 3);
    assert_int_equal(sum.num_tangled_chords, 0);
  }
  v = copy_all(hxs_structure_copy_singular_edge_offsets, s, &count);
  assert_int_equal(count, 13);
  assert_int_equal(v[0], 0);
  n = v[12];
  free(v);
  /* 4 edges of 2 mesh edges, 4 of 3, 4 of 4: 4*(3+4+5) chain vertices */
  assert_int_equal(n, 4 * (3 + 4 + 5));
  v = copy_all(hxs_structure_copy_singular_edge_vertices, s, &count);
  assert_int_equal(count, n);
  for (i = 0; i < count; ++i) assert_true(v[i] >= 0 && v[i] < 60);
  free(v);

  v = copy_all(hxs_structure_copy_hex_components, s, &count);
  assert_int_equal(count, 24);
  for (i = 0; i < 24; ++i) assert_int_equal(v[i], 0);
  free(v);
  v = copy_all(hxs_structure_copy_hex_ijk, s, &count);
  assert_int_equal(count, 72);
  for (i = 0; i < 24; ++i) assert_int_equal(v[3 * i] + 2 * (v[3 * i + 1] + 3 * v[3 * i + 2]), i);
  free(v);
  v = copy_all(hxs_structure_copy_component_dims, s, &count);
  assert_int_equal(count, 3);
  assert_int_equal(v[0], 2);
  assert_int_equal(v[1], 3);
  assert_int_equal(v[2], 4);
  free(v);
  v = copy_all(hxs_structure_copy_component_corners, s, &count);
  assert_int_equal(count, 8);
  /* vertex (i,j,k) of the grid has id i + 3 (j + 4 k) */
  assert_int_equal(v[0], 0);
  assert_int_equal(v[1], 2);
  assert_int_equal(v[2], 2 + 3 * 3);
  assert_int_equal(v[3], 3 * 3);
  assert_int_equal(v[4], 3 * 4 * 4);
  assert_int_equal(v[6], 2 + 3 * (3 + 4 * 4));
  free(v);
  v = copy_all(hxs_structure_copy_degenerate_components, s, &count);
  assert_int_equal(count, 0);
  free(v);

  v = copy_all(hxs_structure_copy_edge_sheets, s, &count);
  assert_int_equal(count, 12);
  for (i = 0; i < 12; ++i) {
    assert_true(v[i] >= 0 && v[i] < 3);
    ++hits[v[i]];
  }
  assert_int_equal(hits[0], 4);
  assert_int_equal(hits[1], 4);
  assert_int_equal(hits[2], 4);
  free(v);
  v = copy_all(hxs_structure_copy_patch_chords, s, &count);
  assert_int_equal(count, 6);
  hits[0] = hits[1] = hits[2] = 0;
  for (i = 0; i < 6; ++i) ++hits[v[i]];
  assert_int_equal(hits[0], 2);
  assert_int_equal(hits[1], 2);
  assert_int_equal(hits[2], 2);
  free(v);
  v = copy_all(hxs_structure_copy_sheets, s, &count);
  assert_int_equal(count, 6);
  for (i = 0; i < 3; ++i) {
    assert_int_equal(v[2 * i], 0);
    assert_int_equal(v[2 * i + 1], HXS_CONFIGURATION_REGULAR);
  }
  free(v);
  v = copy_all(hxs_structure_copy_chords, s, &count);
  assert_int_equal(count, 6);
  free(v);
  {
    hxs_id ids[16], required = -1;
    assert_status(hxs_structure_copy_sheet_members(s, 0, HXS_MEMBER_COMPONENTS, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 1);
    assert_int_equal(ids[0], 0);
    assert_status(hxs_structure_copy_sheet_members(s, 2, HXS_MEMBER_MIDDLE_EDGES, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 4);
    assert_status(hxs_structure_copy_sheet_members(s, 1, HXS_MEMBER_SIDE_EDGES, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 8);
    assert_status(hxs_structure_copy_sheet_members(s, 1, HXS_MEMBER_NODES, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 8);
    assert_status(hxs_structure_copy_sheet_members(s, 0, HXS_MEMBER_TANGLED_COMPONENTS, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 0);
    assert_status(hxs_structure_copy_chord_members(s, 0, HXS_MEMBER_MIDDLE_PATCHES, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 2);
    assert_status(hxs_structure_copy_chord_members(s, 0, HXS_MEMBER_SIDE_PATCHES, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 4);
    assert_status(hxs_structure_copy_chord_members(s, 0, HXS_MEMBER_MIDDLE_EDGES, ids, 16, &required), HXS_OK);
    assert_int_equal(required, 8);
  }
  {
    size_t size = 0;
    char text[4] = "xyz";
    assert_status(hxs_structure_copy_problems(s, NULL, 0, &size), HXS_OK);
    assert_int_equal(size, 1);
    assert_status(hxs_structure_copy_problems(s, text, sizeof text, &size), HXS_OK);
    assert_string_equal(text, "");
  }
  hxs_structure_destroy(s);
  hxs_mesh_destroy(mesh);
}

static void test_published_counts_of_a_real_mesh(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_structure_t* s;
  hxs_id n = -1, count, i, offsets_count, total = 0;
  hxs_id *v, *offsets;
  (void)state;
  assert_status(hxs_mesh_read(BIRD, NULL, &mesh), HXS_OK);
  s = extract_or_fail(mesh);
  /* the reference implementation printed "B_V B_E B_F B_H C: 257 661 576 171 3680" */
  assert_status(hxs_structure_num_nodes(s, &n), HXS_OK);
  assert_int_equal(n, 257);
  assert_status(hxs_structure_num_edges(s, &n), HXS_OK);
  assert_int_equal(n, 661);
  assert_status(hxs_structure_num_patches(s, &n), HXS_OK);
  assert_int_equal(n, 576);
  assert_status(hxs_structure_num_components(s, &n), HXS_OK);
  assert_int_equal(n, 171);
  /* singular edges by valence add up; edges' chains agree with their offsets */
  v = copy_all(hxs_structure_copy_singular_edge_values, s, &count);
  for (i = 1; i <= 8; ++i) {
    hxs_id k = 0, j;
    assert_status(hxs_structure_num_singular_edges_of_valence(s, (int32_t)i, &n), HXS_OK);
    for (j = 0; j < count; j += 3) k += v[j] == i;
    assert_int_equal(n, k);
    total += n;
  }
  assert_int_equal(total, count / 3);
  free(v);
  offsets = copy_all(hxs_structure_copy_edge_offsets, s, &offsets_count);
  v = copy_all(hxs_structure_copy_edge_vertices, s, &count);
  assert_int_equal(offsets_count, 662);
  assert_int_equal(offsets[661], count);
  free(v);
  free(offsets);
  v = copy_all(hxs_structure_copy_edge_nodes, s, &count);
  assert_int_equal(count, 2 * 661);
  for (i = 0; i < 2 * 661; ++i) assert_true(v[i] >= 0 && v[i] < 257);
  free(v);
  v = copy_all(hxs_structure_copy_edge_singular_edges, s, &count);
  assert_int_equal(count, 661);
  assert_status(hxs_structure_num_singular_edges(s, &n), HXS_OK);
  for (i = 0; i < 661; ++i) assert_true(v[i] >= -1 && v[i] < n);
  free(v);
  v = copy_all(hxs_structure_copy_edge_boundary, s, &count);
  assert_int_equal(count, 661);
  for (i = 0; i < 661; ++i) assert_true(v[i] == 0 || v[i] == 1);
  free(v);
  v = copy_all(hxs_structure_copy_patch_components, s, &count);
  assert_int_equal(count, 2 * 576);
  for (i = 0; i < 576; ++i) assert_true(v[2 * i] >= 0 && v[2 * i] < 171 && v[2 * i + 1] >= -1 && v[2 * i + 1] < 171);
  free(v);
  v = copy_all(hxs_structure_copy_patch_nodes, s, &count);
  assert_int_equal(count, 4 * 576);
  for (i = 0; i < 4 * 576; ++i) assert_true(v[i] >= -1 && v[i] < 257);
  free(v);
  v = copy_all(hxs_structure_copy_nodes, s, &count);
  assert_int_equal(count, 257);
  free(v);
  v = copy_all(hxs_structure_copy_singular_nodes, s, &count);
  assert_status(hxs_structure_num_singular_nodes(s, &n), HXS_OK);
  assert_int_equal(count, n);
  free(v);
  /* the structure owns its data: it outlives the mesh */
  hxs_mesh_destroy(mesh);
  assert_status(hxs_structure_num_components(s, &n), HXS_OK);
  assert_int_equal(n, 171);
  hxs_structure_destroy(s);
}

static void test_bad_arguments(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(1, 1, 2);
  hxs_structure_t* s = (hxs_structure_t*)&s; /* must be reset to NULL on failure */
  hxs_id n = 0, buffer[4] = {7, 7, 7, 7}, required = -1;
  (void)state;
  assert_status(hxs_structure_extract(NULL, NULL, &s), HXS_ERROR_INVALID_HANDLE);
  assert_null(s);
  assert_status(hxs_structure_extract(mesh, NULL, NULL), HXS_ERROR_INVALID_ARGUMENT);
  s = extract_or_fail(mesh);
  assert_status(hxs_structure_num_components(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_structure_num_components(s, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_structure_num_singular_edges(NULL, &n), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_structure_num_sheets(s, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_structure_num_singular_edges_of_valence(s, 0, &n), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_structure_copy_hex_components(NULL, buffer, 4, &required), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_structure_copy_hex_components(s, NULL, 0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  /* too small: the status, the size, and the buffer untouched */
  assert_status(hxs_structure_copy_hex_ijk(s, buffer, 4, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_int_equal(required, 6);
  assert_int_equal(buffer[0], 7);
  assert_int_equal(buffer[3], 7);
  assert_status(hxs_structure_copy_hex_ijk(s, buffer, -1, &required), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_status(hxs_structure_copy_sheet_members(s, -1, HXS_MEMBER_COMPONENTS, buffer, 4, &required),
                HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_structure_copy_sheet_members(s, 3, HXS_MEMBER_COMPONENTS, buffer, 4, &required),
                HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_structure_copy_chord_members(s, 3, HXS_MEMBER_COMPONENTS, buffer, 4, &required),
                HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_structure_copy_sheet_members(s, 0, 10, buffer, 4, &required), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_structure_copy_chord_members(s, 0, -1, buffer, 4, &required), HXS_ERROR_OUT_OF_RANGE);
  assert_status(hxs_structure_copy_problems(s, NULL, 0, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_structure_copy_problems(NULL, NULL, 0, NULL), HXS_ERROR_INVALID_HANDLE);
  /* a mesh handle is not a structure handle */
  assert_status(hxs_structure_num_nodes((const hxs_structure_t*)(const void*)mesh, &n), HXS_ERROR_INVALID_HANDLE);
  hxs_structure_destroy(s);
  hxs_mesh_destroy(mesh);
}

static int32_t count_calls(double fraction, const char* stage, void* user_data) {
  int* calls = (int*)user_data;
  assert_true(fraction >= 0.0 && fraction <= 1.0);
  assert_non_null(stage);
  ++*calls;
  return 0;
}

static int32_t cancel_at_once(double fraction, const char* stage, void* user_data) {
  (void)fraction;
  (void)stage;
  (void)user_data;
  return 1;
}

static void test_options(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(3, 3, 3);
  hxs_structure_t* s = NULL;
  hxs_structure_options options;
  int calls = 0;
  hxs_id n = 0;
  (void)state;
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_OK);
  hxs_structure_destroy(s);
  hxs_structure_options_init(&options);
  assert_int_equal(options.struct_size, sizeof options);
  assert_null(options.progress);
  options.progress = count_calls;
  options.user_data = &calls;
  assert_status(hxs_structure_extract(mesh, &options, &s), HXS_OK);
  assert_true(calls > 3);
  assert_status(hxs_structure_num_components(s, &n), HXS_OK);
  assert_int_equal(n, 1);
  hxs_structure_destroy(s);
  options.progress = cancel_at_once;
  s = (hxs_structure_t*)&s;
  assert_status(hxs_structure_extract(mesh, &options, &s), HXS_ERROR_CANCELLED);
  assert_null(s);
  options.struct_size = 0;
  assert_status(hxs_structure_extract(mesh, &options, &s), HXS_ERROR_VERSION_MISMATCH);
  options.struct_size = sizeof options + 8;
  assert_status(hxs_structure_extract(mesh, &options, &s), HXS_ERROR_VERSION_MISMATCH);
  assert_null(s);
  hxs_mesh_destroy(mesh);
}

static void test_empty_mesh(void** state) {
  hxs_mesh_t* mesh = NULL;
  hxs_structure_t* s = NULL;
  hxs_id n = -1, required = -1;
  (void)state;
  assert_status(hxs_mesh_create(NULL, 0, NULL, 0, &mesh), HXS_OK);
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_OK);
  assert_status(hxs_structure_num_components(s, &n), HXS_OK);
  assert_int_equal(n, 0);
  assert_status(hxs_structure_num_singular_edges(s, &n), HXS_OK);
  assert_int_equal(n, 0);
  assert_status(hxs_structure_copy_singular_edge_offsets(s, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 1);
  assert_status(hxs_structure_copy_hex_ijk(s, NULL, 0, &required), HXS_OK);
  assert_int_equal(required, 0);
  hxs_structure_destroy(s);
  hxs_mesh_destroy(mesh);
}

static void test_non_manifold_mesh_is_refused(void** state) {
  /* two cubes sharing one edge */
  static const double xyz[14 * 3] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1,
                                     0, 1, 1, 2, 1, 0, 2, 2, 0, 1, 2, 0, 2, 1, 1, 2, 2, 1, 1, 2, 1};
  static const hxs_id hexes[16] = {0, 1, 2, 3, 4, 5, 6, 7, 2, 8, 9, 10, 6, 11, 12, 13};
  hxs_mesh_t* mesh = NULL;
  hxs_structure_t* s = NULL;
  (void)state;
  assert_status(hxs_mesh_create(xyz, 14, hexes, 2, &mesh), HXS_OK);
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_ERROR_INVALID_MESH);
  assert_null(s);
  assert_non_null(strstr(hxs_last_error(), "manifold"));
  hxs_mesh_destroy(mesh);
}

static void test_repeated_vertex_is_refused(void** state) {
  static const hxs_id hex[8] = {0, 1, 2, 3, 4, 5, 6, 6};
  hxs_mesh_t* mesh = NULL;
  hxs_structure_t* s = NULL;
  (void)state;
  assert_status(hxs_mesh_create(hxs_test_cube_xyz, 8, hex, 1, &mesh), HXS_OK);
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_ERROR_INVALID_MESH);
  assert_null(s);
  hxs_mesh_destroy(mesh);
}

static int starts_with_vtk_header(const char* path) {
  char line[32] = {0};
  FILE* f = fopen(path, "r");
  if (!f) return 0;
  if (!fgets(line, sizeof line, f)) line[0] = 0;
  fclose(f);
  return strncmp(line, "# vtk DataFile", 14) == 0;
}

static void test_write_viewing_files(void** state) {
  hxs_mesh_t* mesh = hxs_test_grid(2, 2, 2);
  hxs_mesh_t* other = hxs_test_grid(1, 1, 1);
  hxs_structure_t* s;
  const char* singular = HXS_TEST_OUTPUT_DIR "/structure_test_singular.vtk";
  const char* wireframe = HXS_TEST_OUTPUT_DIR "/structure_test_wireframe.vtk";
  (void)state;
  s = extract_or_fail(mesh);
  remove(singular);
  remove(wireframe);
  assert_status(hxs_structure_write_singular_edges(s, mesh, singular), HXS_OK);
  assert_true(starts_with_vtk_header(singular));
  assert_status(hxs_structure_write_wireframe(s, mesh, wireframe), HXS_OK);
  assert_true(starts_with_vtk_header(wireframe));
  assert_status(hxs_structure_write_wireframe(s, other, wireframe), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_structure_write_wireframe(s, mesh, NULL), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_structure_write_wireframe(NULL, mesh, wireframe), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_structure_write_singular_edges(s, NULL, singular), HXS_ERROR_INVALID_HANDLE);
  assert_status(hxs_structure_write_singular_edges(s, mesh, HXS_TEST_OUTPUT_DIR "/no/such/folder/x.vtk"),
                HXS_ERROR_IO);
  /* a failed write leaves the earlier file in place */
  assert_true(starts_with_vtk_header(wireframe));
  hxs_structure_destroy(s);
  hxs_mesh_destroy(other);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_destroy_and_init_null_are_harmless),
      cmocka_unit_test(test_grid_is_one_cube),
      cmocka_unit_test(test_published_counts_of_a_real_mesh),
      cmocka_unit_test(test_bad_arguments),
      cmocka_unit_test(test_options),
      cmocka_unit_test(test_empty_mesh),
      cmocka_unit_test(test_non_manifold_mesh_is_refused),
      cmocka_unit_test(test_repeated_vertex_is_refused),
      cmocka_unit_test(test_write_viewing_files),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
