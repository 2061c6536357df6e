! SPDX-License-Identifier: BSD-3-Clause
!> Fortran 2008 binding of the hexstruct C ABI (ISO_C_BINDING).
!>
!> Conventions:
!> - Ids are 1-based here and 0-based in C; only these wrappers shift them. HXS_ID_INVALID
!>   (-1 in C) becomes 0. Counts are equal on both sides. Positions (i,j,k) inside a structure
!>   block are coordinates, not ids, and stay 0-based; ragged offsets are 1-based CSR.
!> - Every public subroutine ends with `stat` (integer(c_int32_t), intent(out)), HXS_OK = 0;
!>   on failure hxs_last_error() names the problem. Nothing stops the program.
!> - Coordinates are real(c_double) arrays of shape (3, n); connectivity is (8, n): the C
!>   layout, so no transposition happens.
!> - Options and report types mirror the C structs; always initialise them with the
!>   matching hxs_*_init subroutine, then edit fields.
module hexstruct
  use, intrinsic :: iso_c_binding
  implicit none
  private

  integer, parameter, public :: hxs_id_kind = c_int64_t

  ! Status codes (pinned; equal to the C values).
  integer(c_int32_t), parameter, public :: HXS_OK = 0
  integer(c_int32_t), parameter, public :: HXS_ERROR_INVALID_ARGUMENT = 1
  integer(c_int32_t), parameter, public :: HXS_ERROR_INVALID_HANDLE = 2
  integer(c_int32_t), parameter, public :: HXS_ERROR_OUT_OF_RANGE = 3
  integer(c_int32_t), parameter, public :: HXS_ERROR_BUFFER_TOO_SMALL = 4
  integer(c_int32_t), parameter, public :: HXS_ERROR_OUT_OF_MEMORY = 5
  integer(c_int32_t), parameter, public :: HXS_ERROR_INVALID_MESH = 6
  integer(c_int32_t), parameter, public :: HXS_ERROR_FORMAT = 7
  integer(c_int32_t), parameter, public :: HXS_ERROR_IO = 8
  integer(c_int32_t), parameter, public :: HXS_ERROR_NOT_CONVERGED = 9
  integer(c_int32_t), parameter, public :: HXS_ERROR_UNSUPPORTED = 10
  integer(c_int32_t), parameter, public :: HXS_ERROR_VERSION_MISMATCH = 11
  integer(c_int32_t), parameter, public :: HXS_ERROR_CANCELLED = 12
  integer(c_int32_t), parameter, public :: HXS_ERROR_INTERNAL = 13

  ! File formats.
  integer(c_int32_t), parameter, public :: HXS_FORMAT_AUTO = 0
  integer(c_int32_t), parameter, public :: HXS_FORMAT_VTK_LEGACY = 1
  integer(c_int32_t), parameter, public :: HXS_FORMAT_VTU = 2
  integer(c_int32_t), parameter, public :: HXS_FORMAT_MEDIT = 3
  integer(c_int32_t), parameter, public :: HXS_FORMAT_OVM = 4

  ! Optional parts (hxs_has_feature).
  integer(c_int32_t), parameter, public :: HXS_FEATURE_VTU = 1
  integer(c_int32_t), parameter, public :: HXS_FEATURE_SURFACES = 2

  ! Validation problem kinds (enumerators, not ids: same values as in C).
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_DEGENERATE_HEX = 0
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_INVERTED_HEX = 1
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_DUPLICATE_HEX = 2
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_DUPLICATE_VERTEX = 3
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_UNREFERENCED_VERTEX = 4
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_NON_MANIFOLD_QUAD = 5
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_NON_MANIFOLD_EDGE = 6
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_NON_MANIFOLD_VERTEX = 7
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_OPEN_BOUNDARY_EDGE = 8
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_INCONSISTENT_QUAD = 9
  integer(c_int32_t), parameter, public :: HXS_PROBLEM_COUNT = 10

  ! Quality metrics (enumerators, same values as in C). Report arrays are indexed metric + 1.
  integer(c_int32_t), parameter, public :: HXS_METRIC_DIAGONAL = 0
  integer(c_int32_t), parameter, public :: HXS_METRIC_DIMENSION = 1
  integer(c_int32_t), parameter, public :: HXS_METRIC_DISTORTION = 2
  integer(c_int32_t), parameter, public :: HXS_METRIC_EDGE_RATIO = 3
  integer(c_int32_t), parameter, public :: HXS_METRIC_JACOBIAN = 4
  integer(c_int32_t), parameter, public :: HXS_METRIC_MAX_EDGE_RATIO = 5
  integer(c_int32_t), parameter, public :: HXS_METRIC_ASPECT_FROBENIUS = 6
  integer(c_int32_t), parameter, public :: HXS_METRIC_MEAN_ASPECT_FROBENIUS = 7
  integer(c_int32_t), parameter, public :: HXS_METRIC_ODDY = 8
  integer(c_int32_t), parameter, public :: HXS_METRIC_RELATIVE_SIZE_SQUARED = 9
  integer(c_int32_t), parameter, public :: HXS_METRIC_SCALED_JACOBIAN = 10
  integer(c_int32_t), parameter, public :: HXS_METRIC_SHAPE = 11
  integer(c_int32_t), parameter, public :: HXS_METRIC_SHAPE_AND_SIZE = 12
  integer(c_int32_t), parameter, public :: HXS_METRIC_SHEAR = 13
  integer(c_int32_t), parameter, public :: HXS_METRIC_SHEAR_AND_SIZE = 14
  integer(c_int32_t), parameter, public :: HXS_METRIC_SKEW = 15
  integer(c_int32_t), parameter, public :: HXS_METRIC_STRETCH = 16
  integer(c_int32_t), parameter, public :: HXS_METRIC_TAPER = 17
  integer(c_int32_t), parameter, public :: HXS_METRIC_VOLUME = 18
  integer(c_int32_t), parameter, public :: HXS_METRIC_COUNT = 19
  integer(c_int32_t), parameter, public :: HXS_STATISTIC_MIN = 0
  integer(c_int32_t), parameter, public :: HXS_STATISTIC_MAX = 1
  integer(c_int32_t), parameter, public :: HXS_STATISTIC_AVERAGE = 2
  integer(c_int32_t), parameter, public :: HXS_STATISTIC_COUNT = 38

  ! Sheet and chord configuration bits (hxs_configuration; 0 = regular).
  integer(c_int32_t), parameter, public :: HXS_CONFIGURATION_REGULAR = 0
  integer(c_int32_t), parameter, public :: HXS_CONFIGURATION_TANGENT_NODE = 1
  integer(c_int32_t), parameter, public :: HXS_CONFIGURATION_TANGENT_EDGE = 2
  integer(c_int32_t), parameter, public :: HXS_CONFIGURATION_TANGENT_PATCH = 4
  integer(c_int32_t), parameter, public :: HXS_CONFIGURATION_TANGLED = 8
  integer(c_int32_t), parameter, public :: HXS_CONFIGURATION_DEGENERATE = 16
  ! Parts of a sheet or chord (hxs_member; enumerators, same values as in C).
  integer(c_int32_t), parameter, public :: HXS_MEMBER_COMPONENTS = 0
  integer(c_int32_t), parameter, public :: HXS_MEMBER_MIDDLE_EDGES = 1
  integer(c_int32_t), parameter, public :: HXS_MEMBER_SIDE_EDGES = 2
  integer(c_int32_t), parameter, public :: HXS_MEMBER_MIDDLE_PATCHES = 3
  integer(c_int32_t), parameter, public :: HXS_MEMBER_SIDE_PATCHES = 4
  integer(c_int32_t), parameter, public :: HXS_MEMBER_NODES = 5
  integer(c_int32_t), parameter, public :: HXS_MEMBER_TANGLED_COMPONENTS = 6
  integer(c_int32_t), parameter, public :: HXS_MEMBER_TANGENT_NODES = 7
  integer(c_int32_t), parameter, public :: HXS_MEMBER_TANGENT_EDGES = 8
  integer(c_int32_t), parameter, public :: HXS_MEMBER_TANGENT_PATCHES = 9

  !> A mesh handle; destroy with hxs_mesh_destroy.
  type, public :: hxs_mesh
    type(c_ptr) :: p = c_null_ptr
  end type hxs_mesh

  !> A triangle surface handle; destroy with hxs_surface_destroy.
  type, public :: hxs_surface
    type(c_ptr) :: p = c_null_ptr
  end type hxs_surface

  !> Mirrors hxs_read_options.
  type, public, bind(C) :: hxs_read_options
    integer(c_size_t) :: struct_size = 0
    integer(c_int32_t) :: format = 0
    integer(c_int32_t) :: accept_hex_as_cell_type_10 = 0
  end type hxs_read_options

  !> Mirrors hxs_write_options. `arrays` points to an array of hxs_data_array (c_loc).
  type, public, bind(C) :: hxs_write_options
    integer(c_size_t) :: struct_size = 0
    integer(c_int32_t) :: format = 0
    integer(c_int32_t) :: binary = 0
    type(c_ptr) :: arrays = c_null_ptr
    integer(c_int64_t) :: num_arrays = 0
  end type hxs_write_options

  !> Mirrors hxs_data_array: name is a NUL-terminated string (c_loc of a character array),
  !> values points to entries*components doubles.
  type, public, bind(C) :: hxs_data_array
    type(c_ptr) :: name = c_null_ptr
    integer(c_int32_t) :: on_cells = 1
    integer(c_int32_t) :: components = 1
    type(c_ptr) :: values = c_null_ptr
  end type hxs_data_array

  !> Mirrors hxs_validation_report; num_problems is indexed by problem kind + 1.
  type, public, bind(C) :: hxs_validation_report
    integer(c_size_t) :: struct_size = 0
    integer(c_int32_t) :: valid = 0
    integer(c_int32_t) :: topology_checked = 0
    integer(c_int64_t) :: num_problems(10) = 0
    integer(c_int64_t) :: num_vertices = 0, num_edges = 0, num_quads = 0, num_hexes = 0
    integer(c_int64_t) :: num_boundary_vertices = 0, num_boundary_edges = 0, num_boundary_quads = 0
    integer(c_int64_t) :: euler_volume = 0
    integer(c_int64_t) :: euler_boundary = 0
    integer(c_int64_t) :: boundary_components = 0
    integer(c_int64_t) :: genus = 0
  end type hxs_validation_report

  !> Mirrors hxs_metric_info; the strings are static C strings (use hxs_c_string()).
  type, public, bind(C) :: hxs_metric_info
    integer(c_size_t) :: struct_size = 0
    type(c_ptr) :: name = c_null_ptr, title = c_null_ptr, vtk_name = c_null_ptr
    integer(c_int32_t) :: trend = 0
    integer(c_int32_t) :: length_dimension = 0
    real(c_double) :: range_min = 0, range_max = 0
    real(c_double) :: bounds_min = 0, bounds_max = 0
    real(c_double) :: acceptable_min = 0, acceptable_max = 0
    real(c_double) :: normal_min = 0, normal_max = 0
    real(c_double) :: full_min = 0, full_max = 0
    real(c_double) :: unit_cube_value = 0
  end type hxs_metric_info

  !> Mirrors hxs_statistic_info.
  type, public, bind(C) :: hxs_statistic_info
    integer(c_size_t) :: struct_size = 0
    type(c_ptr) :: key = c_null_ptr, title = c_null_ptr
    integer(c_int32_t) :: metric = 0
    integer(c_int32_t) :: kind = 0
    integer(c_int32_t) :: trend = 0
  end type hxs_statistic_info

  !> Mirrors hxs_quality_options; progress is a c_funloc of a bind(C) function
  !> integer(c_int32_t) function f(fraction, stage, user_data) (fraction by value).
  type, public, bind(C) :: hxs_quality_options
    integer(c_size_t) :: struct_size = 0
    integer(c_int32_t) :: threads = 0
    type(c_funptr) :: progress = c_null_funptr
    type(c_ptr) :: user_data = c_null_ptr
    integer(c_int32_t) :: use_reference_volume = 0
    real(c_double) :: reference_volume = 0
  end type hxs_quality_options

  !> Metric study (hand-written until the API description generates it). HXS_FEM_* ids.
  integer(c_int32_t), parameter, public :: HXS_FEM_ELASTICITY = 0, HXS_FEM_POISSON = 1, &
                                           HXS_FEM_STOKES = 2, HXS_FEM_COUNT = 3

  !> Mirrors hxs_dataset_options (set by the C hxs_dataset_options_init).
  type, public, bind(C) :: hxs_dataset_options
    integer(c_size_t) :: struct_size = 0
    integer(c_int32_t) :: alpha = 0, beta = 0, max_trials = 0
    real(c_double) :: noise = 0, vertex_fraction = 0
    integer(c_int64_t) :: seed = 0
    integer(c_int32_t) :: threads = 0
    type(c_funptr) :: progress = c_null_funptr
    type(c_ptr) :: user_data = c_null_ptr
  end type hxs_dataset_options

  !> Mirrors hxs_study_options; applications is a c_loc of a NUL-terminated string or null.
  type, public, bind(C) :: hxs_study_options
    integer(c_size_t) :: struct_size = 0
    type(c_ptr) :: applications = c_null_ptr
    real(c_double) :: lame_lambda = 0, lame_mu = 0, tolerance = 0
    integer(c_int32_t) :: max_iterations = 0, threads = 0
    type(c_funptr) :: progress = c_null_funptr
    type(c_ptr) :: user_data = c_null_ptr
  end type hxs_study_options

  !> Mirrors hxs_quality_report. Arrays are indexed by metric + 1 (statistic + 1); the hex
  !> ids in min_hex, max_hex and statistic_hex are 1-based here (0 = none).
  type, public, bind(C) :: hxs_quality_report
    integer(c_size_t) :: struct_size = 0
    integer(c_int64_t) :: num_hexes = 0
    real(c_double) :: reference_volume = 0
    real(c_double) :: min(19) = 0, max(19) = 0, mean(19) = 0
    integer(c_int64_t) :: min_hex(19) = 0, max_hex(19) = 0
    integer(c_int64_t) :: num_degenerate(19) = 0
    real(c_double) :: statistics(38) = 0
    integer(c_int64_t) :: statistic_hex(38) = 0
  end type hxs_quality_report

  !> A structure handle (hxs_structure_extract); destroy with hxs_structure_destroy.
  type, public :: hxs_structure
    type(c_ptr) :: p = c_null_ptr
  end type hxs_structure

  !> Mirrors hxs_structure_options; progress is a c_funloc of a bind(C) function
  !> integer(c_int32_t) function f(fraction, stage, user_data) (fraction by value).
  type, public, bind(C) :: hxs_structure_options
    integer(c_size_t) :: struct_size = 0
    type(c_funptr) :: progress = c_null_funptr
    type(c_ptr) :: user_data = c_null_ptr
  end type hxs_structure_options

  public :: hxs_version, hxs_version_string, hxs_status_string, hxs_last_error, hxs_free, hxs_has_feature
  public :: hxs_mesh_create, hxs_mesh_read, hxs_mesh_read_with, hxs_read_options_init
  public :: hxs_mesh_write, hxs_write_options_init, hxs_mesh_destroy
  public :: hxs_mesh_num_vertices, hxs_mesh_num_hexes, hxs_mesh_num_edges, hxs_mesh_num_quads
  public :: hxs_mesh_num_boundary_quads
  public :: hxs_mesh_copy_vertices, hxs_mesh_copy_hexes, hxs_mesh_copy_boundary_quads
  public :: hxs_mesh_get_bounding_box, hxs_mesh_get_read_notes
  public :: hxs_mesh_num_arrays, hxs_mesh_get_array_info, hxs_mesh_copy_array
  public :: hxs_validation_report_init, hxs_mesh_validate, hxs_mesh_copy_problems, hxs_problem_string
  public :: hxs_surface_read, hxs_surface_num_vertices, hxs_surface_num_triangles
  public :: hxs_surface_copy_vertices, hxs_surface_copy_triangles, hxs_surface_destroy
  public :: hxs_c_string
  public :: hxs_metric_info_init, hxs_metric_get_info, hxs_statistic_info_init, hxs_statistic_get_info
  public :: hxs_quality_options_init, hxs_quality_report_init, hxs_quality_evaluate, hxs_quality_evaluate_with
  public :: hxs_quality_per_hex, hxs_quality_per_hex_with, hxs_quality_per_hex_all, hxs_quality_hex_metrics
  public :: hxs_structure_options_init, hxs_structure_extract, hxs_structure_extract_with, hxs_structure_destroy
  public :: hxs_structure_num_singular_edges, hxs_structure_num_singular_nodes, hxs_structure_num_nodes
  public :: hxs_structure_num_edges, hxs_structure_num_patches, hxs_structure_num_components
  public :: hxs_structure_num_sheets, hxs_structure_num_chords, hxs_structure_num_degenerate_components
  public :: hxs_structure_num_singular_edges_of_valence
  public :: hxs_structure_copy_singular_edges, hxs_structure_copy_singular_edge_offsets
  public :: hxs_structure_copy_singular_edge_vertices, hxs_structure_copy_singular_nodes, hxs_structure_copy_nodes
  public :: hxs_structure_copy_edges, hxs_structure_copy_edge_offsets, hxs_structure_copy_edge_vertices
  public :: hxs_structure_copy_patches, hxs_structure_copy_hex_components, hxs_structure_copy_hex_ijk
  public :: hxs_structure_copy_component_dims, hxs_structure_copy_component_corners
  public :: hxs_structure_copy_degenerate_components, hxs_structure_get_problems
  public :: hxs_structure_copy_sheets, hxs_structure_copy_chords
  public :: hxs_structure_copy_sheet_members, hxs_structure_copy_chord_members
  public :: hxs_structure_copy_edge_sheets, hxs_structure_copy_patch_chords
  public :: hxs_structure_write_singular_edges, hxs_structure_write_wireframe
  public :: hxs_study_options_init, hxs_mesh_fem_eigenvalues, hxs_correlation_matrix, hxs_ward_clustering

  interface
    function c_hxs_version() bind(C, name="hxs_version") result(v)
      import :: c_int32_t
      integer(c_int32_t) :: v
    end function
    function c_hxs_version_string() bind(C, name="hxs_version_string") result(s)
      import :: c_ptr
      type(c_ptr) :: s
    end function
    function c_hxs_status_string(status) bind(C, name="hxs_status_string") result(s)
      import :: c_ptr, c_int32_t
      integer(c_int32_t), value :: status
      type(c_ptr) :: s
    end function
    function c_hxs_last_error() bind(C, name="hxs_last_error") result(s)
      import :: c_ptr
      type(c_ptr) :: s
    end function
    function c_hxs_has_feature(feature) bind(C, name="hxs_has_feature") result(v)
      import :: c_int32_t
      integer(c_int32_t), value :: feature
      integer(c_int32_t) :: v
    end function
    subroutine c_hxs_free(pointer) bind(C, name="hxs_free")
      import :: c_ptr
      type(c_ptr), value :: pointer
    end subroutine
    function c_hxs_mesh_create(coordinates, num_vertices, hexes, num_hexes, out_mesh) &
        bind(C, name="hxs_mesh_create") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      real(c_double), intent(in) :: coordinates(*)
      integer(c_int64_t), value :: num_vertices
      integer(c_int64_t), intent(in) :: hexes(*)
      integer(c_int64_t), value :: num_hexes
      type(c_ptr), intent(out) :: out_mesh
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_read(path, out_mesh) bind(C, name="hxs_mesh_read") result(s)
      import :: c_ptr, c_int32_t, c_char
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: out_mesh
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_read_with(path, options, out_mesh) bind(C, name="hxs_mesh_read_with") result(s)
      import :: c_ptr, c_int32_t, c_char, hxs_read_options
      character(kind=c_char), intent(in) :: path(*)
      type(hxs_read_options), intent(in) :: options
      type(c_ptr), intent(out) :: out_mesh
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_read_options_init(options) bind(C, name="hxs_read_options_init")
      import :: hxs_read_options
      type(hxs_read_options), intent(inout) :: options
    end subroutine
    function c_hxs_mesh_write(mesh, path, options) bind(C, name="hxs_mesh_write") result(s)
      import :: c_ptr, c_int32_t, c_char, hxs_write_options
      type(c_ptr), value :: mesh
      character(kind=c_char), intent(in) :: path(*)
      type(hxs_write_options), intent(in) :: options
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_write_options_init(options) bind(C, name="hxs_write_options_init")
      import :: hxs_write_options
      type(hxs_write_options), intent(inout) :: options
    end subroutine
    subroutine c_hxs_mesh_destroy(mesh) bind(C, name="hxs_mesh_destroy")
      import :: c_ptr
      type(c_ptr), value :: mesh
    end subroutine
    function c_hxs_mesh_num_vertices(mesh, n) bind(C, name="hxs_mesh_num_vertices") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_num_hexes(mesh, n) bind(C, name="hxs_mesh_num_hexes") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_num_edges(mesh, n) bind(C, name="hxs_mesh_num_edges") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_num_quads(mesh, n) bind(C, name="hxs_mesh_num_quads") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_num_boundary_quads(mesh, n) bind(C, name="hxs_mesh_num_boundary_quads") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_copy_vertices(mesh, out, capacity, required) bind(C, name="hxs_mesh_copy_vertices") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: mesh
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_copy_hexes(mesh, out, capacity, required) bind(C, name="hxs_mesh_copy_hexes") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_copy_boundary_quads(mesh, out, capacity, required) &
        bind(C, name="hxs_mesh_copy_boundary_quads") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_get_bounding_box(mesh, box) bind(C, name="hxs_mesh_get_bounding_box") result(s)
      import :: c_ptr, c_int32_t, c_double
      type(c_ptr), value :: mesh
      real(c_double), intent(out) :: box(6)
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_get_read_notes(mesh, out, capacity, required) &
        bind(C, name="hxs_mesh_get_read_notes") result(s)
      import :: c_ptr, c_int32_t, c_size_t
      type(c_ptr), value :: mesh
      type(c_ptr), value :: out
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_num_arrays(mesh, n) bind(C, name="hxs_mesh_num_arrays") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_get_array_info(mesh, index, name, on_cells, components) &
        bind(C, name="hxs_mesh_get_array_info") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int64_t), value :: index
      type(c_ptr), intent(out) :: name
      integer(c_int32_t), intent(out) :: on_cells, components
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_copy_array(mesh, index, out, capacity, required) bind(C, name="hxs_mesh_copy_array") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: mesh
      integer(c_int64_t), value :: index
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_validation_report_init(report) bind(C, name="hxs_validation_report_init")
      import :: hxs_validation_report
      type(hxs_validation_report), intent(inout) :: report
    end subroutine
    function c_hxs_mesh_validate(mesh, report) bind(C, name="hxs_mesh_validate") result(s)
      import :: c_ptr, c_int32_t, hxs_validation_report
      type(c_ptr), value :: mesh
      type(hxs_validation_report), intent(inout) :: report
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_copy_problems(mesh, kind, out, capacity, required) &
        bind(C, name="hxs_mesh_copy_problems") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: mesh
      integer(c_int32_t), value :: kind
      integer(c_int64_t), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_problem_string(kind) bind(C, name="hxs_problem_string") result(p)
      import :: c_ptr, c_int32_t
      integer(c_int32_t), value :: kind
      type(c_ptr) :: p
    end function
    function c_hxs_surface_read(path, out_surface) bind(C, name="hxs_surface_read") result(s)
      import :: c_ptr, c_int32_t, c_char
      character(kind=c_char), intent(in) :: path(*)
      type(c_ptr), intent(out) :: out_surface
      integer(c_int32_t) :: s
    end function
    function c_hxs_surface_num_vertices(surface, n) bind(C, name="hxs_surface_num_vertices") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: surface
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_surface_num_triangles(surface, n) bind(C, name="hxs_surface_num_triangles") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: surface
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_surface_copy_vertices(surface, out, capacity, required) &
        bind(C, name="hxs_surface_copy_vertices") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: surface
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_surface_copy_triangles(surface, out, capacity, required) &
        bind(C, name="hxs_surface_copy_triangles") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: surface
      integer(c_int64_t), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_surface_destroy(surface) bind(C, name="hxs_surface_destroy")
      import :: c_ptr
      type(c_ptr), value :: surface
    end subroutine
    subroutine c_hxs_metric_info_init(info) bind(C, name="hxs_metric_info_init")
      import :: hxs_metric_info
      type(hxs_metric_info), intent(inout) :: info
    end subroutine
    function c_hxs_metric_get_info(metric, info) bind(C, name="hxs_metric_get_info") result(s)
      import :: c_int32_t, hxs_metric_info
      integer(c_int32_t), value :: metric
      type(hxs_metric_info), intent(inout) :: info
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_statistic_info_init(info) bind(C, name="hxs_statistic_info_init")
      import :: hxs_statistic_info
      type(hxs_statistic_info), intent(inout) :: info
    end subroutine
    function c_hxs_statistic_get_info(statistic, info) bind(C, name="hxs_statistic_get_info") result(s)
      import :: c_int32_t, hxs_statistic_info
      integer(c_int32_t), value :: statistic
      type(hxs_statistic_info), intent(inout) :: info
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_quality_options_init(options) bind(C, name="hxs_quality_options_init")
      import :: hxs_quality_options
      type(hxs_quality_options), intent(inout) :: options
    end subroutine
    subroutine c_hxs_quality_report_init(report) bind(C, name="hxs_quality_report_init")
      import :: hxs_quality_report
      type(hxs_quality_report), intent(inout) :: report
    end subroutine
    function c_hxs_quality_evaluate(mesh, report) bind(C, name="hxs_quality_evaluate") result(s)
      import :: c_ptr, c_int32_t, hxs_quality_report
      type(c_ptr), value :: mesh
      type(hxs_quality_report), intent(inout) :: report
      integer(c_int32_t) :: s
    end function
    function c_hxs_quality_evaluate_with(mesh, options, report) bind(C, name="hxs_quality_evaluate_with") result(s)
      import :: c_ptr, c_int32_t, hxs_quality_report, hxs_quality_options
      type(c_ptr), value :: mesh
      type(hxs_quality_options), intent(in) :: options
      type(hxs_quality_report), intent(inout) :: report
      integer(c_int32_t) :: s
    end function
    function c_hxs_quality_per_hex(mesh, metric, out, capacity, required) bind(C, name="hxs_quality_per_hex") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: mesh
      integer(c_int32_t), value :: metric
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_quality_per_hex_with(mesh, metric, options, out, capacity, required) &
        bind(C, name="hxs_quality_per_hex_with") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double, hxs_quality_options
      type(c_ptr), value :: mesh
      integer(c_int32_t), value :: metric
      type(hxs_quality_options), intent(in) :: options
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_quality_per_hex_all(mesh, options, out, capacity, required) &
        bind(C, name="hxs_quality_per_hex_all") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double, hxs_quality_options
      type(c_ptr), value :: mesh
      type(hxs_quality_options), intent(in) :: options
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_quality_hex_metrics(corners, reference_volume, values) bind(C, name="hxs_quality_hex_metrics") result(s)
      import :: c_int32_t, c_double
      real(c_double), intent(in) :: corners(24)
      real(c_double), value :: reference_volume
      real(c_double), intent(out) :: values(19)
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_structure_options_init(options) bind(C, name="hxs_structure_options_init")
      import :: hxs_structure_options
      type(hxs_structure_options), intent(inout) :: options
    end subroutine
    function c_hxs_structure_extract(mesh, out_structure) bind(C, name="hxs_structure_extract") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: mesh
      type(c_ptr), intent(out) :: out_structure
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_extract_with(mesh, options, out_structure) &
        bind(C, name="hxs_structure_extract_with") result(s)
      import :: c_ptr, c_int32_t, hxs_structure_options
      type(c_ptr), value :: mesh
      type(hxs_structure_options), intent(in) :: options
      type(c_ptr), intent(out) :: out_structure
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_structure_destroy(structure) bind(C, name="hxs_structure_destroy")
      import :: c_ptr
      type(c_ptr), value :: structure
    end subroutine
    function c_hxs_structure_num_singular_edges(structure, n) &
        bind(C, name="hxs_structure_num_singular_edges") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_singular_nodes(structure, n) &
        bind(C, name="hxs_structure_num_singular_nodes") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_nodes(structure, n) &
        bind(C, name="hxs_structure_num_nodes") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_edges(structure, n) &
        bind(C, name="hxs_structure_num_edges") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_patches(structure, n) &
        bind(C, name="hxs_structure_num_patches") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_components(structure, n) &
        bind(C, name="hxs_structure_num_components") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_sheets(structure, n) &
        bind(C, name="hxs_structure_num_sheets") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_chords(structure, n) &
        bind(C, name="hxs_structure_num_chords") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_degenerate_components(structure, n) &
        bind(C, name="hxs_structure_num_degenerate_components") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_num_singular_edges_of_valence(structure, valence, n) &
        bind(C, name="hxs_structure_num_singular_edges_of_valence") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int32_t), value :: valence
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_singular_edges(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_singular_edges") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_singular_edge_offsets(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_singular_edge_offsets") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_singular_edge_vertices(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_singular_edge_vertices") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_singular_nodes(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_singular_nodes") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_nodes(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_nodes") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_edges(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_edges") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_edge_offsets(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_edge_offsets") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_edge_vertices(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_edge_vertices") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_patches(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_patches") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_hex_components(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_hex_components") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_hex_ijk(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_hex_ijk") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_component_dims(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_component_dims") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_component_corners(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_component_corners") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_degenerate_components(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_degenerate_components") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_sheets(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_sheets") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_chords(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_chords") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_edge_sheets(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_edge_sheets") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_patch_chords(structure, out, capacity, required) &
        bind(C, name="hxs_structure_copy_patch_chords") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_sheet_members(structure, sheet, kind, out, capacity, required) &
        bind(C, name="hxs_structure_copy_sheet_members") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), value :: sheet
      integer(c_int32_t), value :: kind
      type(c_ptr), value :: out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_copy_chord_members(structure, chord, kind, out, capacity, required) &
        bind(C, name="hxs_structure_copy_chord_members") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), value :: chord
      integer(c_int32_t), value :: kind
      type(c_ptr), value :: out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_get_problems(structure, out, capacity, required) &
        bind(C, name="hxs_structure_get_problems") result(s)
      import :: c_ptr, c_int32_t, c_size_t
      type(c_ptr), value :: structure, out
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_write_singular_edges(structure, mesh, path) &
        bind(C, name="hxs_structure_write_singular_edges") result(s)
      import :: c_ptr, c_int32_t, c_char
      type(c_ptr), value :: structure, mesh
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int32_t) :: s
    end function
    function c_hxs_structure_write_wireframe(structure, mesh, path) &
        bind(C, name="hxs_structure_write_wireframe") result(s)
      import :: c_ptr, c_int32_t, c_char
      type(c_ptr), value :: structure, mesh
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int32_t) :: s
    end function
    function c_strlen(s) bind(C, name="strlen") result(n)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function
    ! --- metric study (raw; public wrappers below for the one-call functions)
    subroutine c_hxs_dataset_options_init(o) bind(C, name="hxs_dataset_options_init")
      import :: hxs_dataset_options
      type(hxs_dataset_options), intent(inout) :: o
    end subroutine
    function c_hxs_dataset_generate(mesh, o, out) bind(C, name="hxs_dataset_generate") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: mesh, o
      type(c_ptr), intent(out) :: out
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_dataset_destroy(d) bind(C, name="hxs_dataset_destroy")
      import :: c_ptr
      type(c_ptr), value :: d
    end subroutine
    function c_hxs_dataset_get_counts(d, ns, nm, nv) bind(C, name="hxs_dataset_get_counts") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: d
      integer(c_int64_t), intent(out) :: ns, nm, nv
      integer(c_int32_t) :: s
    end function
    function c_hxs_dataset_get_sample(d, i, level, stat_id, sub, parent) bind(C, name="hxs_dataset_get_sample") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: d
      integer(c_int64_t), value :: i
      integer(c_int32_t), intent(out) :: level, stat_id, sub
      integer(c_int64_t), intent(out) :: parent
      integer(c_int32_t) :: s
    end function
    function c_hxs_dataset_copy_sample_coordinates(d, i, xyz, cap, req) &
        bind(C, name="hxs_dataset_copy_sample_coordinates") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: d
      integer(c_int64_t), value :: i, cap
      real(c_double), intent(out) :: xyz(*)
      integer(c_int64_t), intent(out) :: req
      integer(c_int32_t) :: s
    end function
    function c_hxs_dataset_write(d, path) bind(C, name="hxs_dataset_write") result(s)
      import :: c_ptr, c_int32_t, c_char
      type(c_ptr), value :: d
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_study_options_init(o) bind(C, name="hxs_study_options_init")
      import :: hxs_study_options
      type(hxs_study_options), intent(inout) :: o
    end subroutine
    function c_hxs_study_num_columns(o, n) bind(C, name="hxs_study_num_columns") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: o
      integer(c_int64_t), intent(out) :: n
      integer(c_int32_t) :: s
    end function
    function c_hxs_study_column_key(o, column, key) bind(C, name="hxs_study_column_key") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: o
      integer(c_int64_t), value :: column
      type(c_ptr), intent(out) :: key
      integer(c_int32_t) :: s
    end function
    function c_hxs_dataset_evaluate(d, o, first, count, v, cap, req) bind(C, name="hxs_dataset_evaluate") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: d, o
      integer(c_int64_t), value :: first, count, cap
      real(c_double), intent(out) :: v(*)
      integer(c_int64_t), intent(out) :: req
      integer(c_int32_t) :: s
    end function
    function c_hxs_mesh_fem_eigenvalues(mesh, app, o, smallest, largest) bind(C, name="hxs_mesh_fem_eigenvalues") result(s)
      import :: c_ptr, c_int32_t, c_double, hxs_study_options
      type(c_ptr), value :: mesh
      integer(c_int32_t), value :: app
      type(hxs_study_options), intent(in) :: o
      real(c_double), intent(out) :: smallest, largest
      integer(c_int32_t) :: s
    end function
    function c_hxs_correlation_matrix(v, rows, cols, out, cap, req) bind(C, name="hxs_correlation_matrix") result(s)
      import :: c_int32_t, c_int64_t, c_double
      real(c_double), intent(in) :: v(*)
      integer(c_int64_t), value :: rows, cols, cap
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), intent(out) :: req
      integer(c_int32_t) :: s
    end function
    function c_hxs_ward_clustering(f, rows, cols, k, groups, cap, req) bind(C, name="hxs_ward_clustering") result(s)
      import :: c_int32_t, c_int64_t, c_double
      real(c_double), intent(in) :: f(*)
      integer(c_int64_t), value :: rows, cols, cap
      integer(c_int32_t), value :: k
      integer(c_int32_t), intent(out) :: groups(*)
      integer(c_int64_t), intent(out) :: req
      integer(c_int32_t) :: s
    end function
    function c_hxs_study_create(o, k, out) bind(C, name="hxs_study_create") result(s)
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: o
      integer(c_int32_t), value :: k
      type(c_ptr), intent(out) :: out
      integer(c_int32_t) :: s
    end function
    subroutine c_hxs_study_destroy(st) bind(C, name="hxs_study_destroy")
      import :: c_ptr
      type(c_ptr), value :: st
    end subroutine
    function c_hxs_study_add_model(st, name, hexes, nmin, v, n) bind(C, name="hxs_study_add_model") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double, c_char
      type(c_ptr), value :: st
      character(kind=c_char), intent(in) :: name(*)
      integer(c_int64_t), value :: hexes, nmin, n
      real(c_double), intent(in) :: v(*)
      integer(c_int32_t) :: s
    end function
    function c_hxs_study_copy_correlation(st, out, cap, req) bind(C, name="hxs_study_copy_correlation") result(s)
      import :: c_ptr, c_int32_t, c_int64_t, c_double
      type(c_ptr), value :: st
      integer(c_int64_t), value :: cap
      real(c_double), intent(out) :: out(*)
      integer(c_int64_t), intent(out) :: req
      integer(c_int32_t) :: s
    end function
    function c_hxs_study_copy_groups(st, out, cap, req) bind(C, name="hxs_study_copy_groups") result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: st
      integer(c_int64_t), value :: cap
      integer(c_int32_t), intent(out) :: out(*)
      integer(c_int64_t), intent(out) :: req
      integer(c_int32_t) :: s
    end function
    function c_hxs_study_write(st, folder, seconds) bind(C, name="hxs_study_write") result(s)
      import :: c_ptr, c_int32_t, c_double, c_char
      type(c_ptr), value :: st
      character(kind=c_char), intent(in) :: folder(*)
      real(c_double), value :: seconds
      integer(c_int32_t) :: s
    end function
  end interface

  abstract interface
    !> The shape shared by the hxs_structure_copy_* functions.
    function structure_copy_fn(structure, out, capacity, required) bind(C) result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure, out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
    !> The shape of hxs_structure_copy_sheet_members / _chord_members.
    function structure_members_fn(structure, id, kind, out, capacity, required) bind(C) result(s)
      import :: c_ptr, c_int32_t, c_int64_t
      type(c_ptr), value :: structure
      integer(c_int64_t), value :: id
      integer(c_int32_t), value :: kind
      type(c_ptr), value :: out
      integer(c_int64_t), value :: capacity
      integer(c_int64_t), intent(out) :: required
      integer(c_int32_t) :: s
    end function
  end interface

