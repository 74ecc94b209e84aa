// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which of the input's triangles bound the solid, before a fit samples them: the inside (winding
// number, as the oracle decides) on one side and the outside on the other.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SEPARATING_TRIANGLES_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SEPARATING_TRIANGLES_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Per triangle of `oracle`, 1 if it bounds the solid, tested just off its centroid (at most
/// `max_offset` off it). `points` are the oracle's points scaled to a unit diagonal, which `user`
/// maps back to its `Point_3`. A sheet inside a self-intersecting or overlapping input (the lid of a
/// teapot pushed into its body, a leg through a torso) has the inside on both sides: a zero set
/// there would be a bubble or a wall inside the solid, which the sign checks then fight, so such
/// sheets get no constraints and are not measured (and `varimp compare` judges their union).
template <class Oracle, class To_user>
std::vector<char> separating_triangles(const Oracle& oracle, const std::vector<Vec3>& points, const To_user& user, double max_offset)
{
  typedef typename Oracle::Point_3 Point_3;
  const auto& tris = oracle.triangles();
  const auto& signs = oracle.triangle_signs();
  std::vector<Point_3> q;
  q.reserve(2 * tris.size());
  for(std::size_t t = 0; t < tris.size(); ++t) {
    const Vec3 &a = points[tris[t][0]], &b = points[tris[t][1]], &p = points[tris[t][2]];
    Vec3 n = cross(sub(b, a), sub(p, a));
    const double len = norm(n);
    // Well inside the wall it tests: far below the triangle's size and the tolerance.
    const double eps = (std::max)(1e-9, (std::min)(max_offset, 0.1 * std::sqrt(0.5 * len)));
    for(double& x : n) x *= (len > 0 ? double(signs[t]) / len : 0.0);
    const Vec3 centre{{(a[0] + b[0] + p[0]) / 3, (a[1] + b[1] + p[1]) / 3, (a[2] + b[2] + p[2]) / 3}};
    q.push_back(user(add_scaled(centre, eps, n)));
    q.push_back(user(add_scaled(centre, -eps, n)));
  }
  const auto inside = oracle.are_inside(q);
  std::vector<char> separating(tris.size());
  for(std::size_t t = 0; t < tris.size(); ++t) separating[t] = char(inside[2 * t] != inside[2 * t + 1]);
  return separating;
}

/// The largest offset of the test at a fit's tolerance (a fraction of the diagonal): a twentieth.
inline double separating_test_offset(double tolerance) { return 0.05 * tolerance; }

/// The fit's.
template <class Oracle>
std::vector<char> separating_triangles(const Fitting_context<Oracle>& c)
{
  return separating_triangles(c.oracle, c.points, [&c](const Vec3& u) { return c.user(u); }, separating_test_offset(c.tol));
}

/// A closed shell of the input most of whose faces have the inside on both sides (say, a shell
/// inside a solid that the orientation handling did not make a cavity) bounds nothing: the fit
/// drops it, and says so in the report's warnings.
template <class Oracle>
void warn_of_shells_bounding_nothing(const Fitting_context<Oracle>& c, const std::vector<char>& separating)
{
  const auto& parts = c.oracle.parts();
  std::vector<std::size_t> separating_faces(parts.size(), 0);
  for(std::size_t t = 0; t < separating.size(); ++t) separating_faces[c.oracle.part(t)] += separating[t] ? 1 : 0;
  for(std::size_t p = 0; p < parts.size(); ++p)
    if(parts[p].closed && 2 * separating_faces[p] < parts[p].faces) {
      std::ostringstream s;
      s << "closed shell " << p << " (" << parts[p].faces << " faces, " << parts[p].reason << ") has the inside on both sides of "
        << parts[p].faces - separating_faces[p] << " of its faces: it bounds nothing and is not followed";
      c.report.warnings.push_back(s.str());
    }
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_SEPARATING_TRIANGLES_H
