/* SPDX-License-Identifier: BSD-3-Clause */
#include <stdio.h>

#include "hexstruct/hexstruct.h"

int main(void) {
  static const double xyz[24] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
  static const hxs_id hex[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  hxs_mesh_t* mesh = NULL;
  hxs_id edges = 0;
  if (hxs_version() != HXS_VERSION) return 1;
  if (hxs_mesh_create(xyz, 8, hex, 1, &mesh) != HXS_OK) return 2;
  if (hxs_mesh_num_edges(mesh, &edges) != HXS_OK || edges != 12) return 3;
  hxs_mesh_destroy(mesh);
  printf("consumer ok %s\n", hxs_version_string());
  return 0;
}
