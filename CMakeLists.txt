# Variational_implicit_3: polygonal meshes to variational implicit surfaces (Yngve & Turk 2002) on CGAL.
cmake_minimum_required(VERSION 3.16)
project(Variational_implicit_3 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VARIMP_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VARIMP_WITH_OPENBLAS "Route Eigen's dense products and factorizations through OpenBLAS/LAPACKE" ON)
option(VARIMP_BUILD_TOOLS "Build the varimp command-line tool" ON)
option(VARIMP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VARIMP_BUILD_EXAMPLES "Build the example programs" ON)
option(VARIMP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VARIMP_BUILD_FUZZERS "Build the libFuzzer harnesses of the file readers (fuzz/; needs clang)" OFF)

if(VARIMP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(VariationalImplicit3Dependencies)

# The package: header-only, with its dependencies carried to users through the target.
add_library(Variational_implicit_3 INTERFACE)
add_library(CGAL::Variational_implicit_3 ALIAS Variational_implicit_3)
target_include_directories(Variational_implicit_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Variational_implicit_3 INTERFACE cxx_std_17)
varimp_link_dependencies(Variational_implicit_3)

include(VariationalImplicit3Install)

if(VARIMP_BUILD_TOOLS)
  add_subdirectory(src/varimp)
endif()
if(VARIMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Variational_implicit_3)
endif()
if(VARIMP_BUILD_EXAMPLES AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/examples/Variational_implicit_3/CMakeLists.txt")
  add_subdirectory(examples/Variational_implicit_3)
endif()
if(VARIMP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(VARIMP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
