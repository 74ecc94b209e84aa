# Copyright (c) 2026 The Variational_implicit_3 developers.
# SPDX-License-Identifier: GPL-3.0-or-later
# Examples of the Variational_implicit_3 package, CGAL style: one program per source file. Built from
# the package's top level (target CGAL::Variational_implicit_3), or standalone against an installed
# package. Each program checks its own output and exits non-zero when the check fails; they run as
# ctest tests (label "examples").
cmake_minimum_required(VERSION 3.16)
project(Variational_implicit_3_Examples LANGUAGES CXX)

if(NOT TARGET CGAL::Variational_implicit_3)
  set(CMAKE_CXX_STANDARD 17)
  find_package(Variational_implicit_3 REQUIRED)
endif()

set(varimp_examples
  mesh_to_implicit_to_surface_mesh
  volume_mesh_of_converted_mesh
  csg_of_two_meshes
  morph_between_two_meshes
  scattered_point_interpolation)

foreach(example ${varimp_examples})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Variational_implicit_3)
  if(COMMAND add_test)
    add_test(NAME example_${example} COMMAND ${example})
    set_tests_properties(example_${example} PROPERTIES LABELS examples WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()
