# SPDX-License-Identifier: BSD-3-Clause
# An outside Fortran project using an installed hexstruct through find_package (hexstruct::fortran).
cmake_minimum_required(VERSION 3.18)
project(hexstruct_fortran_consumer LANGUAGES Fortran)
find_package(hexstruct 0.2 REQUIRED COMPONENTS fortran)
if(NOT EXISTS ${HEXSTRUCT_FORTRAN_MODULE_DIR}/hexstruct.f90)
  message(FATAL_ERROR "no module source in ${HEXSTRUCT_FORTRAN_MODULE_DIR}")
endif()
add_executable(consumer_fortran consumer.f90)
target_link_libraries(consumer_fortran PRIVATE hexstruct::fortran)
