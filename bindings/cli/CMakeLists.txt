# SPDX-License-Identifier: BSD-3-Clause
# The `hexstruct` command. It links only the shared library and includes only hexstruct.h;
# with MPI (HXS_HAVE_MPI) the CLI alone also links MPI, for `mpirun -n K hexstruct study`
# (mpi_*.cpp), else local_*.cpp stands in.
file(GLOB HXS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(HXS_HAVE_MPI)
  list(FILTER HXS_CLI_SOURCES EXCLUDE REGEX "/local_[^/]*\\.cpp$")
else()
  list(FILTER HXS_CLI_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
endif()
add_executable(hexstruct_cli ${HXS_CLI_SOURCES})
set_target_properties(hexstruct_cli PROPERTIES OUTPUT_NAME hexstruct RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(hexstruct_cli PRIVATE hexstruct::hexstruct)
if(HXS_HAVE_MPI)
  target_link_libraries(hexstruct_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(hexstruct_cli PRIVATE HXS_CLI_HAVE_MPI=1)
endif()
if(TARGET hexstruct_generate)
  target_link_libraries(hexstruct_cli PRIVATE hexstruct::generate)
  target_compile_definitions(hexstruct_cli PRIVATE HXS_CLI_HAVE_GENERATE=1)
endif()
target_compile_options(hexstruct_cli PRIVATE -Wall -Wextra)
# Installed, it finds libhexstruct relative to itself ($ORIGIN/../lib), so an installed tree
# runs from any prefix without LD_LIBRARY_PATH.
file(RELATIVE_PATH HXS_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(hexstruct_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${HXS_BIN_TO_LIB}")
install(TARGETS hexstruct_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
