# SPDX-License-Identifier: BSD-3-Clause
# Examples are tests: each builds against hexstruct::hexstruct and runs on small data.
set(HXS_EXAMPLE_MESH ${PROJECT_SOURCE_DIR}/tests/data/examples/grid_2x2x2.vtk)
add_executable(example_c_mesh_info c/mesh_info.c)
target_link_libraries(example_c_mesh_info PRIVATE hexstruct::hexstruct)
add_test(NAME example_c_mesh_info COMMAND example_c_mesh_info ${HXS_EXAMPLE_MESH})
set_tests_properties(example_c_mesh_info PROPERTIES PASS_REGULAR_EXPRESSION "hexes 8\nboundary_quads 24\ngenus 0\nvalid yes")
if(HXS_HAVE_FORTRAN)
  add_executable(example_fortran_mesh_info fortran/mesh_info.f90)
  target_link_libraries(example_fortran_mesh_info PRIVATE hexstruct::fortran)
  add_test(NAME example_fortran_mesh_info COMMAND example_fortran_mesh_info ${HXS_EXAMPLE_MESH})
  set_tests_properties(example_fortran_mesh_info PROPERTIES
    PASS_REGULAR_EXPRESSION "hexes 8\nboundary_quads 24\ngenus 0\nvalid yes\nmin_scaled_jacobian 1.0000 at hex 1\nfortran id round trip ok")
endif()