contains

  ! ---- helpers (private)

  !> A NUL-terminated C string as an allocatable Fortran string ("" for NULL).
  function from_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer(c_size_t) :: n, i
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = c_strlen(p)
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function from_c_string

  function to_c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=:), allocatable :: c
    c = trim(s) // c_null_char
  end function to_c_string

  !> 0-based C ids to 1-based Fortran ids in place (HXS_ID_INVALID, -1, becomes 0).
  pure subroutine shift_up(ids)
    integer(c_int64_t), intent(inout) :: ids(:)
    ids = ids + 1
  end subroutine shift_up

  ! ---- library

  !> major*10000 + minor*100 + patch.
  function hxs_version() result(v)
    integer(c_int32_t) :: v
    v = c_hxs_version()
  end function hxs_version

  function hxs_version_string() result(s)
    character(len=:), allocatable :: s
    s = from_c_string(c_hxs_version_string())
  end function hxs_version_string

  function hxs_status_string(status) result(s)
    integer(c_int32_t), intent(in) :: status
    character(len=:), allocatable :: s
    s = from_c_string(c_hxs_status_string(status))
  end function hxs_status_string

  !> The calling thread's message for its latest failed call.
  function hxs_last_error() result(s)
    character(len=:), allocatable :: s
    s = from_c_string(c_hxs_last_error())
  end function hxs_last_error

  !> Release memory the library allocated (reserved; no 0.1 call allocates for the caller).
  subroutine hxs_free(pointer)
    type(c_ptr), intent(in) :: pointer
    call c_hxs_free(pointer)
  end subroutine hxs_free

  !> 1 if the optional part (HXS_FEATURE_*) is compiled in.
  function hxs_has_feature(feature) result(v)
    integer(c_int32_t), intent(in) :: feature
    integer(c_int32_t) :: v
    v = c_hxs_has_feature(feature)
  end function hxs_has_feature

  ! ---- meshes

  !> Create a mesh from coordinates (3, nv) and 1-based hex connectivity (8, nh).
  subroutine hxs_mesh_create(coordinates, hexes, mesh, stat)
    real(c_double), intent(in), contiguous :: coordinates(:, :)
    integer(c_int64_t), intent(in), contiguous :: hexes(:, :)
    type(hxs_mesh), intent(out) :: mesh
    integer(c_int32_t), intent(out) :: stat
    integer(c_int64_t), allocatable :: zero_based(:, :)
    real(c_double) :: no_coordinates(1)
    integer(c_int64_t) :: no_hexes(1)
    if (size(coordinates, 1) /= 3 .or. size(hexes, 1) /= 8) then
      ! Let the C side produce the message for a wrong shape.
      stat = c_hxs_mesh_create(no_coordinates, -1_c_int64_t, no_hexes, 0_c_int64_t, mesh%p)
      return
    end if
    zero_based = hexes - 1
    if (size(hexes, 2) == 0) then
      stat = c_hxs_mesh_create(coordinates, int(size(coordinates, 2), c_int64_t), no_hexes, 0_c_int64_t, mesh%p)
    else
      stat = c_hxs_mesh_create(coordinates, int(size(coordinates, 2), c_int64_t), zero_based, &
                               int(size(hexes, 2), c_int64_t), mesh%p)
    end if
  end subroutine hxs_mesh_create

  subroutine hxs_mesh_read(path, mesh, stat)
    character(len=*), intent(in) :: path
    type(hxs_mesh), intent(out) :: mesh
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_mesh_read(to_c_string(path), mesh%p)
  end subroutine hxs_mesh_read

  subroutine hxs_mesh_read_with(path, options, mesh, stat)
    character(len=*), intent(in) :: path
    type(hxs_read_options), intent(in) :: options
    type(hxs_mesh), intent(out) :: mesh
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_mesh_read_with(to_c_string(path), options, mesh%p)
  end subroutine hxs_mesh_read_with

  subroutine hxs_read_options_init(options)
    type(hxs_read_options), intent(out) :: options
    call c_hxs_read_options_init(options)
  end subroutine hxs_read_options_init

  subroutine hxs_mesh_write(mesh, path, options, stat)
    type(hxs_mesh), intent(in) :: mesh
    character(len=*), intent(in) :: path
    type(hxs_write_options), intent(in) :: options
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_mesh_write(mesh%p, to_c_string(path), options)
  end subroutine hxs_mesh_write

  subroutine hxs_write_options_init(options)
    type(hxs_write_options), intent(out) :: options
    call c_hxs_write_options_init(options)
  end subroutine hxs_write_options_init

  subroutine hxs_mesh_destroy(mesh)
    type(hxs_mesh), intent(inout) :: mesh
    call c_hxs_mesh_destroy(mesh%p)
    mesh%p = c_null_ptr
  end subroutine hxs_mesh_destroy

  subroutine hxs_mesh_num_vertices(mesh, n, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_mesh_num_vertices(mesh%p, n)
  end subroutine hxs_mesh_num_vertices

  subroutine hxs_mesh_num_hexes(mesh, n, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_mesh_num_hexes(mesh%p, n)
  end subroutine hxs_mesh_num_hexes

  subroutine hxs_mesh_num_edges(mesh, n, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_mesh_num_edges(mesh%p, n)
  end subroutine hxs_mesh_num_edges

  subroutine hxs_mesh_num_quads(mesh, n, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_mesh_num_quads(mesh%p, n)
  end subroutine hxs_mesh_num_quads

  subroutine hxs_mesh_num_boundary_quads(mesh, n, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_mesh_num_boundary_quads(mesh%p, n)
  end subroutine hxs_mesh_num_boundary_quads

  !> Copy coordinates into (3, nv); `required` is the number of doubles needed.
  subroutine hxs_mesh_copy_vertices(mesh, coordinates, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    real(c_double), intent(inout), contiguous :: coordinates(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_mesh_copy_vertices(mesh%p, coordinates, int(size(coordinates), c_int64_t), required)
  end subroutine hxs_mesh_copy_vertices

  !> Copy 1-based hex connectivity into (8, nh); `required` is the number of ids needed.
  subroutine hxs_mesh_copy_hexes(mesh, hexes, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(inout), contiguous, target :: hexes(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    integer(c_int64_t), pointer :: flat(:)
    required = 0
    stat = c_hxs_mesh_copy_hexes(mesh%p, hexes, int(size(hexes), c_int64_t), required)
    if (stat == HXS_OK .and. size(hexes) > 0) then
      flat(1:size(hexes)) => hexes
      call shift_up(flat(1:required))
    end if
  end subroutine hxs_mesh_copy_hexes

  !> Copy the boundary quads, 1-based, into (4, nq), counter-clockwise seen from outside.
  subroutine hxs_mesh_copy_boundary_quads(mesh, quads, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(inout), contiguous, target :: quads(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    integer(c_int64_t), pointer :: flat(:)
    required = 0
    stat = c_hxs_mesh_copy_boundary_quads(mesh%p, quads, int(size(quads), c_int64_t), required)
    if (stat == HXS_OK .and. size(quads) > 0) then
      flat(1:size(quads)) => quads
      call shift_up(flat(1:required))
    end if
  end subroutine hxs_mesh_copy_boundary_quads

  !> box = [xmin, ymin, zmin, xmax, ymax, zmax].
  subroutine hxs_mesh_get_bounding_box(mesh, box, stat)
    type(hxs_mesh), intent(in) :: mesh
    real(c_double), intent(out) :: box(6)
    integer(c_int32_t), intent(out) :: stat
    box = 0
    stat = c_hxs_mesh_get_bounding_box(mesh%p, box)
  end subroutine hxs_mesh_get_bounding_box

  !> The reader's notes, one per line.
  subroutine hxs_mesh_get_read_notes(mesh, text, stat)
    type(hxs_mesh), intent(in) :: mesh
    character(len=:), allocatable, intent(out) :: text
    integer(c_int32_t), intent(out) :: stat
    integer(c_size_t) :: required, capacity
    character(kind=c_char), allocatable, target :: buffer(:)
    integer :: i
    text = ""
    required = 0
    stat = c_hxs_mesh_get_read_notes(mesh%p, c_null_ptr, 0_c_size_t, required)
    if (stat /= HXS_OK) return
    capacity = required
    allocate(buffer(capacity))
    stat = c_hxs_mesh_get_read_notes(mesh%p, c_loc(buffer), capacity, required)
    if (stat /= HXS_OK) return
    deallocate(text)
    allocate(character(len=required - 1) :: text)
    do i = 1, int(required) - 1
      text(i:i) = buffer(i)
    end do
  end subroutine hxs_mesh_get_read_notes

  subroutine hxs_mesh_num_arrays(mesh, n, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_mesh_num_arrays(mesh%p, n)
  end subroutine hxs_mesh_num_arrays

  !> Name, association (1 = cells) and width of array `index` (1-based).
  subroutine hxs_mesh_get_array_info(mesh, index, name, on_cells, components, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(in) :: index
    character(len=:), allocatable, intent(out) :: name
    integer(c_int32_t), intent(out) :: on_cells, components
    integer(c_int32_t), intent(out) :: stat
    type(c_ptr) :: p
    on_cells = 0
    components = 0
    stat = c_hxs_mesh_get_array_info(mesh%p, index - 1, p, on_cells, components)
    name = ""
    if (stat == HXS_OK) name = from_c_string(p)
  end subroutine hxs_mesh_get_array_info

  !> Copy array `index` (1-based) into values; `required` is its length.
  subroutine hxs_mesh_copy_array(mesh, index, values, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int64_t), intent(in) :: index
    real(c_double), intent(inout), contiguous :: values(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_mesh_copy_array(mesh%p, index - 1, values, int(size(values), c_int64_t), required)
  end subroutine hxs_mesh_copy_array

  ! ---- validation

  subroutine hxs_validation_report_init(report)
    type(hxs_validation_report), intent(out) :: report
    call c_hxs_validation_report_init(report)
  end subroutine hxs_validation_report_init

  subroutine hxs_mesh_validate(mesh, report, stat)
    type(hxs_mesh), intent(in) :: mesh
    type(hxs_validation_report), intent(inout) :: report
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_mesh_validate(mesh%p, report)
  end subroutine hxs_mesh_validate

  !> The 1-based ids of one problem kind; `required` is their number.
  subroutine hxs_mesh_copy_problems(mesh, kind, ids, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int32_t), intent(in) :: kind
    integer(c_int64_t), intent(inout), contiguous :: ids(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_mesh_copy_problems(mesh%p, kind, ids, int(size(ids), c_int64_t), required)
    if (stat == HXS_OK .and. required > 0) call shift_up(ids(1:required))
  end subroutine hxs_mesh_copy_problems

  function hxs_problem_string(kind) result(s)
    integer(c_int32_t), intent(in) :: kind
    character(len=:), allocatable :: s
    s = from_c_string(c_hxs_problem_string(kind))
  end function hxs_problem_string

  ! ---- surfaces

  subroutine hxs_surface_read(path, surface, stat)
    character(len=*), intent(in) :: path
    type(hxs_surface), intent(out) :: surface
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_surface_read(to_c_string(path), surface%p)
  end subroutine hxs_surface_read

  subroutine hxs_surface_num_vertices(surface, n, stat)
    type(hxs_surface), intent(in) :: surface
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_surface_num_vertices(surface%p, n)
  end subroutine hxs_surface_num_vertices

  subroutine hxs_surface_num_triangles(surface, n, stat)
    type(hxs_surface), intent(in) :: surface
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_surface_num_triangles(surface%p, n)
  end subroutine hxs_surface_num_triangles

  subroutine hxs_surface_copy_vertices(surface, coordinates, required, stat)
    type(hxs_surface), intent(in) :: surface
    real(c_double), intent(inout), contiguous :: coordinates(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_surface_copy_vertices(surface%p, coordinates, int(size(coordinates), c_int64_t), required)
  end subroutine hxs_surface_copy_vertices

  !> 1-based triangles into (3, nt).
  subroutine hxs_surface_copy_triangles(surface, triangles, required, stat)
    type(hxs_surface), intent(in) :: surface
    integer(c_int64_t), intent(inout), contiguous, target :: triangles(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    integer(c_int64_t), pointer :: flat(:)
    required = 0
    stat = c_hxs_surface_copy_triangles(surface%p, triangles, int(size(triangles), c_int64_t), required)
    if (stat == HXS_OK .and. size(triangles) > 0) then
      flat(1:size(triangles)) => triangles
      call shift_up(flat(1:required))
    end if
  end subroutine hxs_surface_copy_triangles

  subroutine hxs_surface_destroy(surface)
    type(hxs_surface), intent(inout) :: surface
    call c_hxs_surface_destroy(surface%p)
    surface%p = c_null_ptr
  end subroutine hxs_surface_destroy

  ! ---- quality

  !> A static C string (e.g. hxs_metric_info%name) as a Fortran string.
  function hxs_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    s = from_c_string(p)
  end function hxs_c_string

  subroutine hxs_metric_info_init(info)
    type(hxs_metric_info), intent(out) :: info
    call c_hxs_metric_info_init(info)
  end subroutine hxs_metric_info_init

  !> Describe metric HXS_METRIC_*.
  subroutine hxs_metric_get_info(metric, info, stat)
    integer(c_int32_t), intent(in) :: metric
    type(hxs_metric_info), intent(inout) :: info
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_metric_get_info(metric, info)
  end subroutine hxs_metric_get_info

  subroutine hxs_statistic_info_init(info)
    type(hxs_statistic_info), intent(out) :: info
    call c_hxs_statistic_info_init(info)
  end subroutine hxs_statistic_info_init

  !> Describe statistic 0..HXS_STATISTIC_COUNT-1 (an enumerator, not an id).
  subroutine hxs_statistic_get_info(statistic, info, stat)
    integer(c_int32_t), intent(in) :: statistic
    type(hxs_statistic_info), intent(inout) :: info
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_statistic_get_info(statistic, info)
  end subroutine hxs_statistic_get_info

  subroutine hxs_quality_options_init(options)
    type(hxs_quality_options), intent(out) :: options
    call c_hxs_quality_options_init(options)
  end subroutine hxs_quality_options_init

  subroutine hxs_quality_report_init(report)
    type(hxs_quality_report), intent(out) :: report
    call c_hxs_quality_report_init(report)
  end subroutine hxs_quality_report_init

  pure subroutine shift_report_ids(report)
    type(hxs_quality_report), intent(inout) :: report
    report%min_hex = report%min_hex + 1
    report%max_hex = report%max_hex + 1
    report%statistic_hex = report%statistic_hex + 1
  end subroutine shift_report_ids

  !> The 38 statistics of Table 3.1 and per-metric min/max/mean with their (1-based) hexes.
  subroutine hxs_quality_evaluate(mesh, report, stat)
    type(hxs_mesh), intent(in) :: mesh
    type(hxs_quality_report), intent(inout) :: report
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_quality_evaluate(mesh%p, report)
    if (stat == HXS_OK) call shift_report_ids(report)
  end subroutine hxs_quality_evaluate

  subroutine hxs_quality_evaluate_with(mesh, options, report, stat)
    type(hxs_mesh), intent(in) :: mesh
    type(hxs_quality_options), intent(in) :: options
    type(hxs_quality_report), intent(inout) :: report
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_quality_evaluate_with(mesh%p, options, report)
    if (stat == HXS_OK) call shift_report_ids(report)
  end subroutine hxs_quality_evaluate_with

  !> One metric per hex into values(num_hexes); `required` is the length needed.
  subroutine hxs_quality_per_hex(mesh, metric, values, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int32_t), intent(in) :: metric
    real(c_double), intent(inout), contiguous :: values(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_quality_per_hex(mesh%p, metric, values, int(size(values), c_int64_t), required)
  end subroutine hxs_quality_per_hex

  subroutine hxs_quality_per_hex_with(mesh, metric, options, values, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int32_t), intent(in) :: metric
    type(hxs_quality_options), intent(in) :: options
    real(c_double), intent(inout), contiguous :: values(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_quality_per_hex_with(mesh%p, metric, options, values, int(size(values), c_int64_t), required)
  end subroutine hxs_quality_per_hex_with

  !> Every metric of every hex: values(num_hexes, HXS_METRIC_COUNT), column metric + 1.
  subroutine hxs_quality_per_hex_all(mesh, options, values, required, stat)
    type(hxs_mesh), intent(in) :: mesh
    type(hxs_quality_options), intent(in) :: options
    real(c_double), intent(inout), contiguous :: values(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    required = 0
    stat = c_hxs_quality_per_hex_all(mesh%p, options, values, int(size(values), c_int64_t), required)
  end subroutine hxs_quality_per_hex_all

  !> All 19 metrics of one hex given by its corners (3, 8) in VTK order.
  subroutine hxs_quality_hex_metrics(corners, reference_volume, values, stat)
    real(c_double), intent(in) :: corners(3, 8)
    real(c_double), intent(in) :: reference_volume
    real(c_double), intent(out) :: values(19)
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_quality_hex_metrics(corners, reference_volume, values)
  end subroutine hxs_quality_hex_metrics


  ! ---- structure
  !
  ! Every copy follows the C size-query protocol: pass an empty array to learn `required` (the
  ! number of values, stat HXS_OK, nothing written), then an array of at least that size.
  ! Ids (vertices, nodes, edges, patches, components, singular edges and nodes, sheets, chords)
  ! are 1-based here, HXS_ID_INVALID becomes 0. Not shifted: counts, valences, 0/1 flags,
  ! configuration bits, block dimensions and (i,j,k) positions inside a block (coordinates
  ! starting at 0 as in C, not ids). Ragged offsets are 1-based CSR (C's offsets + 1).

  !> One copy by the size-query protocol: an empty buffer passes NULL; then rows first..last
  !> of every `stride` values are ids and become 1-based.
  subroutine copy_structure_values(fn, structure, values, n, stride, first, last, required, stat)
    procedure(structure_copy_fn) :: fn
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), target :: values(*)
    integer(c_int64_t), intent(in) :: n
    integer, intent(in) :: stride, first, last
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    type(c_ptr) :: buffer
    integer :: r
    buffer = c_null_ptr
    if (n > 0) buffer = c_loc(values(1))
    required = 0
    stat = fn(structure%p, buffer, n, required)
    if (stat /= HXS_OK .or. n == 0) return
    do r = first, last
      values(r:required:stride) = values(r:required:stride) + 1
    end do
  end subroutine copy_structure_values

  !> Members of sheet or chord `id` (1-based), as copy_structure_values.
  subroutine copy_subset_members(fn, structure, id, kind, ids, required, stat)
    procedure(structure_members_fn) :: fn
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(in) :: id
    integer(c_int32_t), intent(in) :: kind
    integer(c_int64_t), intent(inout), contiguous, target :: ids(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    type(c_ptr) :: buffer
    buffer = c_null_ptr
    if (size(ids) > 0) buffer = c_loc(ids)
    required = 0
    stat = fn(structure%p, id - 1, kind, buffer, size(ids, kind=c_int64_t), required)
    if (stat == HXS_OK .and. size(ids) > 0) call shift_up(ids(1:required))
  end subroutine copy_subset_members

  subroutine hxs_structure_options_init(options)
    type(hxs_structure_options), intent(out) :: options
    call c_hxs_structure_options_init(options)
  end subroutine hxs_structure_options_init

  !> Extract the singularity graph, base-complex, sheets and chords of a mesh.
  subroutine hxs_structure_extract(mesh, structure, stat)
    type(hxs_mesh), intent(in) :: mesh
    type(hxs_structure), intent(out) :: structure
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_structure_extract(mesh%p, structure%p)
  end subroutine hxs_structure_extract

  !> As hxs_structure_extract, with options (progress callback; HXS_ERROR_CANCELLED if it
  !> returns non-zero).
  subroutine hxs_structure_extract_with(mesh, options, structure, stat)
    type(hxs_mesh), intent(in) :: mesh
    type(hxs_structure_options), intent(in) :: options
    type(hxs_structure), intent(out) :: structure
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_structure_extract_with(mesh%p, options, structure%p)
  end subroutine hxs_structure_extract_with

  subroutine hxs_structure_destroy(structure)
    type(hxs_structure), intent(inout) :: structure
    call c_hxs_structure_destroy(structure%p)
    structure%p = c_null_ptr
  end subroutine hxs_structure_destroy

  subroutine hxs_structure_num_singular_edges(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_singular_edges(structure%p, n)
  end subroutine hxs_structure_num_singular_edges

  subroutine hxs_structure_num_singular_nodes(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_singular_nodes(structure%p, n)
  end subroutine hxs_structure_num_singular_nodes

  subroutine hxs_structure_num_nodes(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_nodes(structure%p, n)
  end subroutine hxs_structure_num_nodes

  subroutine hxs_structure_num_edges(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_edges(structure%p, n)
  end subroutine hxs_structure_num_edges

  subroutine hxs_structure_num_patches(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_patches(structure%p, n)
  end subroutine hxs_structure_num_patches

  subroutine hxs_structure_num_components(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_components(structure%p, n)
  end subroutine hxs_structure_num_components

  subroutine hxs_structure_num_sheets(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_sheets(structure%p, n)
  end subroutine hxs_structure_num_sheets

  subroutine hxs_structure_num_chords(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_chords(structure%p, n)
  end subroutine hxs_structure_num_chords

  subroutine hxs_structure_num_degenerate_components(structure, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_degenerate_components(structure%p, n)
  end subroutine hxs_structure_num_degenerate_components

  !> Number of singular edges of a valence (>= 1), interior and boundary ones together.
  subroutine hxs_structure_num_singular_edges_of_valence(structure, valence, n, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int32_t), intent(in) :: valence
    integer(c_int64_t), intent(out) :: n
    integer(c_int32_t), intent(out) :: stat
    n = 0
    stat = c_hxs_structure_num_singular_edges_of_valence(structure%p, valence, n)
  end subroutine hxs_structure_num_singular_edges_of_valence


  !> The singular edges, values(5, num_singular_edges): valence, boundary (0/1), closed (0/1),
  !> start and end singular node (1-based; 0 for a loop without node). Only rows 4:5 are ids.
  subroutine hxs_structure_copy_singular_edges(structure, values, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: values(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_singular_edges, structure, values, &
                               size(values, kind=c_int64_t), 5, 4, 5, required, stat)
  end subroutine hxs_structure_copy_singular_edges

  !> 1-based CSR offsets(num_singular_edges + 1) into hxs_structure_copy_singular_edge_vertices:
  !> singular edge s has vertices(offsets(s) : offsets(s+1) - 1); offsets(1) = 1 (C's + 1).
  subroutine hxs_structure_copy_singular_edge_offsets(structure, offsets, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: offsets(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_singular_edge_offsets, structure, offsets, &
                               size(offsets, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_singular_edge_offsets

  !> The 1-based mesh vertices of all singular edges, chain after chain (k+1 vertices for k mesh
  !> edges, the first repeated at the end of a closed edge); index with the offsets above.
  subroutine hxs_structure_copy_singular_edge_vertices(structure, vertices, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: vertices(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_singular_edge_vertices, structure, vertices, &
                               size(vertices, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_singular_edge_vertices

  !> The mesh vertex (1-based) of every singular node: vertices(num_singular_nodes).
  subroutine hxs_structure_copy_singular_nodes(structure, vertices, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: vertices(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_singular_nodes, structure, vertices, &
                               size(vertices, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_singular_nodes

  !> The mesh vertex (1-based) of every base-complex node: vertices(num_nodes).
  subroutine hxs_structure_copy_nodes(structure, vertices, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: vertices(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_nodes, structure, vertices, &
                               size(vertices, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_nodes

  !> The base-complex edges, values(4, num_edges): start node, end node, singular edge it lies
  !> on (0 if regular), all 1-based, and boundary (0/1, not an id).
  subroutine hxs_structure_copy_edges(structure, values, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: values(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_edges, structure, values, &
                               size(values, kind=c_int64_t), 4, 1, 3, required, stat)
  end subroutine hxs_structure_copy_edges

  !> 1-based CSR offsets(num_edges + 1) into hxs_structure_copy_edge_vertices: edge e has
  !> vertices(offsets(e) : offsets(e+1) - 1), from its start node to its end node.
  subroutine hxs_structure_copy_edge_offsets(structure, offsets, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: offsets(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_edge_offsets, structure, offsets, &
                               size(offsets, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_edge_offsets

  !> The 1-based mesh vertices of all base-complex edges, chain after chain.
  subroutine hxs_structure_copy_edge_vertices(structure, vertices, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: vertices(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_edge_vertices, structure, vertices, &
                               size(vertices, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_edge_vertices

  !> The patches, values(6, num_patches), all 1-based: 4 corner nodes in cyclic order (0 for a
  !> degenerate patch), then its 2 components (the second 0 on the boundary).
  subroutine hxs_structure_copy_patches(structure, values, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: values(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_patches, structure, values, &
                               size(values, kind=c_int64_t), 6, 1, 6, required, stat)
  end subroutine hxs_structure_copy_patches

  !> The component (1-based, 1..num_components) of every hex: components(num_hexes).
  subroutine hxs_structure_copy_hex_components(structure, components, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: components(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_hex_components, structure, components, &
                               size(components, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_hex_components

  !> Every hex's (i, j, k) inside its component's block: ijk(3, num_hexes). Positions, not ids,
  !> so they stay 0-based as in C: 0 <= i < ni etc.; -1 -1 -1 for hexes of degenerate components.
  subroutine hxs_structure_copy_hex_ijk(structure, ijk, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: ijk(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_hex_ijk, structure, ijk, &
                               size(ijk, kind=c_int64_t), 3, 1, 0, required, stat)
  end subroutine hxs_structure_copy_hex_ijk

  !> Every component's block dimensions (ni, nj, nk): dims(3, num_components), 0 0 0 if degenerate.
  subroutine hxs_structure_copy_component_dims(structure, dims, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: dims(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_component_dims, structure, dims, &
                               size(dims, kind=c_int64_t), 3, 1, 0, required, stat)
  end subroutine hxs_structure_copy_component_dims

  !> Every component's 8 corner mesh vertices (1-based) in VTK_HEXAHEDRON order: vertices(8,
  !> num_components); corner 1 at block position (0,0,0), 2 at (ni,0,0), ...; 0 if degenerate.
  subroutine hxs_structure_copy_component_corners(structure, vertices, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: vertices(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_component_corners, structure, vertices, &
                               size(vertices, kind=c_int64_t), 8, 1, 8, required, stat)
  end subroutine hxs_structure_copy_component_corners

  !> The 1-based ids of the degenerate components (not topological cubes), ascending.
  subroutine hxs_structure_copy_degenerate_components(structure, ids, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: ids(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_degenerate_components, structure, ids, &
                               size(ids, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_degenerate_components

  !> The sheets, values(2, num_sheets): closed (0/1) and the HXS_CONFIGURATION_* bits.
  subroutine hxs_structure_copy_sheets(structure, values, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: values(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_sheets, structure, values, &
                               size(values, kind=c_int64_t), 2, 1, 0, required, stat)
  end subroutine hxs_structure_copy_sheets

  !> The chords, values(2, num_chords): closed (0/1) and the HXS_CONFIGURATION_* bits.
  subroutine hxs_structure_copy_chords(structure, values, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: values(:, :)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_chords, structure, values, &
                               size(values, kind=c_int64_t), 2, 1, 0, required, stat)
  end subroutine hxs_structure_copy_chords

  !> The sheet (1-based) of every base-complex edge: sheets(num_edges).
  subroutine hxs_structure_copy_edge_sheets(structure, sheets, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: sheets(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_edge_sheets, structure, sheets, &
                               size(sheets, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_edge_sheets

  !> The chord (1-based) of every patch: chords(num_patches).
  subroutine hxs_structure_copy_patch_chords(structure, chords, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(inout), contiguous :: chords(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_structure_values(c_hxs_structure_copy_patch_chords, structure, chords, &
                               size(chords, kind=c_int64_t), 1, 1, 1, required, stat)
  end subroutine hxs_structure_copy_patch_chords

  !> The 1-based ids of one part (HXS_MEMBER_*) of sheet `sheet` (1-based), ascending.
  subroutine hxs_structure_copy_sheet_members(structure, sheet, kind, ids, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(in) :: sheet
    integer(c_int32_t), intent(in) :: kind
    integer(c_int64_t), intent(inout), contiguous :: ids(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_subset_members(c_hxs_structure_copy_sheet_members, structure, sheet, kind, ids, required, stat)
  end subroutine hxs_structure_copy_sheet_members

  !> The 1-based ids of one part (HXS_MEMBER_*) of chord `chord` (1-based), ascending.
  subroutine hxs_structure_copy_chord_members(structure, chord, kind, ids, required, stat)
    type(hxs_structure), intent(in) :: structure
    integer(c_int64_t), intent(in) :: chord
    integer(c_int32_t), intent(in) :: kind
    integer(c_int64_t), intent(inout), contiguous :: ids(:)
    integer(c_int64_t), intent(out) :: required
    integer(c_int32_t), intent(out) :: stat
    call copy_subset_members(c_hxs_structure_copy_chord_members, structure, chord, kind, ids, required, stat)
  end subroutine hxs_structure_copy_chord_members

  !> Why components or patches are degenerate, one line each; "" if none. The ids in the
  !> text are C's (0-based): it is the library's message, not translated.
  subroutine hxs_structure_get_problems(structure, text, stat)
    type(hxs_structure), intent(in) :: structure
    character(len=:), allocatable, intent(out) :: text
    integer(c_int32_t), intent(out) :: stat
    integer(c_size_t) :: required, capacity
    character(kind=c_char), allocatable, target :: buffer(:)
    integer :: i
    text = ""
    required = 0
    stat = c_hxs_structure_get_problems(structure%p, c_null_ptr, 0_c_size_t, required)
    if (stat /= HXS_OK) return
    capacity = required
    allocate(buffer(capacity))
    stat = c_hxs_structure_get_problems(structure%p, c_loc(buffer), capacity, required)
    if (stat /= HXS_OK) return
    deallocate(text)
    allocate(character(len=required - 1) :: text)
    do i = 1, int(required) - 1
      text(i:i) = buffer(i)
    end do
  end subroutine hxs_structure_get_problems

  !> Write the singular edges as legacy VTK polylines; `mesh` is the one the structure came from.
  subroutine hxs_structure_write_singular_edges(structure, mesh, path, stat)
    type(hxs_structure), intent(in) :: structure
    type(hxs_mesh), intent(in) :: mesh
    character(len=*), intent(in) :: path
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_structure_write_singular_edges(structure%p, mesh%p, to_c_string(path))
  end subroutine hxs_structure_write_singular_edges

  !> Write the base-complex wireframe as legacy VTK polylines.
  subroutine hxs_structure_write_wireframe(structure, mesh, path, stat)
    type(hxs_structure), intent(in) :: structure
    type(hxs_mesh), intent(in) :: mesh
    character(len=*), intent(in) :: path
    integer(c_int32_t), intent(out) :: stat
    stat = c_hxs_structure_write_wireframe(structure%p, mesh%p, to_c_string(path))
  end subroutine hxs_structure_write_wireframe

  ! --- metric study: the one-call functions (the handle-based ones stay raw until the API
  !     description generates their wrappers)
  subroutine hxs_study_options_init(options)
    type(hxs_study_options), intent(inout) :: options
    call c_hxs_study_options_init(options)
  end subroutine hxs_study_options_init

  !> Smallest non-trivial and largest eigenvalue of an application (HXS_FEM_*) on a mesh.
  subroutine hxs_mesh_fem_eigenvalues(mesh, application, options, smallest, largest, stat)
    type(hxs_mesh), intent(in) :: mesh
    integer(c_int32_t), intent(in) :: application
    type(hxs_study_options), intent(in) :: options
    real(c_double), intent(out) :: smallest, largest
    integer(c_int32_t), intent(out) :: stat
    smallest = 0
    largest = 0
    stat = c_hxs_mesh_fem_eigenvalues(mesh%p, application, options, smallest, largest)
  end subroutine hxs_mesh_fem_eigenvalues

  !> values(num_columns, num_samples) (one sample per column, the C row-major layout);
  !> matrix(num_columns, num_columns).
  subroutine hxs_correlation_matrix(values, matrix, stat)
    real(c_double), intent(in), contiguous :: values(:, :)
    real(c_double), intent(out), contiguous :: matrix(:, :)
    integer(c_int32_t), intent(out) :: stat
    integer(c_int64_t) :: required
    stat = c_hxs_correlation_matrix(values, int(size(values, 2), c_int64_t), int(size(values, 1), c_int64_t), &
                                    matrix, int(size(matrix), c_int64_t), required)
  end subroutine hxs_correlation_matrix

  !> features(num_columns, num_rows); groups(num_rows) get 1..k (1-based here).
  subroutine hxs_ward_clustering(features, k, groups, stat)
    real(c_double), intent(in), contiguous :: features(:, :)
    integer(c_int32_t), intent(in) :: k
    integer(c_int32_t), intent(out), contiguous :: groups(:)
    integer(c_int32_t), intent(out) :: stat
    integer(c_int64_t) :: required
    stat = c_hxs_ward_clustering(features, int(size(features, 2), c_int64_t), int(size(features, 1), c_int64_t), k, &
                                 groups, int(size(groups), c_int64_t), required)
    if (stat == HXS_OK) groups = groups + 1
  end subroutine hxs_ward_clustering

end module hexstruct
