// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Points of a function's zero set found along segments and lines, and the bound they give on a
// point's distance to the zero set. `F` is the loop's Current_function or any functor with
// `double value(const Vec3&)` and `Value_and_gradient operator()(const Vec3&)`.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_DISTANCE_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_DISTANCE_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// A zero-set point on the segment [a, b], whose ends f separates, to within `precision`: bisection,
/// a point of the zero set whatever f does along the segment (linear interpolation or Newton steps
/// can land off it).
template <class F>
Vec3 bisect(const F& f, Vec3 a, Vec3 b, double precision)
{
  const bool a_negative = f.value(a) < 0;
  while(squared_distance(a, b) > precision * precision) {
    const Vec3 mid{{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}};
    ((f.value(mid) < 0) == a_negative ? a : b) = mid;
  }
  return {{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}};
}

/// An upper bound of the distance from `p` to f's zero set, from a point of it nearer than `reach`:
/// marching from p towards decreasing |f|, along -sign(f) grad f and along -sign(f) `normal` (the
/// input's outward normal), in eighths of `reach`, the first sign change of f, bisected to
/// `precision`. A zero where |grad f| < `crossing_gradient` does not count: there f barely crosses,
/// as where the two sheets of a thin wall are about to merge into a hole through it, and the zero's
/// distance says nothing of the wall. The smaller of the two lines' distances (plus half the
/// precision); infinity if neither finds a zero that counts.
///
/// The fit's measurement uses it where f is flat: there the first-order distance |f| / |grad f|
/// overstates (two close zeros of f across a thin part flatten it between them), and the loop
/// would chase the overstatement.
template <class F>
double zero_set_distance_bound(const F& f, const Vec3& p, const Vec3& normal, double reach, double precision, double crossing_gradient)
{
  const Value_and_gradient g = f(p);
  const double s = g.value > 0 ? -1.0 : 1.0, gn = g.gradient_norm();
  double bound = std::numeric_limits<double>::infinity();
  if(!(gn > 0) || !(reach > 0)) return bound;
  const Vec3 directions[2] = {{{s * g.gx / gn, s * g.gy / gn, s * g.gz / gn}}, {{s * normal[0], s * normal[1], s * normal[2]}}};
  for(const Vec3& d : directions) {
    Vec3 previous = p;
    for(int k = 1; k <= 8; ++k) {
      const Vec3 q = add_scaled(p, reach * k / 8, d);
      if((f.value(q) < 0) != (g.value < 0)) {
        const Vec3 zero = bisect(f, previous, q, precision);
        const Value_and_gradient gz = f(zero);
        if(gz.gradient_norm() >= crossing_gradient)
          bound = (std::min)(bound, std::sqrt(squared_distance(p, zero)) + precision / 2);
        break;
      }
      previous = q;
    }
  }
  return bound;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_DISTANCE_H
