# SPDX-License-Identifier: BSD-3-Clause
add_subdirectory(cli)
# Python: hexstruct.py and its generated ctypes layer, installed into
# <prefix>/<libdir>/python3/site-packages; with that directory on PYTHONPATH, `import hexstruct`
# finds libhexstruct two directories up.
set(HXS_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/site-packages CACHE STRING
  "Where cmake --install puts the Python binding, relative to the prefix")
install(FILES python/hexstruct.py python/hexstruct_capi.py DESTINATION ${HXS_PYTHON_INSTALL_DIR})
if(HXS_HAVE_FORTRAN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fortran/CMakeLists.txt)
  add_subdirectory(fortran)
endif()
