// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How a Variational_implicit_function_3 evaluates: the error bound of its far-field (treecode)
// evaluation and when that evaluation is used.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_EVALUATION_OPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_EVALUATION_OPTIONS_H

#include <cstddef>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// Options of the evaluation of a `Variational_implicit_function_3`, with fluent setters.
///
/// Far clusters of centres may be summed through a truncated expansion (a treecode) instead of
/// directly. The expansion's estimated error, summed over the clusters a call uses, stays within
/// `error_bound()` (a fraction of the bounding-box diagonal for values; an absolute bound for
/// gradients, whose length is about 1 near the surface). The hierarchy is built on the first call
/// that needs it, and used only if the function has at least `far_field_min_centers()` centres and
/// the hierarchy predicts, on sample points, that it does less than 70% of direct summation's work
/// (unless `force_far_field()`): with the large, cancelling weights of fitted models, a tight
/// bound often leaves most centres near, and direct summation with SIMD is then faster.
class Evaluation_options
{
public:
  /// The bound on evaluation errors (default 1e-7 of the diagonal; 0: always sum directly).
  Evaluation_options& error_bound(double b) { bound_ = b; return *this; }
  /// Functions with fewer centres always sum directly (default 20000).
  Evaluation_options& far_field_min_centers(std::size_t n) { min_centers_ = n; return *this; }
  /// Use the far field whenever the size allows, even where it is predicted slower (tests, benchmarks).
  Evaluation_options& force_far_field(bool b) { force_ = b; return *this; }
  /// The degree of the expansion (default 10, at most 16).
  Evaluation_options& order(int p) { order_ = p; return *this; }

  double error_bound() const { return bound_; }                       ///< see the setter
  std::size_t far_field_min_centers() const { return min_centers_; }  ///< see the setter
  bool force_far_field() const { return force_; }                     ///< see the setter
  int order() const { return order_; }                                ///< see the setter

private:
  double bound_ = 1e-7;
  std::size_t min_centers_ = 20000;
  bool force_ = false;
  int order_ = 10;
};

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_EVALUATION_OPTIONS_H
