# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks are programs, not tests: each tests/bench/bench_<name>.cpp becomes bench_<name>,
# run by hand (they print rates and ratios against a peer on the same input).
file(GLOB HXS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${HXS_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${name} PRIVATE hxs_fixtures hxs_impl)
  target_compile_definitions(${name} PRIVATE HXS_SHARED_DATA_DIR="${HXS_SHARED_DATA_DIR}")
  if(HXS_HAVE_VTK)
    target_link_libraries(${name} PRIVATE ${VTK_LIBRARIES})
    target_compile_definitions(${name} PRIVATE HXS_BENCH_HAVE_VTK=1)
  endif()
endforeach()
