# SPDX-License-Identifier: BSD-3-Clause
# The Python binding's tests, run with pytest. The binding needs NumPy (Debian python3-numpy)
# and the tests pytest (python3-pytest): when the first python3 found lacks them (a pyenv shim,
# say), the system interpreter they are packaged for is used.
# HXS_PYTHON: an interpreter with numpy and pytest, found in tests/CMakeLists.txt.
if(HXS_PYTHON)
  set(HXS_PYTHON_ENV "HEXSTRUCT_LIBRARY=$<TARGET_FILE:hexstruct>;HEXSTRUCT_CLI=$<TARGET_FILE:hexstruct_cli>;PYTHONDONTWRITEBYTECODE=1")
  if(TARGET hexstruct_generate)
    list(APPEND HXS_PYTHON_ENV "HEXSTRUCT_GENERATE_LIBRARY=$<TARGET_FILE:hexstruct_generate>")
  endif()
  if(HXS_SANITIZE)
    # The interpreter is not instrumented: the ASan runtime must be loaded first, with
    # libstdc++ beside it so that ASan can intercept C++ throws, and the interpreter's own
    # allocations at exit are not ours to report.
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE HXS_LIBASAN
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6 OUTPUT_VARIABLE HXS_LIBSTDCXX
      OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND HXS_PYTHON_ENV "LD_PRELOAD=${HXS_LIBASAN}:${HXS_LIBSTDCXX}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  add_test(NAME python_binding COMMAND ${HXS_PYTHON} -m pytest -q -p no:cacheprovider test_hexstruct.py test_numpy_api.py test_generate.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_binding PROPERTIES LABELS unit ENVIRONMENT "${HXS_PYTHON_ENV}")
else()
  message(STATUS "  Python binding test: skipped (no python3 with numpy and pytest)")
endif()
hxs_skip_tests_without_shared_data()
