// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERPOLATION_REPORT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERPOLATION_REPORT_H

#include <cstddef>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// What interpolating scattered constraints did.
struct Interpolation_report
{
  std::size_t input_points = 0;       ///< constraints given
  std::size_t merged_duplicates = 0;  ///< constraints dropped as exact duplicates (same point, same value)
  /// Constraints merged into a point closer than 1e-5 of the bounding box's diagonal (which then
  /// takes the mean of their values: systems with closer points cannot be solved in double precision).
  std::size_t merged_near_duplicates = 0;
  std::size_t centers = 0;            ///< centres of the result
  /// max |value − f(point)| over the constraints given (merged ones included), in the user's units
  double max_residual = 0;
  std::size_t refinement_steps = 0;   ///< steps of iterative refinement after the dense factorization
  std::size_t solver_iterations = 0;  ///< conjugate-gradient iterations (above the dense limit, 16,000 points; else 0)
  bool lu_fallback = false;           ///< the Cholesky factorization broke down and an LU was used
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERPOLATION_REPORT_H
