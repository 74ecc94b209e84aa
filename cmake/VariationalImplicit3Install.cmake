# Installs the headers and an exported target, so that a user's project can write
#   find_package(Variational_implicit_3 REQUIRED)
#   target_link_libraries(app PRIVATE CGAL::Variational_implicit_3)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VARIMP_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Variational_implicit_3")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Variational_implicit_3 EXPORT Variational_implicit_3Targets)
install(EXPORT Variational_implicit_3Targets NAMESPACE CGAL:: DESTINATION ${VARIMP_CMAKE_DIR}
        FILE Variational_implicit_3Targets.cmake)
configure_package_config_file(cmake/Variational_implicit_3Config.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/Variational_implicit_3Config.cmake"
  INSTALL_DESTINATION ${VARIMP_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/Variational_implicit_3ConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/Variational_implicit_3Config.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/Variational_implicit_3ConfigVersion.cmake"
              cmake/VariationalImplicit3Dependencies.cmake
        DESTINATION ${VARIMP_CMAKE_DIR})
