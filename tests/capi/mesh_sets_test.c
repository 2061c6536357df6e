/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: boundary faces, sets, meshes from solver arrays. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdio.h>
#include <cmocka.h>

#include "test_support.h"

/* Two unit cubes side by side in x: vertex (i,j,k) = i + 3(j + 2k). */
static const double kXyz[36] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0,
                                0, 0, 1, 1, 0, 1, 2, 0, 1, 0, 1, 1, 1, 1, 1, 2, 1, 1};
static const int32_t kHexes1[16] = {1, 2, 5, 4, 7, 8, 11, 10, 2, 3, 6, 5, 8, 9, 12, 11};

static hxs_mesh_t* two_cubes(void) {
  hxs_mesh_arrays a;
  hxs_mesh_t* mesh = NULL;
  hxs_mesh_arrays_init(&a);
  a.num_vertices = 12;
  a.num_hexes = 2;
  a.xyz = kXyz;
  a.hexes32 = kHexes1;
  a.id_base = 1;
  assert_status(hxs_mesh_create_from(&a, &mesh), HXS_OK);
  return mesh;
}

static void test_create_from_variants_agree(void** state) {
  double x[12], y[12], z[12];
  int64_t hexes0[16];
  hxs_mesh_arrays a;
  hxs_mesh_t *m1, *m2 = NULL;
  hxs_id ids1[16], ids2[16], n = 0;
  int i;
  (void)state;
  for (i = 0; i < 12; ++i) x[i] = kXyz[3 * i], y[i] = kXyz[3 * i + 1], z[i] = kXyz[3 * i + 2];
  for (i = 0; i < 16; ++i) hexes0[i] = kHexes1[i] - 1;
  m1 = two_cubes();
  hxs_mesh_arrays_init(&a);
  a.num_vertices = 12;
  a.num_hexes = 2;
  a.x = x, a.y = y, a.z = z;
  a.hexes64 = hexes0;
  assert_status(hxs_mesh_create_from(&a, &m2), HXS_OK);
  assert_status(hxs_mesh_copy_hexes(m1, ids1, 16, &n), HXS_OK);
  assert_status(hxs_mesh_copy_hexes(m2, ids2, 16, &n), HXS_OK);
  assert_memory_equal(ids1, ids2, sizeof ids1);
  assert_int_equal(ids1[0], 0);
  assert_int_equal(ids1[15], 10);
  hxs_mesh_destroy(m2);
  /* Bad inputs. */
  a.xyz = kXyz; /* both layouts */
  assert_status(hxs_mesh_create_from(&a, &m2), HXS_ERROR_INVALID_ARGUMENT);
  assert_null(m2);
  assert_true(hxs_last_error()[0] != '\0');
  a.xyz = NULL;
  a.id_base = 1; /* 0-based ids read as 1-based: id 0 is out of range */
  assert_status(hxs_mesh_create_from(&a, &m2), HXS_ERROR_OUT_OF_RANGE);
  a.id_base = 2;
  assert_status(hxs_mesh_create_from(&a, &m2), HXS_ERROR_INVALID_ARGUMENT);
  a.id_base = 0;
  a.hexes32 = kHexes1; /* both id widths */
  assert_status(hxs_mesh_create_from(&a, &m2), HXS_ERROR_INVALID_ARGUMENT);
  a.hexes32 = NULL;
  a.struct_size = 0;
  assert_status(hxs_mesh_create_from(&a, &m2), HXS_ERROR_VERSION_MISMATCH);
  assert_status(hxs_mesh_create_from(NULL, &m2), HXS_OK); /* NULL arrays: the empty mesh */
  assert_status(hxs_mesh_num_hexes(m2, &n), HXS_OK);
  assert_int_equal(n, 0);
  hxs_mesh_destroy(m2);
  hxs_mesh_destroy(m1);
}

