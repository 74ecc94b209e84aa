// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The meshing part (internal/Meshing/): what the public meshing headers (mesh_implicit_surface.h,
// mesh_implicit.h) hand to CGAL's meshers. It may use internal/ itself; the function it meshes comes
// through the public functor's interface only.
//
// CGAL's Implicit_surface_3 for Surface_mesher, with an intersection oracle that uses the function's
// values, not only their signs. Surface_mesher finds each surface point on a Voronoi edge by
// bisection (Implicit_surface_oracle_3), evaluating the function at the edge's ends twice and then
// about 10-15 times more; for a variational implicit function every evaluation sums over all
// centres, and meshing spends 80% of its time there (measured on a fitted cheburashka). The function
// is smooth at the scale of a Voronoi edge, so a bracketing root finder that interpolates the values
// (TOMS 748, Alefeld, Potra & Shi, from Boost.Math) reaches the same bracket width in a few
// evaluations. The bracket and the returned point (its midpoint) obey the same error bound as the
// bisection's, so the mesh honours the same criteria; only the number of evaluations changes.
// The refinement also asks for the value at the same points (circumcentres, clipped ends) again and
// again — 6.2 million calls at 2.6 million distinct points for a 38k-vertex mesh of cheburashka — so
// values are memoized by exact coordinates.
// Hand-written here because CGAL's oracle offers no hook for the root finder.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_SURFACE_3_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_SURFACE_3_H

#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Object.h>
#include <CGAL/Surface_mesher/Implicit_surface_oracle_3.h>
#include <CGAL/Surface_mesher/Sphere_oracle_3.h>

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>
#include <array>
#include <utility>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

template <class GT, class Surface>
class Zero_set_oracle_3;

/// `Implicit_surface_3` whose Surface_mesher traits find intersections with `Zero_set_oracle_3`,
/// and whose values are memoized (not thread-safe: Surface_mesher is sequential; copies share the
/// memo).
template <class GT, class Function>
class Zero_set_surface_3 : public CGAL::Implicit_surface_3<GT, Function>
{
public:
  typedef CGAL::Implicit_surface_3<GT, Function> Base;
  typedef typename GT::FT FT;
  typedef typename GT::Point_3 Point_3;
  typedef Zero_set_oracle_3<GT, Zero_set_surface_3> Surface_mesher_traits_3;
  using Base::Base;

  FT operator()(const Point_3& p) const
  {
    const Key k{{bits(p.x()), bits(p.y()), bits(p.z())}};
    Slot& slot = (*memo_)[hash(k) & (memo_slots - 1)];
    if(slot.used && slot.key == k) return slot.value;
    slot.value = Base::operator()(p);
    slot.key = k;
    slot.used = true;
    return slot.value;
  }

private:
  // A direct-mapped memo (a colliding point overwrites the slot): the repeats are mostly close in
  // time, and one memory access per lookup beats a growing hash map (measured: std::unordered_map
  // cost 16% of the meshing time).
  typedef std::array<std::uint64_t, 3> Key;
  struct Slot
  {
    Key key{{0, 0, 0}};
    FT value = 0;
    bool used = false;
  };
  static std::size_t hash(const Key& k)
  {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for(std::uint64_t x : k) {
      h ^= x;
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 32;
    }
    return std::size_t(h);
  }
  static std::uint64_t bits(const FT& x)
  {
    const double d = CGAL::to_double(x) + 0.0;  // -0.0 and 0.0 are one point
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
  }
  static constexpr std::size_t memo_slots = std::size_t(1) << 20;  // 40 MB
  std::shared_ptr<std::vector<Slot>> memo_ = std::make_shared<std::vector<Slot>>(memo_slots);
};

// The surface index of a point between two signs (as the default of Implicit_surface_oracle_3, whose
// own functor lives in an anonymous namespace and may not be named in a header).
struct Smaller_sign
{
  typedef CGAL::Sign result_type;
  CGAL::Sign operator()(CGAL::Sign a, CGAL::Sign b) const { return (std::min)(a, b); }
};

/// Implicit_surface_oracle_3 with a value-interpolating root finder in `Intersect_3`.
template <class GT, class Surface>
class Zero_set_oracle_3
  : public CGAL::Surface_mesher::Implicit_surface_oracle_3<
        GT, Surface, typename CGAL::Real_embeddable_traits<typename Surface::FT>::Sgn, Smaller_sign>
{
  typedef typename GT::FT FT;
  typedef typename GT::Point_3 Point_3;
  typedef typename GT::Vector_3 Vector_3;
  typedef CGAL::Surface_mesher::Sphere_oracle_3<GT> Sphere_oracle;

public:
  typedef typename GT::Segment_3 Segment_3;
  typedef typename GT::Ray_3 Ray_3;
  typedef typename GT::Line_3 Line_3;

  class Intersect_3
  {
  public:
    CGAL::Object operator()(const Surface& surface, const Segment_3& s) const
    {
      Point_3 a = s.source(), b = s.target();
      const FT fa = surface(a), fb = surface(b);
      if(CGAL::sign(fa) == CGAL::sign(fb)) return CGAL::Object();
      const Point_3 a0 = a, b0 = b;
      if(!Sphere_oracle().intersect_3_object().clip_segment(surface.bounding_sphere(), a, b)) return CGAL::Object();
      // Clipping moves an end only where it leaves the sphere: evaluate again only there.
      return root(surface, a, a == a0 ? fa : surface(a), b, b == b0 ? fb : surface(b));
    }

    CGAL::Object operator()(const Surface& surface, const Ray_3& r) const
    {
      Point_3 a, b;
      if(!Sphere_oracle().intersect_3_object().clip_ray(surface.bounding_sphere(), r, a, b)) return CGAL::Object();
      return root(surface, a, surface(a), b, surface(b));
    }

    CGAL::Object operator()(const Surface& surface, const Line_3& l) const
    {
      Point_3 a, b;
      if(!Sphere_oracle().intersect_3_object().clip_line(surface.bounding_sphere(), l, a, b)) return CGAL::Object();
      return root(surface, a, surface(a), b, surface(b));
    }

  private:
    // A point of the zero set on [a, b] within the surface's error bound, if f changes sign there
    // (Implicit_surface_oracle_3 returns nothing when the signs agree, and so do we).
    static CGAL::Object root(const Surface& surface, const Point_3& a, FT fa, const Point_3& b, FT fb)
    {
      const int sa = CGAL::sign(fa), sb = CGAL::sign(fb);
      if(sa == sb) return CGAL::Object();
      if(sa == 0) return CGAL::make_object(a);
      if(sb == 0) return CGAL::make_object(b);
      const Vector_3 ab = b - a;
      const double length = std::sqrt(CGAL::to_double(ab.squared_length()));
      const double bound = std::sqrt(CGAL::to_double(surface.squared_error_bound()));
      if(!(length > bound)) return CGAL::make_object(CGAL::midpoint(a, b));
      const double width = bound / length;  // the bracket width to reach, in the parameter t
      auto f = [&](double t) { return CGAL::to_double(surface(a + t * ab)); };
      auto done = [width](double lo, double hi) { return hi - lo < width; };
      std::uintmax_t max_evaluations = 200;
      const std::pair<double, double> t =
          boost::math::tools::toms748_solve(f, 0.0, 1.0, CGAL::to_double(fa), CGAL::to_double(fb), done, max_evaluations);
      return CGAL::make_object(a + (0.5 * (t.first + t.second)) * ab);
    }
  };

  Intersect_3 intersect_3_object() const { return Intersect_3(); }
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_SURFACE_3_H
