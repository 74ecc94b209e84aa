// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Constructive solid geometry and morphing of implicit functions: union, intersection and
// difference (min / max), a smooth blend with a radius, and the morph (1 - t) f_A + t f_B. Each
// result models BoundedImplicitFunction_3 (value, bounding sphere, inner points), so results compose
// and go straight to the meshers of mesh_implicit.h.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_IMPLICIT_CSG_H
#define CGAL_VARIATIONAL_IMPLICIT_3_IMPLICIT_CSG_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Variational_implicit_3/exceptions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

namespace internal {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Csg_kernel;

template <class F>
Csg_kernel::Sphere_3 to_sphere(const F& f)
{
  const auto s = f.bounding_sphere();
  const auto c = s.center();
  return Csg_kernel::Sphere_3(Csg_kernel::Point_3(CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())),
                              CGAL::to_double(s.squared_radius()));
}

// The smallest sphere holding both.
inline Csg_kernel::Sphere_3 enclosing(const Csg_kernel::Sphere_3& a, const Csg_kernel::Sphere_3& b)
{
  const double ra = std::sqrt(a.squared_radius()), rb = std::sqrt(b.squared_radius());
  const Csg_kernel::Vector_3 d = b.center() - a.center();
  const double l = std::sqrt(d.squared_length());
  if(l + rb <= ra) return a;
  if(l + ra <= rb) return b;
  const double r = (l + ra + rb) / 2;
  const Csg_kernel::Point_3 c = a.center() + ((r - ra) / l) * d;
  return Csg_kernel::Sphere_3(c, r * r);
}

inline Csg_kernel::Sphere_3 grown(const Csg_kernel::Sphere_3& s, double by)
{
  const double r = std::sqrt(s.squared_radius()) + by;
  return Csg_kernel::Sphere_3(s.center(), r * r);
}

// Points with f < 0: the candidates that pass, plus one point (the lowest value) per connected
// region of negative samples on an n^3 grid over the sphere, so that parts no candidate reaches
// (pieces of an intersection, say) are seeded too. Parts thinner than the grid step may be missed.
template <class F>
std::vector<Csg_kernel::Point_3> find_inner_points(const F& f, const Csg_kernel::Sphere_3& sphere,
                                                   const std::vector<Csg_kernel::Point_3>& candidates, int n = 32)
{
  typedef Csg_kernel::Point_3 Point_3;
  std::vector<Point_3> result;
  for(const Point_3& p : candidates)
    if(f(p) < 0) result.push_back(p);
  const double r = std::sqrt(sphere.squared_radius());
  const Point_3 c = sphere.center();
  const double h = 2 * r / n;
  auto at = [&](int i, int j, int k) {
    return Point_3(c.x() - r + (i + 0.5) * h, c.y() - r + (j + 0.5) * h, c.z() - r + (k + 0.5) * h);
  };
  std::vector<double> v(std::size_t(n) * n * n);
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      for(int k = 0; k < n; ++k) v[(std::size_t(i) * n + j) * n + k] = CGAL::to_double(f(at(i, j, k)));
  std::vector<char> seen(v.size(), 0);
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < v.size(); ++s) {
    if(seen[s] || !(v[s] < 0)) continue;
    std::size_t best = s;
    stack.assign(1, s);
    seen[s] = 1;
    while(!stack.empty()) {
      const std::size_t q = stack.back();
      stack.pop_back();
      if(v[q] < v[best]) best = q;
      const int i = int(q / (std::size_t(n) * n)), j = int((q / n) % n), k = int(q % n);
      const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for(const auto& m : nb) {
        if(m[0] < 0 || m[1] < 0 || m[2] < 0 || m[0] >= n || m[1] >= n || m[2] >= n) continue;
        const std::size_t id = (std::size_t(m[0]) * n + m[1]) * n + m[2];
        if(!seen[id] && v[id] < 0) { seen[id] = 1; stack.push_back(id); }
      }
    }
    result.push_back(at(int(best / (std::size_t(n) * n)), int((best / n) % n), int(best % n)));
  }
  return result;
}

template <class F>
std::vector<Csg_kernel::Point_3> inner_points_of(const F& f)
{
  std::vector<Csg_kernel::Point_3> result;
  for(const auto& p : f.inner_points())
    result.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  return result;
}

template <class A, class B>
std::vector<Csg_kernel::Point_3> both_inner_points(const A& a, const B& b)
{
  std::vector<Csg_kernel::Point_3> r = inner_points_of(a), s = inner_points_of(b);
  r.insert(r.end(), s.begin(), s.end());
  return r;
}

} // namespace internal

