# SPDX-License-Identifier: BSD-3-Clause
# Robustness tests through the public C API (issue 14): adversarial meshes for every
# operation, determinism across runs and thread counts, thread safety, cancellation and the
# memory budget. C++ (GoogleTest, std::thread) linked against the shared libraries only, plus
# the plain-array fixtures; thread_safety_test is also what the ThreadSanitizer stage of
# scripts/test builds (target robustness_tsan_tests, nothing else).
add_library(hxs_robustness_fixtures STATIC ${PROJECT_SOURCE_DIR}/tests/fixtures/bad_mesh_fixtures.cpp
                                           ${PROJECT_SOURCE_DIR}/tests/fixtures/surface_fixtures.cpp)
target_include_directories(hxs_robustness_fixtures PUBLIC ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/impl)
target_link_libraries(hxs_robustness_fixtures PUBLIC Eigen3::Eigen)

set(HXS_ROBUSTNESS_HAVE_GENERATE 0)
if(TARGET hexstruct_generate)
  set(HXS_ROBUSTNESS_HAVE_GENERATE 1)
endif()
function(hxs_robustness_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hexstruct::hexstruct hxs_robustness_fixtures GTest::gtest_main Threads::Threads)
  if(HXS_ROBUSTNESS_HAVE_GENERATE)
    target_link_libraries(${name} PRIVATE hexstruct::generate)
  endif()
  target_compile_definitions(${name} PRIVATE HXS_TEST_GENERATE=${HXS_ROBUSTNESS_HAVE_GENERATE}
    HXS_SHARED_DATA_DIR="${HXS_SHARED_DATA_DIR}" HXS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    HXS_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;robustness" TIMEOUT 600 ${HXS_SHARED_DATA_SKIP})
endfunction()

hxs_robustness_test(robustness_tests adversarial_test.cpp determinism_test.cpp cancellation_test.cpp)
hxs_robustness_test(robustness_tsan_tests thread_safety_test.cpp)
