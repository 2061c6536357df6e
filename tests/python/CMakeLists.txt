# SPDX-License-Identifier: BSD-3-Clause
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME python_binding COMMAND ${Python3_EXECUTABLE} -m unittest -v test_hexstruct
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_binding PROPERTIES LABELS unit
    ENVIRONMENT "HEXSTRUCT_LIBRARY=$<TARGET_FILE:hexstruct>;HEXSTRUCT_CLI=$<TARGET_FILE:hexstruct_cli>;PYTHONDONTWRITEBYTECODE=1")
else()
  message(STATUS "  Python binding test: skipped (no python3)")
endif()
