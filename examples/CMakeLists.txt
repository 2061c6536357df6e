# SPDX-License-Identifier: BSD-3-Clause
# Examples are tests: each builds against hexstruct::hexstruct and runs on small data.
set(HXS_EXAMPLE_MESH ${PROJECT_SOURCE_DIR}/tests/data/examples/grid_2x2x2.vtk)
add_executable(example_c_mesh_info c/mesh_info.c)
target_link_libraries(example_c_mesh_info PRIVATE hexstruct::hexstruct)
add_test(NAME example_c_mesh_info COMMAND example_c_mesh_info ${HXS_EXAMPLE_MESH})
set_tests_properties(example_c_mesh_info PROPERTIES PASS_REGULAR_EXPRESSION "hexes 8\nboundary_quads 24\ngenus 0\nvalid yes")
# A complete small FE Poisson solver on the C API: second-order L2 convergence on refined cubes
# (analytic solution), the harmonic quadratic on a shared mesh, and refusal of an inverted mesh.
add_executable(example_c_poisson c/poisson/poisson.c)
target_link_libraries(example_c_poisson PRIVATE hexstruct::hexstruct m)
target_compile_options(example_c_poisson PRIVATE -Wall -Wextra -pedantic)
add_test(NAME example_c_poisson COMMAND example_c_poisson)
set_tests_properties(example_c_poisson PROPERTIES PASS_REGULAR_EXPRESSION "second-order L2 convergence ok")
# These need the shared real meshes (their pass/fail expectations would hide a missing file).
if(EXISTS ${HXS_SHARED_DATA_DIR}/MANIFEST.md)
  add_test(NAME example_c_poisson_sphere COMMAND example_c_poisson
    ${HXS_SHARED_DATA_DIR}/hex/pz_hexalab_copies/sphere_small_inner.vtk)
  set_tests_properties(example_c_poisson_sphere PROPERTIES PASS_REGULAR_EXPRESSION "relative_l2_error [0-9.]+e-0[2-9]")
  # The same sphere re-parameterised by hxs_remesh at 8x its hexes: the error falls about 4x.
  add_test(NAME example_c_poisson_sphere_remeshed COMMAND example_c_poisson
    ${HXS_SHARED_DATA_DIR}/hex/pz_hexalab_copies/sphere_small_inner.vtk remesh)
  set_tests_properties(example_c_poisson_sphere_remeshed PROPERTIES PASS_REGULAR_EXPRESSION
    "remeshed hexes [0-9]+ l2_error [0-9.e+-]+ ratio (3\\.[5-9]|4\\.[0-4])")
  add_test(NAME example_c_poisson_refuses_inverted COMMAND example_c_poisson
    ${HXS_SHARED_DATA_DIR}/hex/livesu2015_edgecone/block_in.mesh)
  set_tests_properties(example_c_poisson_refuses_inverted PROPERTIES WILL_FAIL TRUE)
