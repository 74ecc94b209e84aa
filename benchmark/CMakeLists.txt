# Google Benchmark programs: one executable per bench_*.cpp. Not run by the tests (timing is never
# asserted); run them by hand, see benchmark/README.md.
find_package(benchmark REQUIRED)
get_filename_component(VARIMP_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/meshes" ABSOLUTE)
file(GLOB varimp_benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${varimp_benchmarks})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE CGAL::Variational_implicit_3 benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE VARIMP_BENCH_MESHES_DIR="${VARIMP_SHARED_MESHES}")
endforeach()

# Peers built from this tree (run by benchmark/peers/*.py): CGAL's Poisson reconstruction.
add_executable(poisson_peer peers/poisson_peer.cpp)
target_link_libraries(poisson_peer PRIVATE CGAL::Variational_implicit_3)
