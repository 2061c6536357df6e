# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# impl: GoogleTest, one executable per impl folder (tests/impl/<folder>/*_test.cpp).
file(GLOB HXS_IMPL_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/impl/*)
file(GLOB HXS_FIXTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/*.cpp)
add_library(hxs_fixtures STATIC ${HXS_FIXTURE_SOURCES})
target_include_directories(hxs_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hxs_fixtures PUBLIC hxs_impl)
foreach(dir ${HXS_IMPL_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    if(NOT HXS_HAVE_VTK)
      list(FILTER sources EXCLUDE REGEX "/vtk_[^/]*\\.cpp$")
    endif()
    if(sources)
      add_executable(impl_${name}_tests ${sources})
      target_link_libraries(impl_${name}_tests PRIVATE hxs_fixtures hxs_impl GTest::gtest_main)
      target_compile_definitions(impl_${name}_tests PRIVATE
        HXS_SHARED_DATA_DIR="${HXS_SHARED_DATA_DIR}" HXS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
      if(HXS_HAVE_VTK)
        target_link_libraries(impl_${name}_tests PRIVATE ${VTK_LIBRARIES})
      endif()
      gtest_discover_tests(impl_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endif()
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/capi/CMakeLists.txt)
  add_subdirectory(capi)
endif()
# The Python binding needs NumPy (Debian python3-numpy) and its tests pytest (python3-pytest):
# when the first python3 found lacks them (a pyenv shim, say), the system interpreter they are
# packaged for is used. HXS_PYTHON is empty when there is none.
find_package(Python3 COMPONENTS Interpreter)
set(HXS_PYTHON "")
foreach(candidate ${Python3_EXECUTABLE} /usr/bin/python3)
  if(candidate AND NOT HXS_PYTHON)
    execute_process(COMMAND ${candidate} -c "import numpy, pytest" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(HXS_PYTHON ${candidate})
    endif()
  endif()
endforeach()
add_subdirectory(python)
add_test(NAME install_find_package COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
  -DFORTRAN=${HXS_HAVE_FORTRAN} -DPYTHON=${HXS_PYTHON} -DMESH=${CMAKE_CURRENT_SOURCE_DIR}/data/examples/grid_2x2x2.vtk
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(HXS_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
