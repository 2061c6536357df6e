/* SPDX-License-Identifier: BSD-3-Clause */
/* C ABI tests: block lattices and interfaces on shared meshes. Every hex of a non-degenerate
 * component lies in exactly one lattice position; each lattice cell's 8 vertices are its
 * hex's; every interface maps each face vertex of block a onto the same vertex of block b. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <stdlib.h>
#include <cmocka.h>

#include "test_support.h"

static int same_set(const hxs_id* a, const hxs_id* b) {
  int i, j;
  for (i = 0; i < 8; ++i) {
    int found = 0;
    for (j = 0; j < 8; ++j) found |= a[i] == b[j];
    if (!found) return 0;
  }
  return 1;
}

static hxs_id lattice_vertex(const hxs_id* v, const hxs_id* d, hxs_id i, hxs_id j, hxs_id k) {
  return v[i + (d[0] + 1) * (j + (d[1] + 1) * k)];
}

static void check_mesh(const char* path) {
  hxs_mesh_t* mesh = NULL;
  hxs_structure_t* s = NULL;
  hxs_id nh = 0, nc = 0, n = 0, c, i, j, k, nf = 0, f;
  hxs_id *hexes, *dims, *seen, *comp, **verts, *faces;
  assert_status(hxs_mesh_read(path, NULL, &mesh), HXS_OK);
  assert_status(hxs_structure_extract(mesh, NULL, &s), HXS_OK);
  assert_status(hxs_mesh_num_hexes(mesh, &nh), HXS_OK);
  assert_status(hxs_structure_num_components(s, &nc), HXS_OK);
  hexes = malloc(sizeof(hxs_id) * 8 * (size_t)nh);
  dims = malloc(sizeof(hxs_id) * 3 * (size_t)nc);
  seen = calloc((size_t)nh, sizeof(hxs_id));
  comp = malloc(sizeof(hxs_id) * (size_t)nh);
  verts = calloc((size_t)nc, sizeof(hxs_id*));
  assert_status(hxs_mesh_copy_hexes(mesh, hexes, 8 * nh, &n), HXS_OK);
  assert_status(hxs_structure_copy_component_dims(s, dims, 3 * nc, &n), HXS_OK);
  assert_status(hxs_structure_copy_hex_components(s, comp, nh, &n), HXS_OK);
  for (c = 0; c < nc; ++c) {
    const hxs_id* d = dims + 3 * c;
    hxs_id nlat = 0, nvert = 0, *lat;
    if (d[0] == 0) {
      assert_status(hxs_structure_copy_lattice_hexes(s, c, NULL, 0, &nlat), HXS_ERROR_INVALID_ARGUMENT);
      continue;
    }
    assert_status(hxs_structure_copy_lattice_hexes(s, c, NULL, 0, &nlat), HXS_OK);
    assert_int_equal(nlat, d[0] * d[1] * d[2]);
    lat = malloc(sizeof(hxs_id) * (size_t)nlat);
    assert_status(hxs_structure_copy_lattice_hexes(s, c, lat, nlat, &nlat), HXS_OK);
    assert_status(hxs_structure_copy_lattice_vertices(s, mesh, c, NULL, 0, &nvert), HXS_OK);
    assert_int_equal(nvert, (d[0] + 1) * (d[1] + 1) * (d[2] + 1));
    verts[c] = malloc(sizeof(hxs_id) * (size_t)nvert);
    assert_status(hxs_structure_copy_lattice_vertices(s, mesh, c, verts[c], nvert, &nvert), HXS_OK);
    for (k = 0; k < d[2]; ++k)
      for (j = 0; j < d[1]; ++j)
        for (i = 0; i < d[0]; ++i) {
          const hxs_id h = lat[i + d[0] * (j + d[1] * k)];
          hxs_id cell[8];
          assert_true(h >= 0 && h < nh);
          assert_int_equal(comp[h], c);
          ++seen[h];
          cell[0] = lattice_vertex(verts[c], d, i, j, k);
          cell[1] = lattice_vertex(verts[c], d, i + 1, j, k);
          cell[2] = lattice_vertex(verts[c], d, i + 1, j + 1, k);
          cell[3] = lattice_vertex(verts[c], d, i, j + 1, k);
          cell[4] = lattice_vertex(verts[c], d, i, j, k + 1);
          cell[5] = lattice_vertex(verts[c], d, i + 1, j, k + 1);
          cell[6] = lattice_vertex(verts[c], d, i + 1, j + 1, k + 1);
          cell[7] = lattice_vertex(verts[c], d, i, j + 1, k + 1);
          assert_true(same_set(cell, hexes + 8 * h));
        }
    free(lat);
  }
  for (i = 0; i < nh; ++i) assert_int_equal(seen[i], dims[3 * comp[i]] == 0 ? 0 : 1);
  assert_status(hxs_structure_num_block_interfaces(s, mesh, &nf), HXS_OK);
  faces = malloc(sizeof(hxs_id) * HXS_BLOCK_INTERFACE_VALUES * (size_t)(nf + 1));
  assert_status(hxs_structure_copy_block_interfaces(s, mesh, faces, HXS_BLOCK_INTERFACE_VALUES * nf, &n), HXS_OK);
  assert_int_equal(n, HXS_BLOCK_INTERFACE_VALUES * nf);
  for (f = 0; f < nf; ++f) {
    const hxs_id* r = faces + HXS_BLOCK_INTERFACE_VALUES * f;
    const hxs_id a = r[1], b = r[2];
    const hxs_id *ba = r + 5, *ea = r + 8, *bb = r + 11, *t = r + 17;
    hxs_id x[3];
    for (x[2] = ba[2]; x[2] <= ea[2]; ++x[2])
      for (x[1] = ba[1]; x[1] <= ea[1]; ++x[1])
        for (x[0] = ba[0]; x[0] <= ea[0]; ++x[0]) {
          hxs_id y[3] = {bb[0], bb[1], bb[2]};
          int dd;
          for (dd = 0; dd < 3; ++dd) y[llabs(t[dd]) - 1] += (t[dd] > 0 ? 1 : -1) * (x[dd] - ba[dd]);
          assert_int_equal(lattice_vertex(verts[b], dims + 3 * b, y[0], y[1], y[2]),
                           lattice_vertex(verts[a], dims + 3 * a, x[0], x[1], x[2]));
        }
  }
  /* A structure with another mesh is refused. */
  {
    hxs_mesh_t* other = NULL;
    assert_status(hxs_mesh_read(HXS_TEST_DATA_DIR "/examples/grid_2x2x2.vtk", NULL, &other), HXS_OK);
    assert_status(hxs_structure_num_block_interfaces(s, other, &nf), HXS_ERROR_INVALID_ARGUMENT);
    assert_status(hxs_structure_copy_lattice_hexes(s, nc, NULL, 0, &n), HXS_ERROR_OUT_OF_RANGE);
    hxs_mesh_destroy(other);
  }
  for (c = 0; c < nc; ++c) free(verts[c]);
  free(verts), free(faces), free(hexes), free(dims), free(seen), free(comp);
  hxs_structure_destroy(s);
  hxs_mesh_destroy(mesh);
}

static void test_shared_meshes(void** state) {
  (void)state;
  check_mesh(HXS_SHARED_DATA_DIR "/hex/cinolib/ellipsoid.mesh");
  check_mesh(HXS_SHARED_DATA_DIR "/hex/pz_hexalab_copies/sphere_small_inner.vtk");
  check_mesh(HXS_SHARED_DATA_DIR "/hex/mfem/unstructured_hex.v22.msh");
  check_mesh(HXS_SHARED_DATA_DIR "/hex/huang2014_l1polycube/rod.vtk");
  check_mesh(HXS_SHARED_DATA_DIR "/hex/pz_hexalab_copies/knob.mesh");
  check_mesh(HXS_SHARED_DATA_DIR "/hex/gao2019_octree/screw2_2699.mesh");
}

int main(void) {
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_shared_meshes)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
