# SPDX-License-Identifier: BSD-3-Clause
# An outside project using an installed hexstruct through find_package.
cmake_minimum_required(VERSION 3.18)
project(hexstruct_consumer LANGUAGES C)
find_package(hexstruct 0.2 REQUIRED)
add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE hexstruct::hexstruct)