static void test_boundary_faces_match_boundary_quads(void** state) {
  hxs_mesh_t* mesh = two_cubes();
  hxs_id faces[20], quads[40], hexes[16], n = 0, nq = 0;
  int q, k, c;
  static const int kFaceCorners[6][4] = {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  (void)state;
  assert_status(hxs_mesh_copy_boundary_faces(mesh, NULL, 0, &n), HXS_OK);
  assert_int_equal(n, 20); /* 10 boundary quads */
  assert_status(hxs_mesh_copy_boundary_faces(mesh, faces, 19, &n), HXS_ERROR_BUFFER_TOO_SMALL);
  assert_status(hxs_mesh_copy_boundary_faces(mesh, faces, 20, &n), HXS_OK);
  assert_status(hxs_mesh_copy_boundary_quads(mesh, quads, 40, &nq), HXS_OK);
  assert_status(hxs_mesh_copy_hexes(mesh, hexes, 16, &n), HXS_OK);
  for (q = 0; q < 10; ++q) {
    const hxs_id h = faces[2 * q], f = faces[2 * q + 1];
    assert_true(h >= 0 && h < 2 && f >= 0 && f < 6);
    assert_false(h == 0 && f == 1); /* the shared face is interior */
    /* The face's corners are the boundary quad's, as a set. */
    for (k = 0; k < 4; ++k) {
      int found = 0;
      for (c = 0; c < 4; ++c) found |= hexes[8 * h + kFaceCorners[f][c]] == quads[4 * q + k];
      assert_true(found);
    }
  }
  assert_status(hxs_mesh_copy_boundary_faces(NULL, faces, 20, &n), HXS_ERROR_INVALID_HANDLE);
  hxs_mesh_destroy(mesh);
}

static void test_sets_survive_a_file_round_trip(void** state) {
  hxs_mesh_t *mesh = two_cubes(), *a = NULL, *b = NULL, *c = NULL, *back = NULL;
  const hxs_id side_hexes[2] = {0, 1};
  const hxs_id side_faces[2] = {0, 1}; /* x = 0 and x = 2 faces */
  const hxs_id bad_faces[1] = {6};
  const hxs_id nodes[2] = {0, 11};
  const hxs_id labels[2] = {7, 3};
  const char* name = NULL;
  hxs_id id = 0, size = 0, n = 0, values[8];
  const char* paths[4] = {"hxs_capi_sets_test.msh", "hxs_capi_sets_test.mesh", "hxs_capi_sets_test.exo",
                          "hxs_capi_sets_test.cgns"};
  int p;
  (void)state;
  assert_status(hxs_mesh_with_side_set(mesh, 5, "ends", side_hexes, side_faces, 2, &a), HXS_OK);
  assert_status(hxs_mesh_with_node_set(a, 2, "corners", nodes, 2, &b), HXS_OK);
  assert_status(hxs_mesh_with_blocks_from_labels(b, labels, 2, 1, "part", &c), HXS_OK);
  assert_status(hxs_mesh_num_sets(mesh, HXS_SET_SIDE, &n), HXS_OK);
  assert_int_equal(n, 0); /* inputs are never modified */
  assert_status(hxs_mesh_with_side_set(mesh, 5, "bad", side_hexes, bad_faces, 1, &back), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_with_node_set(mesh, 0, "bad", nodes, 2, &back), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_with_element_block(c, 9, "twice", side_hexes, 1, &back), HXS_ERROR_INVALID_ARGUMENT);
  assert_status(hxs_mesh_num_sets(mesh, 9, &n), HXS_ERROR_OUT_OF_RANGE);
  assert_null(back);
  for (p = 0; p < 4; ++p) {
    if (p == 2 && !hxs_has_feature(HXS_FEATURE_EXODUS)) continue;
    if (p == 3 && !hxs_has_feature(HXS_FEATURE_CGNS)) continue;
    assert_status(hxs_mesh_write(c, paths[p], NULL), HXS_OK);
    assert_status(hxs_mesh_read(paths[p], NULL, &back), HXS_OK);
    assert_status(hxs_mesh_num_sets(back, HXS_SET_SIDE, &n), HXS_OK);
    assert_int_equal(n, 1);
    assert_status(hxs_mesh_get_set_info(back, HXS_SET_SIDE, 0, &id, &name, &size), HXS_OK);
    if (p != 3) assert_int_equal(id, 5); /* CGNS numbers its BCs 1, 2, ... */
    assert_int_equal(size, 2);
    assert_status(hxs_mesh_copy_side_set(back, 0, values, 8, &n), HXS_OK);
    assert_int_equal(n, 4);
    /* Every format keeps the hex order (CGNS too, though block 4 holds hex 1 and comes
     * first in label order): the sides are (hex 0, face 0) and (hex 1, face 1). */
    assert_true((values[0] == 0 && values[1] == 0 && values[2] == 1 && values[3] == 1) ||
                (values[0] == 1 && values[1] == 1 && values[2] == 0 && values[3] == 0));
    assert_status(hxs_mesh_num_sets(back, HXS_SET_ELEMENT_BLOCK, &n), HXS_OK);
    assert_int_equal(n, 2);
    assert_status(hxs_mesh_get_set_info(back, HXS_SET_ELEMENT_BLOCK, 0, &id, &name, &size), HXS_OK);
    if (p != 3) assert_int_equal(id, 4); /* label 3 + offset 1 */
    assert_status(hxs_mesh_copy_element_block(back, 0, values, 8, &n), HXS_OK);
    assert_int_equal(n, 1);
    assert_status(hxs_mesh_copy_node_set(back, 0, values, 8, &n), HXS_OK);
    assert_int_equal(n, 2);
    assert_int_equal(values[1], 11);
    assert_status(hxs_mesh_copy_node_set(back, 1, values, 8, &n), HXS_ERROR_OUT_OF_RANGE);
    hxs_mesh_destroy(back);
    back = NULL;
    remove(paths[p]);
  }
  hxs_mesh_destroy(a);
  hxs_mesh_destroy(b);
  hxs_mesh_destroy(c);
  hxs_mesh_destroy(mesh);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_create_from_variants_agree),
      cmocka_unit_test(test_boundary_faces_match_boundary_quads),
      cmocka_unit_test(test_sets_survive_a_file_round_trip),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
