# The varimp tool: one translation unit per command, so that a change rebuilds only its command.
file(GLOB varimp_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(varimp main.cpp ${varimp_commands})
target_link_libraries(varimp PRIVATE CGAL::Variational_implicit_3)
target_include_directories(varimp PRIVATE ${PROJECT_SOURCE_DIR}/src/common)  # shared with the Python module
find_package(nlohmann_json 3.10 REQUIRED)  # Debian's nlohmann-json3-dev: the reports' JSON
target_link_libraries(varimp PRIVATE nlohmann_json::nlohmann_json)
find_package(PNG QUIET)
if(TARGET PNG::PNG)
  target_link_libraries(varimp PRIVATE PNG::PNG)
  target_compile_definitions(varimp PRIVATE VARIMP_HAVE_PNG)
endif()
install(TARGETS varimp)
