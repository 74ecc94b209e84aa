# A user's project that finds the installed package and links its target, nothing else.
cmake_minimum_required(VERSION 3.16)
project(Variational_implicit_3_consumer LANGUAGES CXX)
find_package(Variational_implicit_3 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Variational_implicit_3)
