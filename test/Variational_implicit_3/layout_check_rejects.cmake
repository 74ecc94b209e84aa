# The layout check must fail on a copy of the package's headers where the oracle includes the
# fitting loop, an interpolant header includes the oracle, a common header includes a file of src/
# by quotes, and the fitting loop has grown past 400 lines, and name each of them.
# Run as cmake -DROOT=<source tree> -DWORK=<scratch dir> -P layout_check_rejects.cmake
file(REMOVE_RECURSE "${WORK}")
file(COPY "${ROOT}/include" DESTINATION "${WORK}")
set(internal "${WORK}/include/CGAL/Variational_implicit_3/internal")
file(APPEND "${internal}/Oracle/Closest_point_tree.h" "#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_loop.h>\n")
file(APPEND "${internal}/Interpolant/Cubic_rbf_solver.h" "#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>\n")
file(APPEND "${internal}/parallel.h" "#include \"../../../../src/common/json.h\"\n")
string(REPEAT "// a line\n" 400 padding)
file(APPEND "${internal}/Fitting/Fitting_loop.h" "${padding}")
execute_process(COMMAND "${CMAKE_COMMAND}" -DROOT=${WORK} -P "${ROOT}/cmake/check_layout.cmake"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed a tree with forbidden includes:\n${out}${err}")
endif()
foreach(edge "Oracle/Closest_point_tree.h (Oracle) -> Variational_implicit_3/internal/Fitting/Fitting_loop.h (Fitting)"
             "Interpolant/Cubic_rbf_solver.h (Interpolant) -> Variational_implicit_3/Mesh_oracle_3.h (public_oracle)"
             "internal/parallel.h -> \"../../../../src/common/json.h\""
             "Variational_implicit_3/internal/Fitting/Fitting_loop.h: ")
  string(FIND "${err}" "${edge}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check did not name the edge '${edge}':\n${err}")
  endif()
endforeach()
message(STATUS "the layout check rejects forbidden edges and long headers, and names them")
