# SPDX-License-Identifier: BSD-3-Clause
# C ABI tests: CMocka, C99 -pedantic, one executable per tests/capi/<subject>_test.c, linked
# against the shared library only.
find_library(CMOCKA_LIBRARY cmocka REQUIRED)
find_path(CMOCKA_INCLUDE_DIR cmocka.h REQUIRED)
file(GLOB HXS_CAPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.c)
foreach(src ${HXS_CAPI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  # api_args_<header>_test.c (generated) tests the functions of hexstruct/<header>.h: it is
  # built when that header's library target hexstruct_<header> exists, and links it.
  set(extra_library "")
  if(name MATCHES "^api_args_(.+)_test$")
    if(NOT TARGET hexstruct_${CMAKE_MATCH_1})
      continue()
    endif()
    set(extra_library hexstruct_${CMAKE_MATCH_1})
  elseif(name STREQUAL "generate_test" AND NOT TARGET hexstruct_generate)
    continue()
  endif()
  add_executable(capi_${name} ${src})
  target_link_libraries(capi_${name} PRIVATE ${extra_library})
  set_target_properties(capi_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(capi_${name} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_include_directories(capi_${name} PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(capi_${name} PRIVATE
    HXS_SHARED_DATA_DIR="${HXS_SHARED_DATA_DIR}" HXS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HXS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    HXS_EXPECT_VTU=$<BOOL:${HXS_HAVE_VTK}> HXS_EXPECT_SURFACES=1
    HXS_EXPECT_STUDY_EIGENVALUES=$<BOOL:${HXS_HAVE_STUDY_SOLVERS}>)
  target_link_libraries(capi_${name} PRIVATE hexstruct::hexstruct ${CMOCKA_LIBRARY} m)
  if(name STREQUAL "generate_test")
    target_link_libraries(capi_${name} PRIVATE hexstruct::generate)
  endif()
  add_test(NAME capi_${name} COMMAND capi_${name})
  set_tests_properties(capi_${name} PROPERTIES LABELS unit)
endforeach()

# ABI checks: the header alone as C99 and C++17, and the exported symbol set.
add_executable(abi_header_alone_c header_alone.c)
set_target_properties(abi_header_alone_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(abi_header_alone_c PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(abi_header_alone_c PRIVATE hexstruct::hexstruct)
add_test(NAME abi_header_alone_c COMMAND abi_header_alone_c)
add_executable(abi_header_alone_cxx header_alone.cpp)
set_target_properties(abi_header_alone_cxx PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(abi_header_alone_cxx PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(abi_header_alone_cxx PRIVATE hexstruct::hexstruct)
add_test(NAME abi_header_alone_cxx COMMAND abi_header_alone_cxx)
add_test(NAME abi_exported_symbols COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh
  $<TARGET_FILE:hexstruct> ${PROJECT_SOURCE_DIR}/capi/include/hexstruct/hexstruct.h)
add_test(NAME abi_core_links_no_copyleft COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_no_copyleft.sh
  $<TARGET_FILE:hexstruct>)
set_tests_properties(abi_header_alone_c abi_header_alone_cxx abi_exported_symbols abi_core_links_no_copyleft
  PROPERTIES LABELS unit)
if(TARGET hexstruct_generate)
  add_test(NAME abi_generate_exported_symbols COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh
    $<TARGET_FILE:hexstruct_generate> ${PROJECT_SOURCE_DIR}/capi/include/hexstruct/generate.h HXS_GENERATE_API)
  set_tests_properties(abi_generate_exported_symbols PROPERTIES LABELS unit)
endif()
if(HXS_HAVE_FORTRAN)
  add_test(NAME abi_fortran_coverage COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_fortran_coverage.sh
    ${PROJECT_SOURCE_DIR}/capi/include/hexstruct/hexstruct.h ${PROJECT_SOURCE_DIR}/bindings/fortran/hexstruct.f90)
  set_tests_properties(abi_fortran_coverage PROPERTIES LABELS unit)
endif()

# The API description (capi/api/, scripts/generate_api.py): the generated files are current, and
# every struct has the same size and field offsets in C, in the Fortran mirrors and in ctypes.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME api_generated_files_current
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/generate_api.py --check)
  set_tests_properties(api_generated_files_current PROPERTIES LABELS unit)
  # One layout test per public header (api_layout[_<header>].c/.f90), for the headers whose
  # library is built: hexstruct, and hexstruct_<header> for the others.
  file(GLOB HXS_LAYOUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api_layout*.c)
  foreach(src ${HXS_LAYOUT_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    set(library hexstruct)
    set(fortran_library hexstruct_fortran)
    if(name MATCHES "^api_layout_(.+)$")
      set(library hexstruct_${CMAKE_MATCH_1})
      set(fortran_library hexstruct_${CMAKE_MATCH_1}_fortran)
    endif()
    if(NOT TARGET ${library})
      continue()
    endif()
    add_executable(${name}_c ${name}.c)
    target_link_libraries(${name}_c PRIVATE ${library} hexstruct::hexstruct)
    set(programs $<TARGET_FILE:${name}_c>)
    if(HXS_HAVE_FORTRAN AND TARGET ${fortran_library})
      add_executable(${name}_fortran ${name}.f90)
      target_link_libraries(${name}_fortran PRIVATE ${fortran_library})
      list(APPEND programs $<TARGET_FILE:${name}_fortran>)
    endif()
    add_test(NAME ${name}_struct_layouts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layouts.py
      ${PROJECT_SOURCE_DIR}/bindings/python ${programs})
    set_tests_properties(${name}_struct_layouts PROPERTIES LABELS unit)
  endforeach()
endif()

# Regression (issue 7, defect 4): the public headers name sections by what they hold, never by
# project tracking ("Quality (issue 3) — section begins").
add_test(NAME abi_header_has_no_tracking_markers COMMAND sh -c
  "! grep -nEi 'issue [0-9]|section (begins|ends)|TODO|FIXME' \"$0\"/*.h" ${PROJECT_SOURCE_DIR}/capi/include/hexstruct)
set_tests_properties(abi_header_has_no_tracking_markers PROPERTIES LABELS unit)
hxs_skip_tests_without_shared_data()
