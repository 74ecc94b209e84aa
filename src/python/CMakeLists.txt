# The Python module `variational_implicit` (pybind11), built for Debian's interpreter: another python3
# may come first on PATH, and a module imports only into the interpreter it was built for.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs pybind11 and Python's headers (Debian: pybind11-dev python3-dev); "
                      "install them, or configure with -DVARIMP_BUILD_PYTHON=OFF")
endif()

# One translation unit per part: the fitter and the meshers are heavy, and two cores build two at once.
# NO_EXTRAS: no link-time optimization (a long serial link of CGAL code for no measured gain).
pybind11_add_module(variational_implicit NO_EXTRAS module.cpp function.cpp fit.cpp mesh.cpp)
target_link_libraries(variational_implicit PRIVATE CGAL::Variational_implicit_3)
target_include_directories(variational_implicit PRIVATE ${PROJECT_SOURCE_DIR}/src/common)
find_package(nlohmann_json 3.10 REQUIRED)  # the report's JSON, written by the tool's writer
target_link_libraries(variational_implicit PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(variational_implicit PRIVATE VARIMP_VERSION="${PROJECT_VERSION}")
set_target_properties(variational_implicit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# Installed where that interpreter looks under the install prefix: <prefix>/lib/python3.X/dist-packages
# (with the default prefix /usr/local, on Debian python3's sys.path).
set(VARIMP_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the Python module, relative to the install prefix")
install(TARGETS variational_implicit LIBRARY DESTINATION ${VARIMP_PYTHON_INSTALL_DIR})
set(VARIMP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
set(VARIMP_PYTHON_INSTALL_DIR ${VARIMP_PYTHON_INSTALL_DIR} PARENT_SCOPE)
