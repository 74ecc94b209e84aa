# One GoogleTest binary per area (CGAL translation units are heavy on 2 cores).
find_package(GTest REQUIRED)
include(GoogleTest)

# Real meshes live beside the checkout; suites fall back to procedural shapes without them.
get_filename_component(VARIMP_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes" ABSOLUTE)

function(varimp_test_suite name label)
  set(sources ${ARGN})
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE CGAL::Variational_implicit_3 GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VARIMP_TEST_MESHES_DIR="${VARIMP_SHARED_MESHES}"
    VARIMP_TOOL_PATH="$<$<TARGET_EXISTS:varimp>:$<TARGET_FILE:varimp>>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# area: the interpolant (functor, dense solver, .vif I/O)
varimp_test_suite(test_interpolant unit
  test_interpolant.cpp test_dense_solver.cpp test_iterative_solver.cpp test_vif_io.cpp test_far_field.cpp
  test_two_core_sum.cpp test_zero_set_grid_mesh.cpp)

# area: the mesh oracle (reading, distances, winding numbers)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_oracle.cpp)
  varimp_test_suite(test_oracle unit test_oracle.cpp test_mesh_file_errors.cpp)
endif()

# area: the fitting loop
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_fitting.cpp)
  varimp_test_suite(test_fitting fitting test_fitting.cpp test_stopping_rules.cpp)
endif()

# area: the varimp tool, driven as a user would (needs the tool)
if(TARGET varimp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_varimp_cli.cpp)
  varimp_test_suite(test_varimp_cli cli test_varimp_cli.cpp)
  add_dependencies(test_varimp_cli varimp)
  find_package(nlohmann_json 3.10 REQUIRED)  # to read the reports back
  target_link_libraries(test_varimp_cli PRIVATE nlohmann_json::nlohmann_json)
endif()

# The installed package works for a user's own CMake project: install into a scratch prefix, then
# configure, build and run a consumer that only calls find_package(Variational_implicit_3).
set(VARIMP_CONSUMER_DIR "${CMAKE_BINARY_DIR}/install-test")
add_test(NAME install.find_package_and_link
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "set -e; rm -rf '${VARIMP_CONSUMER_DIR}'; \
     '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${VARIMP_CONSUMER_DIR}/prefix' >/dev/null; \
     '${CMAKE_COMMAND}' -S '${PROJECT_SOURCE_DIR}/test/install_consumer' -B '${VARIMP_CONSUMER_DIR}/build' \
       -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH='${VARIMP_CONSUMER_DIR}/prefix' >/dev/null; \
     '${CMAKE_COMMAND}' --build '${VARIMP_CONSUMER_DIR}/build' >/dev/null; \
     '${VARIMP_CONSUMER_DIR}/build/consumer'")
set_tests_properties(install.find_package_and_link PROPERTIES LABELS install)

# The headers include only what the overview of the parts allows and none is too long
# (cmake/check_layout.cmake), and the check fails on a tree that breaks it.
add_test(NAME layout.headers_follow_the_parts
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layout.cmake)
add_test(NAME layout.check_rejects_forbidden_includes_and_long_headers
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/layout-check-test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layout_check_rejects.cmake)
set_tests_properties(layout.headers_follow_the_parts layout.check_rejects_forbidden_includes_and_long_headers PROPERTIES LABELS layout)

# A kernel without a square root (Epeck) is refused at compile time with a message that says why.
add_test(NAME compile.refuses_exact_constructions_kernel
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -I${EIGEN3_INCLUDE_DIR}
          ${PROJECT_SOURCE_DIR}/test/install_consumer/refuses_exact_kernel.cpp)
set_tests_properties(compile.refuses_exact_constructions_kernel PROPERTIES
  LABELS compile PASS_REGULAR_EXPRESSION "needs a kernel whose number type has a square root")

# area: into CGAL workflows (meshers incl. Mesh_3, CSG, morph; the one test binary that compiles Mesh_3)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_workflows.cpp)
  varimp_test_suite(test_workflows workflows test_workflows.cpp)
endif()
if(TARGET varimp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_workflows_cli.cpp)
  varimp_test_suite(test_workflows_cli cli test_workflows_cli.cpp)
  add_dependencies(test_workflows_cli varimp)
  find_package(nlohmann_json 3.10 REQUIRED)  # to read the reports back
  target_link_libraries(test_workflows_cli PRIVATE nlohmann_json::nlohmann_json)
  find_package(PNG QUIET)
  if(TARGET PNG::PNG)  # to read back what varimp render and fit --montage draw
    target_link_libraries(test_workflows_cli PRIVATE PNG::PNG)
    target_compile_definitions(test_workflows_cli PRIVATE VARIMP_TEST_HAVE_PNG)
  endif()
endif()
