# SPDX-License-Identifier: BSD-3-Clause
# The Fortran module `hexstruct` (ISO_C_BINDING) over the shared library.
add_library(hexstruct_fortran STATIC hexstruct.f90)
add_library(hexstruct::fortran ALIAS hexstruct_fortran)
set(HXS_FORTRAN_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR}/modules)
set_target_properties(hexstruct_fortran PROPERTIES Fortran_MODULE_DIRECTORY ${HXS_FORTRAN_MODULE_DIR}
  EXPORT_NAME fortran)
target_compile_options(hexstruct_fortran PRIVATE -std=f2008 -Wall -Wextra -pedantic -fimplicit-none)
target_include_directories(hexstruct_fortran PUBLIC $<BUILD_INTERFACE:${HXS_FORTRAN_MODULE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hexstruct/fortran>)
target_link_libraries(hexstruct_fortran PUBLIC hexstruct)
install(TARGETS hexstruct_fortran EXPORT hexstructTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The .mod is compiler-specific; the module source beside it lets another compiler rebuild it.
install(FILES ${HXS_FORTRAN_MODULE_DIR}/hexstruct.mod hexstruct.f90 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexstruct/fortran)
file(RELATIVE_PATH HXS_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(hexstruct-fortran.pc.in ${CMAKE_CURRENT_BINARY_DIR}/hexstruct-fortran.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexstruct-fortran.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The generated modules of the other public headers (hexstruct_<header>.f90, module
# hexstruct_<header>) become hexstruct_<header>_fortran when that header's library exists.
file(GLOB HXS_FORTRAN_PART_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hexstruct_*.f90)
foreach(src ${HXS_FORTRAN_PART_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(NOT TARGET ${name})
    continue()
  endif()
  add_library(${name}_fortran STATIC ${src})
  set_target_properties(${name}_fortran PROPERTIES Fortran_MODULE_DIRECTORY ${HXS_FORTRAN_MODULE_DIR})
  target_compile_options(${name}_fortran PRIVATE -std=f2008 -Wall -Wextra -pedantic -fimplicit-none)
  target_link_libraries(${name}_fortran PUBLIC hexstruct_fortran ${name})
  install(TARGETS ${name}_fortran EXPORT hexstructTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${HXS_FORTRAN_MODULE_DIR}/${name}.mod ${src} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexstruct/fortran)
endforeach()
