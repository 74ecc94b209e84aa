# The Python module's tests: pytest under the interpreter the module was built for, one ctest test a
# file (so that ctest -j runs them side by side), with the module, the tool and the shared meshes.
execute_process(COMMAND ${VARIMP_PYTHON_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
if(missing)
  message(FATAL_ERROR "The Python tests need pytest and NumPy for ${VARIMP_PYTHON_EXECUTABLE} "
                      "(Debian: python3-pytest python3-numpy), or -DVARIMP_BUILD_PYTHON=OFF")
endif()
get_filename_component(shared_meshes "${PROJECT_SOURCE_DIR}/../shared/meshes" ABSOLUTE)
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${VARIMP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR};VARIMP_TOOL=$<TARGET_FILE:varimp>;VARIMP_TEST_MESHES_DIR=${shared_meshes};PYTHONDONTWRITEBYTECODE=1")
endforeach()

# The installed module imports from the install prefix, outside the build tree.
set(prefix "${CMAKE_BINARY_DIR}/install-python-test")
add_test(NAME install.python_module
  COMMAND ${CMAKE_COMMAND} -E env bash -c
    "set -e; rm -rf '${prefix}'; '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${prefix}' >/dev/null; \
     cd /; PYTHONPATH='${prefix}/${VARIMP_PYTHON_INSTALL_DIR}' '${VARIMP_PYTHON_EXECUTABLE}' -c \
     'import variational_implicit as vi, sys; assert vi.__file__.startswith(sys.argv[1]), vi.__file__; print(vi.__file__)' '${prefix}'")
set_tests_properties(install.python_module PROPERTIES LABELS install)
