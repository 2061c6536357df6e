# SPDX-License-Identifier: BSD-3-Clause
# One static PIC library per concept folder, each with explicit PRIVATE/PUBLIC dependencies;
# hxs_impl is the interface target linking them all into libhexstruct (it has no capi/
# include path, so impl/ cannot see the C ABI). Files named after a dependency (vtk_*.cpp,
# openmesh_*.cpp) build only when that dependency is present. The layering below is also
# checked on every build (check_layering.cmake): a folder including a header of a folder it
# does not depend on fails the build.
#
#   core <- core/io <- quality, structure <- param <- optimize <- simplify, align
#   study (core, core/io, quality)    generate: its own shared library (TetGen, CGAL), see generate/

set(HXS_IMPL_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# hxs_add_concept(NAME FOLDER [DEPENDS targets...]): the folder's *.cpp as target NAME.
function(hxs_add_concept name folder)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${HXS_IMPL_DIR}/${folder}/*.cpp)
  if(NOT HXS_HAVE_VTK)
    list(FILTER sources EXCLUDE REGEX "/vtk_[^/]*\\.cpp$")
  endif()
  if(NOT HXS_HAVE_OPENMESH)
    list(FILTER sources EXCLUDE REGEX "/openmesh_[^/]*\\.cpp$")
  endif()
  if(NOT HXS_HAVE_EXODUS)
    list(FILTER sources EXCLUDE REGEX "/exodus_[^/]*\\.cpp$")
  endif()
  if(NOT HXS_HAVE_CGNS)
    list(FILTER sources EXCLUDE REGEX "/cgns_[^/]*\\.cpp$")
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${HXS_IMPL_DIR})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen Threads::Threads ${ARG_DEPENDS})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                           POSITION_INDEPENDENT_CODE ON)
  string(REPLACE ";" " " deps "${ARG_DEPENDS}")
  set_property(GLOBAL APPEND PROPERTY HXS_LAYERING "${folder}=${deps}")
endfunction()

hxs_add_concept(hxs_core core)
hxs_add_concept(hxs_io core/io DEPENDS hxs_core)
# The .vtu reader's XML parser and decompressor (expat_*.cpp, zlib_*.cpp): always built.
target_link_libraries(hxs_io PRIVATE EXPAT::EXPAT ZLIB::ZLIB)
if(HXS_HAVE_VTK)
  target_link_libraries(hxs_io PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy)
  target_compile_definitions(hxs_io PUBLIC HXS_HAVE_VTK=1)
endif()
if(HXS_HAVE_EXODUS)
  target_include_directories(hxs_io PRIVATE ${HXS_EXODUS_INCLUDE_DIR})
  target_link_libraries(hxs_io PRIVATE ${HXS_EXODUS_LIBRARY})
  target_compile_definitions(hxs_io PUBLIC HXS_HAVE_EXODUS=1)
endif()
if(HXS_HAVE_CGNS)
  target_include_directories(hxs_io PRIVATE ${HXS_CGNS_INCLUDE_DIR})
  target_link_libraries(hxs_io PRIVATE ${HXS_CGNS_LIBRARY})
  target_compile_definitions(hxs_io PUBLIC HXS_HAVE_CGNS=1)
  if(HXS_HDF5_INCLUDE_DIR AND HXS_HDF5_LIBRARY)
    target_include_directories(hxs_io PRIVATE ${HXS_HDF5_INCLUDE_DIR})
    target_link_libraries(hxs_io PRIVATE ${HXS_HDF5_LIBRARY})
    target_compile_definitions(hxs_io PRIVATE HXS_HAVE_HDF5=1)
  endif()
endif()
hxs_add_concept(hxs_quality quality DEPENDS hxs_core)
hxs_add_concept(hxs_structure structure DEPENDS hxs_core hxs_io)

# Round-2 folders join as they appear; each lists what it may use.
set(HXS_CONCEPT_TARGETS hxs_core hxs_io hxs_quality hxs_structure)
foreach(concept optimize param simplify align study)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concept}/CMakeLists.txt)
    add_subdirectory(${concept})
    list(APPEND HXS_CONCEPT_TARGETS hxs_${concept})
  endif()
endforeach()

add_library(hxs_impl INTERFACE)
target_link_libraries(hxs_impl INTERFACE ${HXS_CONCEPT_TARGETS})

# generate (TetGen AGPL-3, CGAL GPL-3) is deliberately not part of hxs_impl: it links only
# into libhexstruct_generate (capi/src/generate), so libhexstruct stays permissive.
if(HXS_HAVE_GENERATE)
  add_subdirectory(generate)
endif()

get_property(HXS_LAYERING GLOBAL PROPERTY HXS_LAYERING)
string(REPLACE ";" "|" HXS_LAYERING_ARG "${HXS_LAYERING}")
add_custom_target(hxs_check_layering ALL
  COMMAND ${CMAKE_COMMAND} -DIMPL_DIR=${CMAKE_CURRENT_SOURCE_DIR} "-DLAYERING=${HXS_LAYERING_ARG}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake
  COMMENT "Checking that impl/ folders include only what they depend on" VERBATIM)
add_dependencies(hxs_core hxs_check_layering)
