# SPDX-License-Identifier: BSD-3-Clause
# C ABI tests: CMocka, C99 -pedantic, one executable per tests/capi/<subject>_test.c, linked
# against the shared library only.
find_library(CMOCKA_LIBRARY cmocka REQUIRED)
find_path(CMOCKA_INCLUDE_DIR cmocka.h REQUIRED)
file(GLOB HXS_CAPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.c)
foreach(src ${HXS_CAPI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(capi_${name} ${src})
  set_target_properties(capi_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(capi_${name} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_include_directories(capi_${name} PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(capi_${name} PRIVATE
    HXS_SHARED_DATA_DIR="${HXS_SHARED_DATA_DIR}" HXS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HXS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries(capi_${name} PRIVATE hexstruct::hexstruct ${CMOCKA_LIBRARY} m)
  add_test(NAME capi_${name} COMMAND capi_${name})
  set_tests_properties(capi_${name} PROPERTIES LABELS unit)
endforeach()
