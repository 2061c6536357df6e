/* SPDX-License-Identifier: BSD-3-Clause */
/* Read a hex mesh and print its counts and validity: the smallest complete hexstruct C
 * program. Build: cc mesh_info.c $(pkg-config --cflags --libs hexstruct)
 * Usage: mesh_info FILE */
#include <stdio.h>

#include "hexstruct/hexstruct.h"

int main(int argc, char** argv) {
  hxs_mesh_t* mesh = NULL;
  hxs_id vertices = 0, hexes = 0, boundary = 0;
  hxs_validation_report report;
  hxs_status status;
  if (argc != 2) {
    fprintf(stderr, "usage: %s FILE\n", argv[0]);
    return 2;
  }
  if (hxs_version() != HXS_VERSION) {
    fprintf(stderr, "header %s but library %s\n", HXS_VERSION_STRING, hxs_version_string());
    return 1;
  }
  status = hxs_mesh_read(argv[1], NULL, &mesh);
  if (status != HXS_OK) {
    fprintf(stderr, "%s: %s (%s)\n", argv[1], hxs_last_error(), hxs_status_string(status));
    return 3;
  }
  hxs_validation_report_init(&report);
  if (hxs_mesh_num_vertices(mesh, &vertices) != HXS_OK || hxs_mesh_num_hexes(mesh, &hexes) != HXS_OK ||
      hxs_mesh_num_boundary_quads(mesh, &boundary) != HXS_OK || hxs_mesh_validate(mesh, &report) != HXS_OK) {
    fprintf(stderr, "%s: %s\n", argv[1], hxs_last_error());
    hxs_mesh_destroy(mesh);
    return 1;
  }
  printf("vertices %lld\nhexes %lld\nboundary_quads %lld\ngenus %lld\nvalid %s\n", (long long)vertices,
         (long long)hexes, (long long)boundary, (long long)report.genus, report.valid ? "yes" : "no");
  hxs_mesh_destroy(mesh);
  return 0;
}
