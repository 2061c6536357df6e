# SPDX-License-Identifier: BSD-3-Clause
# hxs_impl: the C++ core, a static PIC library linked into libhexstruct. It has no capi/
# include path, so impl/ cannot see the C ABI. Files named after a dependency
# (vtk_*.cpp, openmesh_*.cpp) build only when that dependency is present.
file(GLOB HXS_IMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*/*.cpp)
if(NOT HXS_HAVE_VTK)
  list(FILTER HXS_IMPL_SOURCES EXCLUDE REGEX "/vtk_[^/]*\\.cpp$")
endif()
if(NOT HXS_HAVE_OPENMESH)
  list(FILTER HXS_IMPL_SOURCES EXCLUDE REGEX "/openmesh_[^/]*\\.cpp$")
endif()
add_library(hxs_impl STATIC ${HXS_IMPL_SOURCES})
target_include_directories(hxs_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hxs_impl PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(hxs_impl PRIVATE -Wall -Wextra)
set_target_properties(hxs_impl PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(HXS_HAVE_VTK)
  target_link_libraries(hxs_impl PRIVATE ${VTK_LIBRARIES})
  target_compile_definitions(hxs_impl PUBLIC HXS_HAVE_VTK=1)
endif()
if(HXS_HAVE_OPENMESH)
  target_link_libraries(hxs_impl PRIVATE OpenMeshCore)
  target_compile_definitions(hxs_impl PUBLIC HXS_HAVE_OPENMESH=1)
endif()