/// \ingroup PkgVariationalImplicit3Ref
/// The operations of `Implicit_csg_3`.
enum class Csg_operation
{
  union_,        ///< min(f_A, f_B): inside either
  intersection,  ///< max(f_A, f_B): inside both
  difference,    ///< max(f_A, -f_B): inside A and outside B
  blend,         ///< smooth union with a blending radius r: min(f_A, f_B) - h^2 r / 4, h = max(r - |f_A - f_B|, 0) / r
  morph          ///< (1 - t) f_A + t f_B
};

/// \ingroup PkgVariationalImplicit3Ref
/// A combination of two implicit functions (negative inside), itself a model of
/// `BoundedImplicitFunction_3`: union, intersection, difference, smooth blend or morph. The operands
/// are kept by value (cheap for `Variational_implicit_function_3`, whose data is shared), so that
/// results compose: `make_implicit_difference(make_implicit_union(a, b), c)`. Evaluation is
/// thread-safe when the operands' is; copies are cheap (the data is shared).
///
/// The bounding sphere holds the result's zero set: both operands' spheres for union, blend (grown by
/// the radius) and morph; the smaller sphere for intersection; A's for difference. The inner points
/// are the operands' inner points where the result is negative, plus one point per connected region of
/// negative samples on a 32^3 grid over the sphere (found once, at construction), so that every part
/// bigger than the grid step is seeded.
///
/// \tparam FA, FB models of `BoundedImplicitFunction_3`
template <class FA, class FB>
class Implicit_csg_3
{
public:
  typedef internal::Csg_kernel Geom_traits; ///< the kernel of points and spheres
  typedef double FT;                        ///< number type of values
  typedef Geom_traits::Point_3 Point_3;     ///< point type
  typedef Geom_traits::Sphere_3 Sphere_3;   ///< sphere type

  /// The combination `op` of `a` and `b`; `parameter` is the blend radius (`blend`, > 0) or the
  /// morph's t (`morph`, usually in [0, 1]); other operations ignore it.
  /// \throws Invalid_input_error for a non-positive or non-finite blend radius or a non-finite t
  Implicit_csg_3(Csg_operation op, const FA& a, const FB& b, double parameter = 0)
    : d_(std::make_shared<Data>(op, a, b, parameter))
  {
    if(op == Csg_operation::blend && !(parameter > 0 && std::isfinite(parameter)))
      throw Invalid_input_error("the blend radius must be positive");
    if(op == Csg_operation::morph && !std::isfinite(parameter)) throw Invalid_input_error("the morph parameter must be finite");
    const Sphere_3 sa = internal::to_sphere(a), sb = internal::to_sphere(b);
    switch(op) {
      case Csg_operation::union_: d_->sphere = internal::enclosing(sa, sb); break;
      case Csg_operation::blend: d_->sphere = internal::grown(internal::enclosing(sa, sb), parameter); break;
      case Csg_operation::morph: d_->sphere = internal::enclosing(sa, sb); break;
      case Csg_operation::intersection: d_->sphere = sa.squared_radius() <= sb.squared_radius() ? sa : sb; break;
      case Csg_operation::difference: d_->sphere = sa; break;
    }
    d_->inner = internal::find_inner_points(*this, d_->sphere, internal::both_inner_points(a, b));
  }

  /// The value at `p`.
  FT operator()(const Point_3& p) const
  {
    const Data& d = *d_;
    const double fa = CGAL::to_double(d.a(convert<FA>(p))), fb = CGAL::to_double(d.b(convert<FB>(p)));
    switch(d.op) {
      case Csg_operation::union_: return (std::min)(fa, fb);
      case Csg_operation::intersection: return (std::max)(fa, fb);
      case Csg_operation::difference: return (std::max)(fa, -fb);
      case Csg_operation::blend: {
        const double r = d.parameter, h = (std::max)(r - std::abs(fa - fb), 0.0) / r;
        return (std::min)(fa, fb) - h * h * r / 4;
      }
      case Csg_operation::morph: return (1 - d.parameter) * fa + d.parameter * fb;
    }
    return fa;
  }

  /// A sphere holding the zero set (see the class description).
  Sphere_3 bounding_sphere() const { return d_->sphere; }
  /// Points with f < 0, at least one in each part of the inside bigger than the grid step.
  const std::vector<Point_3>& inner_points() const { return d_->inner; }
  /// The operation.
  Csg_operation operation() const { return d_->op; }
  /// The blend radius or morph parameter.
  double parameter() const { return d_->parameter; }
  /// The first operand.
  const FA& first() const { return d_->a; }
  /// The second operand.
  const FB& second() const { return d_->b; }

private:
  template <class F>
  static typename F::Point_3 convert(const Point_3& p)
  {
    return typename F::Point_3(p.x(), p.y(), p.z());
  }

