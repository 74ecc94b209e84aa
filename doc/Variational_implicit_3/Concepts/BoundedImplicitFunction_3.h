// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgVariationalImplicit3Concepts
\cgalConcept

An implicit function (negative inside, positive outside, zero on the surface) that knows a sphere
holding its zero set and points of its inside. This is what the meshers of the package need besides
values: the sphere bounds the meshing, and the inner points seed it in every part of the inside
(CGAL's meshers only find the parts of a surface their initial points touch). It refines CGAL's
`ImplicitFunction` concept of Surface_mesher (a callable `FT(Point_3)`).

\cgalRefines `ImplicitFunction` (Surface_mesher)

\cgalHasModel `CGAL::Variational_implicit_function_3`, `CGAL::Variational_implicit_3::Implicit_csg_3`,
`CGAL::Variational_implicit_3::Bounded_implicit_function_3`
*/
class BoundedImplicitFunction_3
{
public:
  /// A point type with `x()`, `y()`, `z()` and a constructor from three numbers.
  typedef unspecified_type Point_3;
  /// A sphere type with `center()` and `squared_radius()`.
  typedef unspecified_type Sphere_3;
  /// The number type of values, convertible to `double`.
  typedef unspecified_type FT;

  /// The value at `p`: negative inside. Must be thread-safe (meshers and parallel code call it
  /// concurrently) and cheap to call; the object must be cheap to copy (meshers copy it).
  FT operator()(const Point_3& p) const;

  /// A sphere holding the zero set.
  Sphere_3 bounding_sphere() const;

  /// Points where the function is negative, at least one in each connected part of the inside
  /// (a range of `Point_3`).
  unspecified_type inner_points() const;
};
