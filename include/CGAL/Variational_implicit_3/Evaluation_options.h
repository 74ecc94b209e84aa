// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How a Variational_implicit_function_3 evaluates: the error bound of its far-field evaluation and
// when that evaluation is used.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_EVALUATION_OPTIONS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_EVALUATION_OPTIONS_H

#include <algorithm>
#include <cstddef>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// Options of the evaluation of a `Variational_implicit_function_3`, with fluent setters.
///
/// The far field: an octree over the function's bounding sphere whose cells interpolate (tensor
/// Chebyshev polynomials) the part of the sum due to the centres outside the cell's neighbourhood;
/// a call adds the centres of its cell's neighbourhood directly. The estimated interpolation errors
/// stay within `error_bound()` (a fraction of the bounding-box diagonal). Building it costs about as
/// much as 0.35 to 0.9 million direct evaluations (1.4 s at 6,500 centres, 4.3 s at 15,000, 13 s
/// at 50,000 on two cores; 2-3 KB a centre), and a call then costs 0.6-1.6 us whatever the number
/// of centres. So a function of at least `far_field_min_centers()` centres counts its calls and builds
/// the far field at the `far_field_after()`-th, about the build's own cost: a short use never pays
/// for it, a long one (meshing: millions of calls) pays at most once more. A batch evaluation
/// (`Variational_implicit_function_3::evaluate()`) knows its size instead: it builds the far field
/// first when it has at least twice `far_field_after()` points (it then earns the build back: calls
/// are 2-17 times cheaper, more along the Morton curve the batch follows) and otherwise sums directly,
/// so the far field never makes a batch slower than direct sums by more than noise. `force_far_field()`
/// builds it at the first call. Gradients always sum directly. Functions of more than 500,000
/// centres always sum directly (their far field would take 1 GB or more).
class Evaluation_options
{
public:
  /// The bound on evaluation errors of values (default 1e-7 of the diagonal; 0: always sum directly).
  Evaluation_options& error_bound(double b) { bound_ = b; return *this; }
  /// Functions with fewer centres always sum directly (default 4000).
  Evaluation_options& far_field_min_centers(std::size_t n) { min_centers_ = n; return *this; }
  /// The far field is built at this call of a function (default 500,000).
  Evaluation_options& far_field_after(std::size_t calls) { after_ = calls; return *this; }
  /// Build the far field at the first call (if the size and the bound allow one).
  Evaluation_options& force_far_field(bool b) { force_ = b; return *this; }
  /// The lowest degree of the cells' interpolants (default 6, 2 to 16); large cells raise theirs
  /// until their estimated error is within the bound.
  Evaluation_options& order(int p) { order_ = p; return *this; }

  double error_bound() const { return bound_; }                       ///< see the setter
  std::size_t far_field_min_centers() const { return min_centers_; }  ///< see the setter
  std::size_t far_field_after() const { return after_; }              ///< see the setter
  bool force_far_field() const { return force_; }                     ///< see the setter
  int order() const { return order_; }                                ///< see the setter

private:
  double bound_ = 1e-7;
  std::size_t min_centers_ = 4000;
  std::size_t after_ = 500000;
  bool force_ = false;
  int order_ = 6;
};

/// \ingroup PkgVariationalImplicit3Ref
/// The evaluation a mesher needs at a facet distance of `relative_facet_distance` (a fraction of the
/// diagonal): the far field from the first call (meshing asks millions of values), its error bound a
/// 25th of the facet distance (never below the default 1e-7). A root of f then moves by at most
/// that much over the exact sum, 4% of what the facet distance allows, and the far field's build, half
/// of a mesh of a 6,500-centre model at 1e-7, costs half as much (benchmark/README.md).
inline Evaluation_options meshing_evaluation_options(double relative_facet_distance)
{
  const double bound = relative_facet_distance > 0 ? relative_facet_distance / 25 : 0.0;
  return Evaluation_options().force_far_field(true).error_bound((std::max)(bound, 1e-7));
}

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_EVALUATION_OPTIONS_H