  struct Data
  {
    Data(Csg_operation o, const FA& fa, const FB& fb, double t) : op(o), a(fa), b(fb), parameter(t) {}
    Csg_operation op;
    FA a;
    FB b;
    double parameter;
    Sphere_3 sphere;
    std::vector<Point_3> inner;
  };
  std::shared_ptr<Data> d_;
};

/// \ingroup PkgVariationalImplicit3Ref
/// Inside either: min(f_A, f_B).
template <class FA, class FB>
Implicit_csg_3<FA, FB> make_implicit_union(const FA& a, const FB& b)
{
  return Implicit_csg_3<FA, FB>(Csg_operation::union_, a, b);
}

/// \ingroup PkgVariationalImplicit3Ref
/// Inside both: max(f_A, f_B).
template <class FA, class FB>
Implicit_csg_3<FA, FB> make_implicit_intersection(const FA& a, const FB& b)
{
  return Implicit_csg_3<FA, FB>(Csg_operation::intersection, a, b);
}

/// \ingroup PkgVariationalImplicit3Ref
/// Inside A and outside B: max(f_A, -f_B).
template <class FA, class FB>
Implicit_csg_3<FA, FB> make_implicit_difference(const FA& a, const FB& b)
{
  return Implicit_csg_3<FA, FB>(Csg_operation::difference, a, b);
}

/// \ingroup PkgVariationalImplicit3Ref
/// A smooth union that rounds the crease where the surfaces meet within about `radius` (in the
/// functions' units; the functions should be close to signed distances, as fitted ones are).
/// \throws Invalid_input_error if `radius` is not positive
template <class FA, class FB>
Implicit_csg_3<FA, FB> make_implicit_blend(const FA& a, const FB& b, double radius)
{
  return Implicit_csg_3<FA, FB>(Csg_operation::blend, a, b, radius);
}

/// \ingroup PkgVariationalImplicit3Ref
/// The morph (1 - t) f_A + t f_B: A at t = 0, B at t = 1.
/// \throws Invalid_input_error if `t` is not finite
template <class FA, class FB>
Implicit_csg_3<FA, FB> make_implicit_morph(const FA& a, const FB& b, double t)
{
  return Implicit_csg_3<FA, FB>(Csg_operation::morph, a, b, t);
}

/// \ingroup PkgVariationalImplicit3Ref
/// Any callable `FT(Point_3)` (negative inside) with a bounding sphere, made a model of
/// `BoundedImplicitFunction_3`: analytic shapes for CSG with fitted ones. Inner points are those
/// given where f < 0, plus those a 32^3 grid over the sphere finds (see `Implicit_csg_3`).
/// \tparam Function callable with Epick's `Point_3`
template <class Function>
class Bounded_implicit_function_3
{
public:
  typedef internal::Csg_kernel Geom_traits; ///< the kernel
  typedef double FT;                        ///< number type of values
  typedef Geom_traits::Point_3 Point_3;     ///< point type
  typedef Geom_traits::Sphere_3 Sphere_3;   ///< sphere type

  /// `f` within `sphere`, with optional known inner points.
  Bounded_implicit_function_3(Function f, const Sphere_3& sphere, const std::vector<Point_3>& inner = {})
    : f_(std::move(f)), sphere_(sphere)
  {
    if(!(sphere.squared_radius() > 0)) throw Invalid_input_error("the bounding sphere's radius must be positive");
    inner_ = std::make_shared<const std::vector<Point_3>>(internal::find_inner_points(f_, sphere_, inner));
  }
  /// The value at `p`.
  FT operator()(const Point_3& p) const { return CGAL::to_double(f_(p)); }
  /// The sphere given.
  Sphere_3 bounding_sphere() const { return sphere_; }
  /// Points with f < 0.
  const std::vector<Point_3>& inner_points() const { return *inner_; }

private:
  Function f_;
  Sphere_3 sphere_;
  std::shared_ptr<const std::vector<Point_3>> inner_;
};

/// \ingroup PkgVariationalImplicit3Ref
/// `Bounded_implicit_function_3` from a callable and a sphere.
template <class Function>
Bounded_implicit_function_3<Function> make_bounded_implicit(const Function& f, const internal::Csg_kernel::Sphere_3& sphere,
                                                            const std::vector<internal::Csg_kernel::Point_3>& inner = {})
{
  return Bounded_implicit_function_3<Function>(f, sphere, inner);
}

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_IMPLICIT_CSG_H
