! SPDX-License-Identifier: BSD-3-Clause
! An installed-tree Fortran consumer: a one-hex mesh with 1-based ids, copied back.
program consumer_fortran
  use, intrinsic :: iso_c_binding
  use hexstruct
  implicit none
  type(hxs_mesh) :: mesh
  integer(c_int32_t) :: stat
  integer(hxs_id_kind) :: hexes(8, 1), edges
  integer(hxs_id_kind), allocatable :: back(:, :)
  real(c_double) :: xyz(3, 8)
  xyz = reshape([0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 1d0, 1d0, 0d0, 0d0, 1d0, 0d0, &
                 0d0, 0d0, 1d0, 1d0, 0d0, 1d0, 1d0, 1d0, 1d0, 0d0, 1d0, 1d0], [3, 8])
  hexes(:, 1) = [1, 2, 3, 4, 5, 6, 7, 8]
  call hxs_mesh_create(xyz, hexes, mesh, stat)
  if (stat /= HXS_OK) stop 1
  call hxs_mesh_num_edges(mesh, edges, stat)
  if (stat /= HXS_OK .or. edges /= 12) stop 2
  call hxs_mesh_copy_hexes(mesh, back, stat)
  if (stat /= HXS_OK .or. any(back /= hexes)) stop 3
  call hxs_mesh_destroy(mesh)
  print '(a, 1x, a)', 'fortran consumer ok', hxs_version_string()
end program consumer_fortran
