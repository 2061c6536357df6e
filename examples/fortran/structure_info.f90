! SPDX-License-Identifier: BSD-3-Clause
! Read a hex mesh, extract its structure (singularity graph, base-complex, sheets, chords),
! print its counts and check that the ids the Fortran binding hands out are consistent and
! 1-based; then check a round trip on a one-hex mesh built in Fortran.
! Usage: structure_info FILE [SINGULAR.vtk]   (the optional file gets the singular edges)

!> A progress callback for hxs_structure_extract (bind(C), so it lives in a module).
module structure_info_progress
  use, intrinsic :: iso_c_binding
  implicit none
  private
  public :: progress_state, count_and_cancel

  !> What user_data points to: calls counted so far; cancel at that call (0 = never).
  type, bind(C) :: progress_state
    integer(c_int32_t) :: calls = 0
    integer(c_int32_t) :: cancel_at = 0
  end type progress_state
contains
  function count_and_cancel(fraction, stage, user_data) bind(C) result(r)
    real(c_double), value :: fraction
    type(c_ptr), value :: stage, user_data
    integer(c_int32_t) :: r
    type(progress_state), pointer :: state
    call c_f_pointer(user_data, state)
    r = 0
    if (fraction < 0 .or. fraction > 1 .or. .not. c_associated(stage)) return  ! not counted: caught below
    state%calls = state%calls + 1
    if (state%calls == state%cancel_at) r = 1
  end function count_and_cancel
end module structure_info_progress

