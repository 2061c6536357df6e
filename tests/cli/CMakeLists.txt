# SPDX-License-Identifier: BSD-3-Clause
# End-to-end tests of the `hexstruct` command (Python unittest driving the binary).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  file(GLOB HXS_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
  foreach(script ${HXS_CLI_TESTS})
    get_filename_component(name ${script} NAME_WE)
    # The optional parts' commands are absent from a build without them: no test to run.
    if((name STREQUAL "test_generate" AND NOT HXS_HAVE_GENERATE) OR
       (name STREQUAL "test_study" AND NOT (HXS_WITH_STUDY AND HXS_HAVE_STUDY_SOLVERS)))
      continue()
    endif()
    add_test(NAME cli_${name} COMMAND ${Python3_EXECUTABLE} -m unittest -v ${name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(cli_${name} PROPERTIES ENVIRONMENT
      "HEXSTRUCT_CLI=$<TARGET_FILE:hexstruct_cli>;HXS_SHARED_DATA_DIR=${HXS_SHARED_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
hxs_skip_tests_without_shared_data()