endif()
# Tricubic B-spline volumes per block lattice: a cubic polynomial map is reproduced to rounding
# error (analytic), and the ellipsoid's 7 blocks are fitted within 1% of its size.
add_executable(example_spline_fit spline/spline_fit.c)
target_link_libraries(example_spline_fit PRIVATE hexstruct::hexstruct m)
target_compile_options(example_spline_fit PRIVATE -Wall -Wextra -pedantic)
add_test(NAME example_spline_fit COMMAND example_spline_fit)
set_tests_properties(example_spline_fit PROPERTIES PASS_REGULAR_EXPRESSION "patches 1 hexes 1728.*cubic map reproduced exactly")
add_test(NAME example_spline_fit_ellipsoid COMMAND example_spline_fit
  ${PROJECT_SOURCE_DIR}/tests/data/examples/ellipsoid.mesh ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(example_spline_fit_ellipsoid PROPERTIES PASS_REGULAR_EXPRESSION
  "patches 7 hexes 6816\nmax_fit_error [0-9.e+-]+ relative [0-9.]+e-0[3-9]")
# Simplified first (hxs_simplify): the ellipsoid's 7 blocks become one patch; one tricubic volume
# then fits within 2 % of the diagonal (the 7 patches: 0.16 %): fewer patches, coarser fit.
add_test(NAME example_spline_fit_ellipsoid_simplified COMMAND example_spline_fit
  ${PROJECT_SOURCE_DIR}/tests/data/examples/ellipsoid.mesh ${CMAKE_CURRENT_BINARY_DIR} simplify)
set_tests_properties(example_spline_fit_ellipsoid_simplified PROPERTIES PASS_REGULAR_EXPRESSION
  "simplified components 7 -> 1 [^\n]*\nblock 0 [^\n]*\npatches 1 hexes [0-9]+\nmax_fit_error [0-9.e+-]+ relative 1\\.[0-9]+e-02")
# Aligned first (hxs_align): the misaligned lens's 7 blocks become its aligned twin's 4 patches.
add_test(NAME example_spline_fit_lens_aligned COMMAND example_spline_fit
  ${PROJECT_SOURCE_DIR}/tests/data/examples/misaligned_lens.vtk ${CMAKE_CURRENT_BINARY_DIR} align)
set_tests_properties(example_spline_fit_lens_aligned PROPERTIES PASS_REGULAR_EXPRESSION
  "aligned components 7 -> 4 .*patches 4 hexes [0-9]+\nmax_fit_error [0-9.e+-]+ relative [0-9.]+e-0[2-9]")
if(HXS_HAVE_FORTRAN)
  add_executable(example_fortran_mesh_info fortran/mesh_info.f90)
  target_link_libraries(example_fortran_mesh_info PRIVATE hexstruct::fortran)
  add_test(NAME example_fortran_mesh_info COMMAND example_fortran_mesh_info ${HXS_EXAMPLE_MESH})
  set_tests_properties(example_fortran_mesh_info PROPERTIES
    PASS_REGULAR_EXPRESSION "hexes 8\nboundary_quads 24\ngenus 0\nvalid yes\nmin_scaled_jacobian 1.0000 at hex 1\nfortran id round trip ok")
  # The ellipsoid is a polycube ball: an inner block and 6 around it, so 16 nodes, 12+12+8 = 32
  # edges, 6+6+12 = 24 patches, 12+8 = 20 singular edges (all interior, valence 3); the same
  # numbers as `hexstruct structure --json` on the file. The 2x2x2 grid has the box's 1, 6, 12, 8, 12.
  add_executable(example_fortran_structure_info fortran/structure_info.f90)
  target_link_libraries(example_fortran_structure_info PRIVATE hexstruct::fortran)
  add_test(NAME example_fortran_structure_info COMMAND example_fortran_structure_info
    ${PROJECT_SOURCE_DIR}/tests/data/examples/ellipsoid.mesh ${CMAKE_CURRENT_BINARY_DIR}/ellipsoid_singular.vtk)
  set_tests_properties(example_fortran_structure_info PROPERTIES PASS_REGULAR_EXPRESSION
    "components 7\npatches 24\nedges 32\nnodes 16\nsingular_edges 20\nsingular_nodes 16\nsingular_edges_of_valence 3 20\nsheets 4\nchords 6\ndegenerate_components 0\nhex component ids in 1..num_components\nboundary_patches 6\n.*fortran structure round trip ok")
  add_test(NAME example_fortran_structure_info_grid COMMAND example_fortran_structure_info ${HXS_EXAMPLE_MESH})
  set_tests_properties(example_fortran_structure_info_grid PROPERTIES PASS_REGULAR_EXPRESSION
    "components 1\npatches 6\nedges 12\nnodes 8\nsingular_edges 12\nsingular_nodes 8\nsingular_edges_of_valence 1 12\n.*boundary_patches 6\n.*fortran structure round trip ok")
  # Cantilever beam with the example's own FE code; tip deflection against Timoshenko theory;
  # the ellipsoid's 7 components as material ids.
  add_executable(example_fortran_elasticity fortran/elasticity/elasticity.f90)
  target_link_libraries(example_fortran_elasticity PRIVATE hexstruct::fortran)
  add_test(NAME example_fortran_elasticity COMMAND example_fortran_elasticity
    ${PROJECT_SOURCE_DIR}/tests/data/examples/ellipsoid.mesh)
  set_tests_properties(example_fortran_elasticity PROPERTIES PASS_REGULAR_EXPRESSION
    "materials 7 hexes 6816 first_material 1 last_material 7\n.*beam hexes 640 vertices 1025 materials 1\n.*tip deflection within 10% of beam theory")
  foreach(example example_fortran_mesh_info example_fortran_structure_info example_fortran_elasticity)
    target_compile_options(${example} PRIVATE -std=f2008 -Wall -Wextra -pedantic -fimplicit-none)
  endforeach()
endif()
if(COMMAND hxs_skip_tests_without_shared_data)
  hxs_skip_tests_without_shared_data()
endif()
