# SPDX-License-Identifier: BSD-3-Clause
# libhexstruct: the C ABI. Only hxs_* symbols are exported (hidden visibility plus a version
# script); hxs_impl and every third-party library are linked privately.
include(GenerateExportHeader)
include(CMakePackageConfigHelpers)

file(GLOB HXS_CAPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hexstruct SHARED ${HXS_CAPI_SOURCES})
add_library(hexstruct::hexstruct ALIAS hexstruct)
set(HXS_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/include)
generate_export_header(hexstruct BASE_NAME hexstruct EXPORT_MACRO_NAME HXS_API
  EXPORT_FILE_NAME ${HXS_GENERATED_INCLUDE}/hexstruct/hexstruct_export.h)
configure_file(cmake/hexstruct_version.h.in ${HXS_GENERATED_INCLUDE}/hexstruct/hexstruct_version.h @ONLY)
target_include_directories(hexstruct PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${HXS_GENERATED_INCLUDE}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hexstruct PRIVATE hxs_impl)
target_compile_options(hexstruct PRIVATE -Wall -Wextra)
set_target_properties(hexstruct PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/hexstruct.map)
target_link_options(hexstruct PRIVATE "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/hexstruct.map")
# clang leaves its sanitizer runtimes to the executable, so the fuzz build's library has them undefined.
if(NOT HXS_BUILD_FUZZ)
  target_link_options(hexstruct PRIVATE "-Wl,--no-undefined")
endif()

install(TARGETS hexstruct EXPORT hexstructTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/hexstruct DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${HXS_GENERATED_INCLUDE}/hexstruct/hexstruct_export.h
  ${HXS_GENERATED_INCLUDE}/hexstruct/hexstruct_version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexstruct)
install(EXPORT hexstructTargets NAMESPACE hexstruct:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexstruct)
configure_package_config_file(cmake/hexstruct-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hexstruct-config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexstruct)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexstruct-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexstruct-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/hexstruct-config-version.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexstruct)
# Relocatable: the prefix is found relative to the .pc file, so `cmake --install --prefix` works.
file(RELATIVE_PATH HXS_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
# With the Fortran module built, hexstruct.pc names it too (pkg-config --variable=fortran_libs
# hexstruct); hexstruct-fortran.pc gives the same as --cflags/--libs.
set(HXS_PC_FORTRAN_VARIABLES "")
if(HXS_HAVE_FORTRAN)
  set(HXS_PC_FORTRAN_VARIABLES "fortran_moduledir=\${includedir}/hexstruct/fortran\nfortran_libs=-L\${libdir} -lhexstruct_fortran -lhexstruct\n\n")
endif()
configure_file(cmake/hexstruct.pc.in ${CMAKE_CURRENT_BINARY_DIR}/hexstruct.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexstruct.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# libhexstruct_generate: the sweep hex-mesher with its own header (hexstruct/generate.h). It
# links TetGen (AGPL-3) and CGAL (GPL-3) through hxs_generate, privately, and talks to
# libhexstruct only through hexstruct.h.
if(HXS_HAVE_GENERATE)
  file(GLOB HXS_CAPI_GENERATE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/generate/*.cpp)
  add_library(hexstruct_generate SHARED ${HXS_CAPI_GENERATE_SOURCES})
  add_library(hexstruct::generate ALIAS hexstruct_generate)
  generate_export_header(hexstruct_generate BASE_NAME hexstruct_generate EXPORT_MACRO_NAME HXS_GENERATE_API
    EXPORT_FILE_NAME ${HXS_GENERATED_INCLUDE}/hexstruct/hexstruct_generate_export.h)
  target_include_directories(hexstruct_generate PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${HXS_GENERATED_INCLUDE}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(hexstruct_generate PUBLIC hexstruct PRIVATE hxs_generate)
  target_compile_options(hexstruct_generate PRIVATE -Wall -Wextra)
  set_target_properties(hexstruct_generate PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/hexstruct_generate.map)
  target_link_options(hexstruct_generate PRIVATE
    "-Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/hexstruct_generate.map" "-Wl,--no-undefined")
  install(TARGETS hexstruct_generate EXPORT hexstructTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${HXS_GENERATED_INCLUDE}/hexstruct/hexstruct_generate_export.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexstruct)
endif()
