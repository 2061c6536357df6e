# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# impl: GoogleTest, one executable per impl folder (tests/impl/<folder>/*_test.cpp).
file(GLOB HXS_IMPL_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/impl/*)
# A configuration built only to show that the optional parts switch off (scripts/test's
# core-only stage) needs not compile every algorithm's tests a second time: it names the impl
# folders whose tests it builds, and leaves out the robustness suite. Empty: all of them.
set(HXS_IMPL_TEST_FOLDERS "" CACHE STRING "impl test folders to build (;-list), empty for all")
if(HXS_IMPL_TEST_FOLDERS)
  string(REPLACE ";" "|" folders_regex "${HXS_IMPL_TEST_FOLDERS}")
  list(FILTER HXS_IMPL_TEST_DIRS INCLUDE REGEX "/(${folders_regex})$")
  message(STATUS "  impl tests built only for: ${HXS_IMPL_TEST_FOLDERS}; no robustness suite")
endif()
file(GLOB HXS_FIXTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/*.cpp)
add_library(hxs_fixtures STATIC ${HXS_FIXTURE_SOURCES})
target_include_directories(hxs_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hxs_fixtures PUBLIC hxs_impl)
# VTK's own Exodus and CGNS readers check the files our writers produce, when installed.
set(HXS_TEST_VTK_SOLVER_READERS OFF)
if(HXS_HAVE_VTK AND TARGET VTK::IOExodus AND TARGET VTK::IOCGNSReader)
  set(HXS_TEST_VTK_SOLVER_READERS ON)
endif()
message(STATUS "  tests through VTK's Exodus/CGNS readers:                   ${HXS_TEST_VTK_SOLVER_READERS}")
# Without the shared real meshes (a clone with no ../shared/data beside it) a test whose output
# names that directory — it failed to open one of its files — is reported as skipped, not
# failed. With the data present nothing changes.
set(HXS_SHARED_DATA_SKIP "")
if(NOT EXISTS "${HXS_SHARED_DATA_DIR}/MANIFEST.md")
  set(HXS_SHARED_DATA_SKIP SKIP_REGULAR_EXPRESSION "${HXS_SHARED_DATA_DIR}")
  message(STATUS "  shared data: none at ${HXS_SHARED_DATA_DIR}; tests needing it are reported as skipped")
endif()
# The same for every add_test of the calling directory (call it at the end of that directory).
function(hxs_skip_tests_without_shared_data)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(HXS_SHARED_DATA_SKIP AND tests)
    set_tests_properties(${tests} PROPERTIES ${HXS_SHARED_DATA_SKIP})
  endif()
endfunction()
foreach(dir ${HXS_IMPL_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(name ${dir} NAME)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
    if(NOT HXS_HAVE_VTK)
      list(FILTER sources EXCLUDE REGEX "/vtk_[^/]*\\.cpp$")
    endif()
    if(NOT HXS_HAVE_EXODUS)
      list(FILTER sources EXCLUDE REGEX "/exodus_[^/]*\\.cpp$")
    endif()
    if(NOT HXS_HAVE_CGNS)
      list(FILTER sources EXCLUDE REGEX "/cgns_[^/]*\\.cpp$")
    endif()
    if(name STREQUAL "generate" AND NOT HXS_HAVE_GENERATE)
      set(sources "")
    endif()
    if(sources)
      add_executable(impl_${name}_tests ${sources})
      target_link_libraries(impl_${name}_tests PRIVATE hxs_fixtures hxs_impl GTest::gtest_main)
      if(name STREQUAL "generate")
        target_link_libraries(impl_${name}_tests PRIVATE hxs_generate)
      endif()
      target_compile_definitions(impl_${name}_tests PRIVATE
        HXS_SHARED_DATA_DIR="${HXS_SHARED_DATA_DIR}" HXS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        HXS_TEST_VTK_SOLVER_READERS=$<BOOL:${HXS_TEST_VTK_SOLVER_READERS}>)
      if(HXS_HAVE_VTK)
        target_link_libraries(impl_${name}_tests PRIVATE ${VTK_LIBRARIES})
      endif()
      # OpenMesh's readers only serve as the oracle of our surface readers' tests.
      if(HXS_HAVE_OPENMESH AND name STREQUAL "core")
        target_link_libraries(impl_${name}_tests PRIVATE OpenMeshCore)
        target_compile_definitions(impl_${name}_tests PRIVATE HXS_HAVE_OPENMESH=1)
      endif()
      # The CGNS tests check that a read leaves the caller's HDF5 state as it was.
      if(HXS_HAVE_CGNS AND name STREQUAL "core" AND HXS_HDF5_INCLUDE_DIR AND HXS_HDF5_LIBRARY)
        target_include_directories(impl_${name}_tests PRIVATE ${HXS_HDF5_INCLUDE_DIR})
        target_link_libraries(impl_${name}_tests PRIVATE ${HXS_HDF5_LIBRARY})
        target_compile_definitions(impl_${name}_tests PRIVATE HXS_TEST_HDF5=1)
      endif()
      # Under ASan, libcgns and HDF5 keep what a failed cg_open of a corrupt file allocated
      # (the CGNS tests read such files); those two libraries' leaks are suppressed, ours not.
      set(HXS_TEST_ENVIRONMENT "")
      if(HXS_SANITIZE)
        set(HXS_TEST_ENVIRONMENT ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/fuzz/lsan.supp")
      endif()
      gtest_discover_tests(impl_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ${HXS_TEST_ENVIRONMENT} ${HXS_SHARED_DATA_SKIP})
    endif()
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/capi/CMakeLists.txt)
  add_subdirectory(capi)
endif()
if(NOT HXS_IMPL_TEST_FOLDERS)
  add_subdirectory(robustness)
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
hxs_skip_tests_without_shared_data()
