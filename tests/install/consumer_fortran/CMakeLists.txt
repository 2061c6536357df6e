# SPDX-License-Identifier: BSD-3-Clause
# An outside Fortran project using an installed hexstruct through find_package (hexstruct::fortran).
cmake_minimum_required(VERSION 3.18)
project(hexstruct_fortran_consumer LANGUAGES Fortran)
find_package(hexstruct 0.2 REQUIRED)
add_executable(consumer_fortran consumer.f90)
target_link_libraries(consumer_fortran PRIVATE hexstruct::fortran)
