! SPDX-License-Identifier: BSD-3-Clause
! Linear elasticity on hexstruct meshes from Fortran, with `use hexstruct` only: read a mesh,
! print its quality, take each hex's base-complex component as its material id; then a
! cantilever beam (built here from default-integer, 1-based arrays) with this program's own
! trilinear-hex assembly (2x2x2 Gauss), CSR storage and Jacobi-preconditioned CG, clamped on
! the boundary faces at x = 0 and loaded by a shear force on the faces at x = L. The tip
! deflection is compared with Timoshenko beam theory, P L^3 / (3 E I) + P L / (kappa G A).
! Usage: elasticity [MESH]
program elasticity
  use, intrinsic :: iso_c_binding
  use hexstruct
  implicit none
  integer, parameter :: dp = c_double
  type(hxs_mesh) :: mesh
  type(hxs_structure) :: structure
  type(hxs_quality_report) :: quality
  integer(c_int32_t) :: stat
  integer(hxs_id_kind) :: nh, nc
  integer(hxs_id_kind), allocatable :: component(:)
  character(len=4096) :: path

  if (command_argument_count() >= 1) then
    call get_command_argument(1, path)
    call hxs_mesh_read(trim(path), mesh, stat)
    call check(stat, 'reading '//trim(path))
    call hxs_quality_report_init(quality)
    call hxs_quality_evaluate(mesh, quality, stat)
    call check(stat, 'quality')
    write (*, '(a,f7.4,a,f7.4)') 'min_scaled_jacobian ', quality%min(HXS_METRIC_SCALED_JACOBIAN), &
        ' mean ', quality%mean(HXS_METRIC_SCALED_JACOBIAN)
    call hxs_structure_extract(mesh, structure, stat)
    call check(stat, 'structure')
    call hxs_structure_num_components(structure, nc, stat)
    call hxs_mesh_num_hexes(mesh, nh, stat)
    call hxs_structure_copy_hex_components(structure, component, stat)
    call check(stat, 'components')
    ! Component ids are 1-based here: material ids 1..nc, one per block.
    write (*, '(a,i0,a,i0,a,i0,a,i0)') 'materials ', nc, ' hexes ', nh, ' first_material ', minval(component), &
        ' last_material ', maxval(component)
    call hxs_structure_destroy(structure)
    call hxs_mesh_destroy(mesh)
  end if
  call cantilever()

contains

  subroutine check(s, what)
    integer(c_int32_t), intent(in) :: s
    character(len=*), intent(in) :: what
    if (s /= HXS_OK) then
      write (*, '(a)') what//': '//hxs_status_string(s)//': '//hxs_last_error()
      stop 1
    end if
  end subroutine check

  subroutine cantilever()
    integer, parameter :: nx = 40, ny = 4, nz = 4
    real(dp), parameter :: length = 10, height = 1, width = 1, young = 1000, force = 1
    real(dp), allocatable, target :: xyz(:, :)
    real(dp), allocatable :: u(:), b(:), val(:), diag(:)
    integer, allocatable, target :: hexes(:, :)
    integer, allocatable :: start(:), col(:), mark(:)
    type(hxs_mesh_arrays) :: arrays
    integer(hxs_id_kind), allocatable :: faces(:, :), comp(:)
    integer(c_int64_t), allocatable :: hex64(:, :)
    logical, allocatable :: fixed(:)
    integer :: i, j, k, h, nv, nhex, a, c, d, e, q, f, node, ndof, nnz, it, nfaces
    integer :: corner(3, 8)
    real(dp) :: ke(24, 24), tip, theory, area, inertia, shear
    integer(hxs_id_kind) :: ncomp
    type(hxs_mesh) :: beam
    type(hxs_structure) :: st
    type(hxs_quality_report) :: rep

    corner = reshape([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1], [3, 8])
    nv = (nx + 1) * (ny + 1) * (nz + 1)
    nhex = nx * ny * nz
    allocate (xyz(3, nv), hexes(8, nhex))
    do k = 0, nz
      do j = 0, ny
        do i = 0, nx
          xyz(:, 1 + i + (nx + 1) * (j + (ny + 1) * k)) = [length * i / nx, width * j / ny, height * k / nz]
        end do
      end do
    end do
    h = 0
    do k = 0, nz - 1
      do j = 0, ny - 1
        do i = 0, nx - 1
          h = h + 1
          do c = 1, 8
            hexes(c, h) = 1 + (i + corner(1, c)) + (nx + 1) * ((j + corner(2, c)) + (ny + 1) * (k + corner(3, c)))
          end do
        end do
      end do
    end do
    ! The solver's own default-integer, 1-based connectivity goes straight in (one copy, in C).
    call hxs_mesh_arrays_init(arrays)
    arrays%num_vertices = nv
    arrays%num_hexes = nhex
    arrays%xyz = c_loc(xyz)
    if (storage_size(hexes(1, 1)) == 64) then
      arrays%hexes64 = c_loc(hexes)
    else
      arrays%hexes32 = c_loc(hexes)
    end if
    arrays%id_base = 1
    call hxs_mesh_create_from(arrays, beam, stat)
    call check(stat, 'creating the beam')
    call hxs_quality_report_init(rep)
    call hxs_quality_evaluate(beam, rep, stat)
    call check(stat, 'beam quality')
    if (rep%min(HXS_METRIC_SCALED_JACOBIAN) <= 0) stop 'inverted beam'
    call hxs_structure_extract(beam, st, stat)
    call check(stat, 'beam structure')
    call hxs_structure_num_components(st, ncomp, stat)
    call hxs_structure_copy_hex_components(st, comp, stat)
    call hxs_structure_destroy(st)
    write (*, '(a,i0,a,i0,a,i0)') 'beam hexes ', nhex, ' vertices ', nv, ' materials ', ncomp

    ! Clamp every vertex of the boundary faces lying on x = 0.
    call hxs_mesh_copy_boundary_faces(beam, faces, stat)  ! (2, n): hex 1-based, face 0..5
    call check(stat, 'boundary faces')
    nfaces = size(faces, 2)
    call hxs_mesh_copy_hexes(beam, hex64, stat)
    allocate (fixed(3 * nv))
    fixed = .false.
    do f = 1, nfaces
      call face_nodes(hex64(:, faces(1, f)), int(faces(2, f)), d, e, q, node)
      if (all(abs(xyz(1, [d, e, q, node])) < 1e-12_dp)) fixed(3 * [d, e, q, node] - 2) = .true.
    end do
    do i = 1, nv
      if (fixed(3 * i - 2)) fixed(3 * i - 1:3 * i) = .true.
    end do

    ! CSR pattern at dof level: 3x3 blocks between vertices sharing a hex.
    ndof = 3 * nv
    allocate (start(ndof + 1), mark(nv))
    call vertex_pattern(nv, nhex, hexes, start, col, nnz)
    allocate (val(nnz), b(ndof), u(ndof), diag(ndof))
    val = 0
    b = 0
    do h = 1, nhex
      call element_stiffness(xyz(:, hexes(:, h)), young / comp(h), ke)  ! material = component id
      do a = 1, 8
        do c = 1, 8
          do d = 1, 3
            do e = 1, 3
              call add(start, col, val, 3 * hexes(a, h) - 3 + d, 3 * hexes(c, h) - 3 + e, ke(3 * a - 3 + d, 3 * c - 3 + e))
            end do
          end do
        end do
      end do
    end do
    ! Shear load -P in z on the tip face, consistent nodal forces of a uniform traction.
    area = height * width / (ny * nz)
    do f = 1, nfaces
      call face_nodes(hex64(:, faces(1, f)), int(faces(2, f)), d, e, q, node)
      if (all(abs(xyz(1, [d, e, q, node]) - length) < 1e-12_dp)) &
          b(3 * [d, e, q, node]) = b(3 * [d, e, q, node]) - force / (height * width) * area / 4
    end do
    ! Dirichlet: clamped dofs get identity rows and columns (u = 0 there).
    do i = 1, ndof
      do k = start(i), start(i + 1) - 1
        if (fixed(i) .or. fixed(col(k))) val(k) = merge(1.0_dp, 0.0_dp, i == col(k) .and. fixed(i))
      end do
      if (fixed(i)) b(i) = 0
    end do
    do i = 1, ndof
      do k = start(i), start(i + 1) - 1
        if (col(k) == i) diag(i) = val(k)
      end do
    end do
    u = 0
    call pcg(ndof, start, col, val, diag, b, u, it)
    tip = 0
    c = 0
    do i = 1, nv
      if (abs(xyz(1, i) - length) < 1e-12_dp) then
        tip = tip + u(3 * i)
        c = c + 1
      end if
    end do
    tip = -tip / c
    inertia = width * height**3 / 12
    shear = force * length / (5.0_dp / 6.0_dp * young / 2 * width * height)  ! nu = 0: G = E/2
    theory = force * length**3 / (3 * young * inertia) + shear
    write (*, '(a,i0)') 'pcg_iterations ', it
    write (*, '(a,es12.5,a,es12.5,a,f6.3)') 'tip_deflection ', tip, ' beam_theory ', theory, ' ratio ', tip / theory
    if (abs(tip / theory - 1) < 0.1_dp) then
      write (*, '(a)') 'tip deflection within 10% of beam theory'
    else
      write (*, '(a)') 'tip deflection differs from beam theory'
      stop 1
    end if
    call hxs_mesh_destroy(beam)
  end subroutine cantilever

  ! Adds v to entry (r, s) of a CSR matrix with sorted columns.
  subroutine add(start, col, val, r, s, v)
    integer, intent(in) :: start(:), col(:), r, s
    real(dp), intent(inout) :: val(:)
    real(dp), intent(in) :: v
    integer :: lo, hi, mid
    lo = start(r)
    hi = start(r + 1) - 1
    do while (lo <= hi)
      mid = (lo + hi) / 2
      if (col(mid) == s) then
        val(mid) = val(mid) + v
        return
      else if (col(mid) < s) then
        lo = mid + 1
      else
        hi = mid - 1
      end if
    end do
    stop 'pattern miss'
  end subroutine add

  ! The 4 vertices of local face f (0..5, hexstruct.h order) of a hex with 1-based ids.
  subroutine face_nodes(hex, f, n1, n2, n3, n4)
    integer(c_int64_t), intent(in) :: hex(8)
    integer, intent(in) :: f
    integer, intent(out) :: n1, n2, n3, n4
    integer, parameter :: fc(4, 0:5) = reshape([0, 4, 7, 3, 1, 2, 6, 5, 0, 1, 5, 4, 3, 7, 6, 2, 0, 3, 2, 1, 4, 5, 6, 7], [4, 6])
    n1 = int(hex(fc(1, f) + 1))
    n2 = int(hex(fc(2, f) + 1))
    n3 = int(hex(fc(3, f) + 1))
    n4 = int(hex(fc(4, f) + 1))
  end subroutine face_nodes

  ! Sorted dof-level CSR pattern (1-based) from vertex adjacency through hexes.
  subroutine vertex_pattern(nv, nhex, hexes, start, col, nnz)
    integer, intent(in) :: nv, nhex, hexes(8, nhex)
    integer, intent(out) :: start(3 * nv + 1), nnz
    integer, allocatable, intent(out) :: col(:)
    integer, allocatable :: nbr(:, :), count(:)
    integer :: h, a, c, v, w, k, r, d, pos
    logical :: found
    allocate (nbr(64, nv), count(nv))
    count = 0
    do h = 1, nhex
      do a = 1, 8
        v = hexes(a, h)
        do c = 1, 8
          w = hexes(c, h)
          found = .false.
          do k = 1, count(v)
            if (nbr(k, v) == w) found = .true.
          end do
          if (.not. found) then
            count(v) = count(v) + 1
            nbr(count(v), v) = w
          end if
        end do
      end do
    end do
    do v = 1, nv  ! insertion sort of each neighbour list
      do k = 2, count(v)
        w = nbr(k, v)
        r = k - 1
        do while (r >= 1)
          if (nbr(r, v) <= w) exit
          nbr(r + 1, v) = nbr(r, v)
          r = r - 1
        end do
        nbr(r + 1, v) = w
      end do
    end do
    nnz = 9 * sum(count)
    allocate (col(nnz))
    pos = 1
    do v = 1, nv
      do d = 1, 3
        start(3 * v - 3 + d) = pos
        do k = 1, count(v)
          col(pos:pos + 2) = 3 * nbr(k, v) - [2, 1, 0]
          pos = pos + 3
        end do
      end do
    end do
    start(3 * nv + 1) = pos
  end subroutine vertex_pattern

  ! 24x24 stiffness of a trilinear hex (isotropic, nu = 0), 2x2x2 Gauss.
  subroutine element_stiffness(x, young, ke)
    real(dp), intent(in) :: x(3, 8), young
    real(dp), intent(out) :: ke(24, 24)
    integer, parameter :: uvw(3, 8) = reshape([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1], [3, 8])
    real(dp) :: g(2), dn(3, 8), jac(3, 3), inv(3, 3), det, grad(3, 8), bm(6, 24), dmat(6, 6), p(3)
    integer :: qi, qj, qk, a, k
    g = [0.5_dp - 0.5_dp / sqrt(3.0_dp), 0.5_dp + 0.5_dp / sqrt(3.0_dp)]
    dmat = 0
    do k = 1, 3
      dmat(k, k) = young
      dmat(k + 3, k + 3) = young / 2  ! G = E / 2 for nu = 0
    end do
    ke = 0
    do qk = 1, 2
      do qj = 1, 2
        do qi = 1, 2
          p = [g(qi), g(qj), g(qk)]
          do a = 1, 8
            do k = 1, 3
              dn(k, a) = merge(1.0_dp, -1.0_dp, uvw(k, a) == 1) * f1(uvw(mod(k, 3) + 1, a), p(mod(k, 3) + 1)) * &
                         f1(uvw(mod(k + 1, 3) + 1, a), p(mod(k + 1, 3) + 1))
            end do
          end do
          jac = matmul(x, transpose(dn))  ! jac(i, k) = dx_i / du_k
          det = jac(1, 1) * (jac(2, 2) * jac(3, 3) - jac(2, 3) * jac(3, 2)) - &
                jac(1, 2) * (jac(2, 1) * jac(3, 3) - jac(2, 3) * jac(3, 1)) + &
                jac(1, 3) * (jac(2, 1) * jac(3, 2) - jac(2, 2) * jac(3, 1))
          inv(1, 1) = jac(2, 2) * jac(3, 3) - jac(2, 3) * jac(3, 2)
          inv(1, 2) = jac(1, 3) * jac(3, 2) - jac(1, 2) * jac(3, 3)
          inv(1, 3) = jac(1, 2) * jac(2, 3) - jac(1, 3) * jac(2, 2)
          inv(2, 1) = jac(2, 3) * jac(3, 1) - jac(2, 1) * jac(3, 3)
          inv(2, 2) = jac(1, 1) * jac(3, 3) - jac(1, 3) * jac(3, 1)
          inv(2, 3) = jac(1, 3) * jac(2, 1) - jac(1, 1) * jac(2, 3)
          inv(3, 1) = jac(2, 1) * jac(3, 2) - jac(2, 2) * jac(3, 1)
          inv(3, 2) = jac(1, 2) * jac(3, 1) - jac(1, 1) * jac(3, 2)
          inv(3, 3) = jac(1, 1) * jac(2, 2) - jac(1, 2) * jac(2, 1)
          inv = inv / det  ! inv(k, i) = du_k / dx_i
          grad = matmul(transpose(inv), dn)  ! grad(i, a) = dN_a / dx_i
          bm = 0
          do a = 1, 8
            bm(1, 3 * a - 2) = grad(1, a)
            bm(2, 3 * a - 1) = grad(2, a)
            bm(3, 3 * a) = grad(3, a)
            bm(4, 3 * a - 2) = grad(2, a)
            bm(4, 3 * a - 1) = grad(1, a)
            bm(5, 3 * a - 1) = grad(3, a)
            bm(5, 3 * a) = grad(2, a)
            bm(6, 3 * a - 2) = grad(3, a)
            bm(6, 3 * a) = grad(1, a)
          end do
          ke = ke + 0.125_dp * det * matmul(transpose(bm), matmul(dmat, bm))
        end do
      end do
    end do
  end subroutine element_stiffness

  pure real(dp) function f1(bit, t)
    integer, intent(in) :: bit
    real(dp), intent(in) :: t
    f1 = merge(t, 1 - t, bit == 1)
  end function f1

  subroutine pcg(n, start, col, val, diag, b, x, it)
    integer, intent(in) :: n, start(n + 1), col(:)
    real(dp), intent(in) :: val(:), diag(n), b(n)
    real(dp), intent(inout) :: x(n)
    integer, intent(out) :: it
    real(dp), allocatable :: r(:), z(:), p(:), q(:)
    real(dp) :: rz, rz_new, alpha, bnorm
    allocate (r(n), z(n), p(n), q(n))
    call spmv(n, start, col, val, x, q)
    r = b - q
    z = r / diag
    p = z
    rz = dot_product(r, z)
    bnorm = max(norm2(b), tiny(1.0_dp))
    do it = 1, 20000
      call spmv(n, start, col, val, p, q)
      alpha = rz / dot_product(p, q)
      x = x + alpha * p
      r = r - alpha * q
      if (norm2(r) < 1e-10_dp * bnorm) return
      z = r / diag
      rz_new = dot_product(r, z)
      p = z + (rz_new / rz) * p
      rz = rz_new
    end do
  end subroutine pcg

  subroutine spmv(n, start, col, val, v, out)
    integer, intent(in) :: n, start(n + 1), col(:)
    real(dp), intent(in) :: val(:), v(n)
    real(dp), intent(out) :: out(n)
    integer :: i
    do i = 1, n
      out(i) = dot_product(val(start(i):start(i + 1) - 1), v(col(start(i):start(i + 1) - 1)))
    end do
  end subroutine spmv

end program elasticity
