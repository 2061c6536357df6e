# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(cli)
if(HXS_HAVE_FORTRAN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fortran/CMakeLists.txt)
  add_subdirectory(fortran)
endif()