program structure_info
  use, intrinsic :: iso_c_binding
  use hexstruct
  use structure_info_progress
  implicit none
  type(hxs_mesh) :: mesh
  type(hxs_structure) :: s
  type(hxs_structure_options) :: options
  integer(c_int32_t) :: stat
  type(progress_state), target :: progress
  integer(hxs_id_kind) :: nh, nc, np, ne, nn, nse, nsn, nsheets, nchords, ndeg, n, required, c, e, v
  integer(c_int32_t) :: valence
  integer(hxs_id_kind), allocatable :: comp(:), ijk(:, :), dims(:, :), corners(:, :), patches(:, :)
  integer(hxs_id_kind), allocatable :: edges(:, :), eoff(:), ever(:), nodes(:), sing(:, :), soff(:), sver(:)
  integer(hxs_id_kind), allocatable :: edge_singular(:), patch_components(:, :), sing_nodes(:, :)
  integer(hxs_id_kind), allocatable :: snodes(:), edge_sheet(:), patch_chord(:), members(:), per_comp(:)
  character(len=4096) :: path, out
  character(len=:), allocatable :: problems

  if (command_argument_count() < 1 .or. command_argument_count() > 2) then
    write (*, '(a)') 'usage: structure_info FILE [SINGULAR.vtk]'
    stop 2
  end if
  call get_command_argument(1, path)
  call hxs_mesh_read(trim(path), mesh, stat)
  if (stat /= HXS_OK) then
    write (*, '(a)') trim(path)//': '//hxs_last_error()//' ('//hxs_status_string(stat)//')'
    stop 3
  end if

  ! Extraction with a progress callback; a callback that cancels leaves no structure.
  call hxs_structure_options_init(options)
  ! The bind(C) mirror has the C struct's size (its fields are checked by the callback below).
  if (c_sizeof(options) /= options%struct_size) call fail('hxs_structure_options layout', HXS_OK)
  options%progress = c_funloc(count_and_cancel)
  options%user_data = c_loc(progress)
  progress = progress_state(0, 1)
  call hxs_structure_extract(mesh, options, s, stat)
  if (stat /= HXS_ERROR_CANCELLED .or. c_associated(s%p)) call fail('cancelling progress', stat)
  progress = progress_state(0, 0)
  call hxs_structure_extract(mesh, options, s, stat)
  if (stat /= HXS_OK) call fail('extracting the structure of '//trim(path), stat)
  if (progress%calls < 1) call fail('no valid progress reported', stat)

  call hxs_mesh_num_hexes(mesh, nh, stat)
  call hxs_structure_num_components(s, nc, stat)
  call hxs_structure_num_patches(s, np, stat)
  call hxs_structure_num_edges(s, ne, stat)
  call hxs_structure_num_nodes(s, nn, stat)
  call hxs_structure_num_singular_edges(s, nse, stat)
  call hxs_structure_num_singular_nodes(s, nsn, stat)
  call hxs_structure_num_sheets(s, nsheets, stat)
  call hxs_structure_num_chords(s, nchords, stat)
  call hxs_structure_num_degenerate_components(s, ndeg, stat)
  if (stat /= HXS_OK) call fail('counting', stat)
  write (*, '(a,i0)') 'components ', nc
  write (*, '(a,i0)') 'patches ', np
  write (*, '(a,i0)') 'edges ', ne
  write (*, '(a,i0)') 'nodes ', nn
  write (*, '(a,i0)') 'singular_edges ', nse
  write (*, '(a,i0)') 'singular_nodes ', nsn
  n = 0
  do valence = 1, 12
    call hxs_structure_num_singular_edges_of_valence(s, valence, required, stat)
    if (stat /= HXS_OK) call fail('singular edges by valence', stat)
    if (required > 0) write (*, '(a,i0,a,i0)') 'singular_edges_of_valence ', valence, ' ', required
    n = n + required
  end do
  if (n /= nse) call fail('valences do not add up to the singular edges', stat)
  write (*, '(a,i0)') 'sheets ', nsheets
  write (*, '(a,i0)') 'chords ', nchords
  write (*, '(a,i0)') 'degenerate_components ', ndeg

  ! Per-hex component ids: 1-based, every component used, as many hexes as its block holds.
  ! The wrappers allocate their results: (width, n), as in C.
  call hxs_structure_copy_hex_components(s, comp, stat)
  if (stat /= HXS_OK .or. size(comp) /= nh) call fail('hex components', stat)
  allocate(per_comp(nc))
  if (minval(comp) < 1 .or. maxval(comp) > nc) call fail('a hex component id outside 1..num_components', stat)
  call hxs_structure_copy_hex_ijk(s, ijk, stat)
  call hxs_structure_copy_component_dims(s, dims, stat)
  call hxs_structure_copy_component_corners(s, corners, stat)
  if (stat /= HXS_OK .or. size(ijk, 2) /= nh .or. size(dims, 2) /= nc) call fail('blocks', stat)
  per_comp = 0
  do v = 1, nh
    c = comp(v)
    per_comp(c) = per_comp(c) + 1
    ! Block positions are 1-based too: 1 <= i <= ni.
    if (dims(1, c) > 0 .and. (any(ijk(:, v) < 1) .or. any(ijk(:, v) > dims(:, c)))) &
      call fail('a hex (i,j,k) outside its block', stat)
  end do
  do c = 1, nc
    if (dims(1, c) > 0 .and. per_comp(c) /= product(dims(:, c))) call fail('a block of the wrong size', stat)
  end do
  write (*, '(a)') 'hex component ids in 1..num_components'

  ! Base-complex nodes, edges and their vertex chains: a chain runs from its start node's
  ! vertex to its end node's vertex (1-based CSR offsets into 1-based vertex ids).
  call hxs_structure_copy_nodes(s, nodes, stat)
  call hxs_structure_copy_edge_nodes(s, edges, stat)
  call hxs_structure_copy_edge_singular_edges(s, edge_singular, stat)
  call hxs_structure_copy_edge_offsets(s, eoff, stat)
  if (stat /= HXS_OK .or. size(eoff) /= ne + 1) call fail('edges', stat)
  call hxs_structure_copy_edge_vertices(s, ever, stat)
  if (stat /= HXS_OK .or. eoff(1) /= 1 .or. eoff(ne + 1) - 1 /= size(ever)) call fail('edge chains', stat)
  do e = 1, ne
    if (any(edges(1:2, e) < 1) .or. any(edges(1:2, e) > nn) .or. edge_singular(e) < 0 .or. edge_singular(e) > nse) &
      call fail('an edge id out of range', stat)
    if (ever(eoff(e)) /= nodes(edges(1, e)) .or. ever(eoff(e + 1) - 1) /= nodes(edges(2, e))) &
      call fail('an edge chain not between its nodes', stat)
  end do
  do c = 1, nc
    if (dims(1, c) > 0 .and. .not. all([(any(nodes == corners(v, c)), v = 1, 8)])) &
      call fail('a component corner that is not a node', stat)
  end do

  ! Patches: 4 nodes in 1..num_nodes (0 if degenerate), components in 1..nc (0 outside).
  call hxs_structure_copy_patch_nodes(s, patches, stat)
  call hxs_structure_copy_patch_components(s, patch_components, stat)
  if (stat /= HXS_OK) call fail('patches', stat)
  if (minval(patches) < 0 .or. maxval(patches) > nn .or. minval(patch_components(1, :)) < 1 .or. &
      minval(patch_components(2, :)) < 0 .or. maxval(patch_components) > nc) call fail('a patch id out of range', stat)
  write (*, '(a,i0)') 'boundary_patches ', count(patch_components(2, :) == 0)

  ! Singular edges: an open one starts at its start node's vertex.
  call hxs_structure_copy_singular_edge_values(s, sing, stat)
  call hxs_structure_copy_singular_edge_nodes(s, sing_nodes, stat)
  call hxs_structure_copy_singular_edge_offsets(s, soff, stat)
  call hxs_structure_copy_singular_nodes(s, snodes, stat)
  if (stat /= HXS_OK .or. size(sing, 2) /= nse .or. size(snodes) /= nsn) call fail('singular edges', stat)
  call hxs_structure_copy_singular_edge_vertices(s, sver, stat)
  if (stat /= HXS_OK .or. soff(1) /= 1) call fail('singular edge chains', stat)
  do e = 1, nse
    if (sing(3, e) == 0 .and. (sver(soff(e)) /= snodes(sing_nodes(1, e)) .or. &
                              sver(soff(e + 1) - 1) /= snodes(sing_nodes(2, e)))) &
      call fail('a singular edge chain not between its nodes', stat)
    if (e <= 3) write (*, '(a,i0,a,i0,a,i0,a)') 'singular edge ', e, ': valence ', sing(1, e), ', ', &
      soff(e + 1) - soff(e), ' vertices'
  end do

  ! Sheets: the 1-based sheet of edge 1 lists edge 1 among its middle edges; chords likewise.
  call hxs_structure_copy_edge_sheets(s, edge_sheet, stat)
  call hxs_structure_copy_patch_chords(s, patch_chord, stat)
  if (stat /= HXS_OK) call fail('edge sheets', stat)
  if (minval(edge_sheet) < 1 .or. maxval(edge_sheet) > nsheets .or. minval(patch_chord) < 1 .or. &
      maxval(patch_chord) > nchords) call fail('a sheet or chord id out of range', stat)
  call hxs_structure_copy_sheet_members(s, edge_sheet(1), HXS_MEMBER_MIDDLE_EDGES, members, stat)
  if (stat /= HXS_OK .or. .not. any(members == 1)) call fail('edge 1 is not in its sheet', stat)
  call hxs_structure_copy_chord_members(s, patch_chord(np), HXS_MEMBER_MIDDLE_PATCHES, members, stat)
  if (stat /= HXS_OK .or. .not. any(members == np)) call fail('the last patch is not in its chord', stat)
  ! Sheet 0 does not exist on the 1-based side.
  call hxs_structure_copy_sheet_members(s, 0_hxs_id_kind, HXS_MEMBER_COMPONENTS, members, stat)
  if (stat /= HXS_ERROR_OUT_OF_RANGE) call fail('sheet 0 accepted', stat)
  if (len(hxs_last_error()) == 0) call fail('no message for sheet 0', stat)

  call hxs_structure_copy_problems(s, problems, stat)
  if (stat /= HXS_OK .or. (ndeg == 0 .neqv. len(problems) == 0)) call fail('problems', stat)
  if (command_argument_count() == 2) then
    call get_command_argument(2, out)
    call hxs_structure_write_singular_edges(s, mesh, trim(out), stat)
    if (stat /= HXS_OK) call fail('writing '//trim(out), stat)
  end if
  call one_hex_round_trip()
  call hxs_structure_destroy(s)
  call hxs_mesh_destroy(mesh)
  ! Main-program allocatables live until exit; freeing them keeps valgrind's leak report clean.
  deallocate(comp, ijk, dims, corners, per_comp, nodes, edges, eoff, ever, patches, sing, soff, snodes, sver)
  deallocate(edge_sheet, patch_chord, members, problems, edge_singular, patch_components, sing_nodes)
  write (*, '(a)') 'fortran structure round trip ok'

contains

  subroutine fail(what, code)
    character(len=*), intent(in) :: what
    integer(c_int32_t), intent(in) :: code
    if (code == HXS_OK) then
      write (*, '(a)') 'FAILED: '//what
    else
      write (*, '(a)') 'FAILED: '//what//': '//hxs_status_string(code)//': '//hxs_last_error()
    end if
    error stop 1
  end subroutine fail

  !> One hex with 1-based vertex ids: one component whose corners are vertices 1..8, at
  !> block position (1,1,1) of a 1x1x1 block; 12 singular edges of 2 vertices each.
  subroutine one_hex_round_trip()
    type(hxs_mesh) :: cube
    type(hxs_structure) :: t
    real(c_double) :: xyz(3, 8)
    integer(hxs_id_kind) :: hexes(8, 1)
    integer(hxs_id_kind), allocatable :: one(:), pos(:, :), block(:, :), corner(:, :), offs(:), chain(:)
    integer(hxs_id_kind) :: k
    xyz = reshape([0d0, 0d0, 0d0, 1d0, 0d0, 0d0, 1d0, 1d0, 0d0, 0d0, 1d0, 0d0, &
                   0d0, 0d0, 1d0, 1d0, 0d0, 1d0, 1d0, 1d0, 1d0, 0d0, 1d0, 1d0], [3, 8])
    hexes(:, 1) = [1, 2, 3, 4, 5, 6, 7, 8]
    call hxs_mesh_create(xyz, hexes, cube, stat)
    if (stat /= HXS_OK) call fail('creating the cube', stat)
    call hxs_structure_extract(cube, t, stat)
    if (stat /= HXS_OK) call fail('cube structure', stat)
    call hxs_structure_copy_hex_components(t, one, stat)
    if (stat /= HXS_OK .or. size(one) /= 1 .or. one(1) /= 1) call fail('cube component id', stat)
    call hxs_structure_copy_hex_ijk(t, pos, stat)
    call hxs_structure_copy_component_dims(t, block, stat)
    if (stat /= HXS_OK .or. any(pos /= 1) .or. any(block /= 1)) call fail('cube block', stat)
    call hxs_structure_copy_component_corners(t, corner, stat)
    if (stat /= HXS_OK) call fail('cube corners', stat)
    do k = 1, 8
      if (count(corner(:, 1) == k) /= 1) call fail('cube corners are not vertices 1..8', stat)
    end do
    call hxs_structure_copy_singular_edge_offsets(t, offs, stat)
    call hxs_structure_copy_singular_edge_vertices(t, chain, stat)
    if (stat /= HXS_OK .or. size(offs) /= 13 .or. size(chain) /= 24) call fail('cube singular edge chain sizes', stat)
    if (any(offs /= [(2 * k + 1, k = 0, 12)]) .or. minval(chain) /= 1 .or. maxval(chain) /= 8) &
      call fail('cube singular edge chains', stat)
    ! Writing with another mesh than the structure's (the file's) fails with a message.
    if (nh > 1) then
      call hxs_structure_write_wireframe(t, mesh, 'never_written.vtk', stat)
      if (stat /= HXS_ERROR_INVALID_ARGUMENT) call fail('another mesh accepted', stat)
      if (len(hxs_last_error()) == 0) call fail('no message for another mesh', stat)
    end if
    call hxs_structure_destroy(t)
    call hxs_structure_destroy(t)
    call hxs_mesh_destroy(cube)
  end subroutine one_hex_round_trip

end program structure_info
