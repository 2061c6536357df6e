! SPDX-License-Identifier: BSD-3-Clause
! Read a hex mesh and print its counts and validity; then check the 1-based id round trip
! on a mesh built in Fortran. Usage: mesh_info FILE
program mesh_info
  use, intrinsic :: iso_c_binding
  use hexstruct
  implicit none
  type(hxs_mesh) :: mesh, cube
  type(hxs_validation_report) :: report
  type(hxs_quality_report) :: quality
  type(hxs_metric_info) :: minfo
  type(hxs_statistic_info) :: sinfo
  integer(c_int32_t) :: stat
  integer(hxs_id_kind) :: nv, nh, nb
  character(len=4096) :: path
  character(len=:), allocatable :: message
  real(c_double) :: xyz(3, 8)
  integer(hxs_id_kind) :: hexes(8, 1)
  integer(hxs_id_kind), allocatable :: back(:, :), quads(:, :)

  if (command_argument_count() /= 1) then
    write (*, '(a)') 'usage: mesh_info FILE'
    stop 2
  end if
  call get_command_argument(1, path)

  call hxs_mesh_read(trim(path), mesh, stat)
  if (stat /= HXS_OK) then
    write (*, '(a)') trim(path)//': '//hxs_last_error()//' ('//hxs_status_string(stat)//')'
    stop 3
  end if
  call hxs_mesh_num_vertices(mesh, nv, stat)
  call hxs_mesh_num_hexes(mesh, nh, stat)
  call hxs_mesh_num_boundary_quads(mesh, nb, stat)
  call hxs_validation_report_init(report)
  call hxs_mesh_validate(mesh, report, stat)
  if (stat /= HXS_OK) then
    write (*, '(a)') hxs_last_error()
    stop 1
  end if
  write (*, '(a,i0)') 'vertices ', nv
  write (*, '(a,i0)') 'hexes ', nh
  write (*, '(a,i0)') 'boundary_quads ', nb
  write (*, '(a,i0)') 'genus ', report%genus
  write (*, '(a,a)') 'valid ', merge('yes', 'no ', report%valid == 1)
  call hxs_quality_report_init(quality)
  call hxs_quality_evaluate(mesh, quality, stat)
  if (stat /= HXS_OK) stop 8
  write (*, '(a,f6.4,a,i0)') 'min_scaled_jacobian ', quality%min(HXS_METRIC_SCALED_JACOBIAN), &
    ' at hex ', quality%min_hex(HXS_METRIC_SCALED_JACOBIAN)
  ! Metric and statistic indices are 1-based too: the metric's worst statistic indexes the
  ! report's statistics and describes the same metric.
  call hxs_metric_info_init(minfo)
  call hxs_metric_get_info(HXS_METRIC_SCALED_JACOBIAN, minfo, stat)
  if (stat /= HXS_OK) stop 10
  call hxs_statistic_info_init(sinfo)
  call hxs_statistic_get_info(minfo%worst_statistic, sinfo, stat)
  if (stat /= HXS_OK .or. sinfo%metric /= HXS_METRIC_SCALED_JACOBIAN) stop 11
  if (hxs_c_string(sinfo%key) /= 'min_scaled_jacobian') stop 12
  if (quality%statistics(minfo%worst_statistic) /= quality%min(HXS_METRIC_SCALED_JACOBIAN)) stop 13
  call hxs_mesh_destroy(mesh)

  ! 1-based round trip: the unit cube with ids 1..8.
  xyz = reshape([0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 1d0, 1d0, 0d0, 0d0, 1d0, 0d0, &
                 0d0, 0d0, 1d0, 1d0, 0d0, 1d0, 1d0, 1d0, 1d0, 0d0, 1d0, 1d0], [3, 8])
  hexes(:, 1) = [1, 2, 3, 4, 5, 6, 7, 8]
  call hxs_mesh_create(xyz, hexes, cube, stat)
  if (stat /= HXS_OK) stop 4
  ! Results are allocated by the wrappers, (width, n) as in C, ids 1-based.
  call hxs_mesh_copy_hexes(cube, back, stat)
  if (stat /= HXS_OK .or. size(back, 1) /= 8 .or. size(back, 2) /= 1 .or. any(back /= hexes)) stop 5
  call hxs_mesh_copy_boundary_quads(cube, quads, stat)
  if (stat /= HXS_OK .or. size(quads, 2) /= 6 .or. minval(quads) /= 1 .or. maxval(quads) /= 8) stop 6
  ! An out-of-range id (9 of 8) must fail with a message, not stop the program.
  hexes(8, 1) = 9
  call hxs_mesh_destroy(cube)
  call hxs_mesh_create(xyz, hexes, cube, stat)
  if (stat /= HXS_ERROR_OUT_OF_RANGE) stop 7
  if (len(hxs_last_error()) == 0) stop 7
  ! A wrong-shape array is refused with a message about its shape.
  call hxs_mesh_create(xyz(1:2, :), hexes, cube, stat)
  message = hxs_last_error()
  if (stat /= HXS_ERROR_INVALID_ARGUMENT .or. index(message, 'shape (2, 8)') == 0) stop 9
  write (*, '(a)') 'fortran id round trip ok'
end program mesh_info
