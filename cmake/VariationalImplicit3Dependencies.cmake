# Finds CGAL, Eigen, TBB and (optionally) OpenBLAS/LAPACKE, and defines
# varimp_link_dependencies(target) that attaches them to an INTERFACE target.
# Used both by the build tree and by the installed package configuration.

include(CMakeFindDependencyMacro)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

if(NOT DEFINED VARIMP_WITH_OPENBLAS)
  set(VARIMP_WITH_OPENBLAS ON)
endif()
set(VARIMP_HAS_OPENBLAS OFF)
if(VARIMP_WITH_OPENBLAS)
  find_library(VARIMP_OPENBLAS_LIBRARY NAMES openblas)
  find_library(VARIMP_LAPACKE_LIBRARY NAMES lapacke)
  find_path(VARIMP_LAPACKE_INCLUDE_DIR NAMES lapacke.h)
  if(VARIMP_OPENBLAS_LIBRARY AND VARIMP_LAPACKE_LIBRARY AND VARIMP_LAPACKE_INCLUDE_DIR)
    set(VARIMP_HAS_OPENBLAS ON)
  else()
    message(STATUS "Variational_implicit_3: OpenBLAS/LAPACKE not found; Eigen's own kernels are used")
  endif()
endif()

function(varimp_link_dependencies target)
  target_link_libraries(${target} INTERFACE CGAL::CGAL CGAL::Eigen3_support)
  if(TARGET CGAL::TBB_support)
    target_link_libraries(${target} INTERFACE CGAL::TBB_support)
  endif()
  if(VARIMP_HAS_OPENBLAS)
    # Users who link the package get Eigen's BLAS/LAPACKE back-ends without knowing about them.
    # The complex types keep LAPACKE from including C's <complex.h>, whose macro `I` breaks C++ code.
    target_compile_definitions(${target} INTERFACE EIGEN_USE_BLAS EIGEN_USE_LAPACKE
                                                   CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
                                                   "lapack_complex_float=std::complex<float>"
                                                   "lapack_complex_double=std::complex<double>")
    target_link_libraries(${target} INTERFACE ${VARIMP_LAPACKE_LIBRARY} ${VARIMP_OPENBLAS_LIBRARY})
  endif()
endfunction()
