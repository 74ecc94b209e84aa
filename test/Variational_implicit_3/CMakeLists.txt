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
  test_interpolant.cpp test_dense_solver.cpp test_vif_io.cpp)

# area: the mesh oracle (reading, distances, winding numbers)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_oracle.cpp)
  varimp_test_suite(test_oracle unit test_oracle.cpp)
endif()

# area: the fitting loop
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_fitting.cpp)
  varimp_test_suite(test_fitting fitting test_fitting.cpp)
endif()

# area: the varimp tool, driven as a user would (needs the tool)
if(TARGET varimp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_varimp_cli.cpp)
  varimp_test_suite(test_varimp_cli cli test_varimp_cli.cpp)
  add_dependencies(test_varimp_cli varimp)
endif()
