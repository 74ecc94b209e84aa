// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// From an implicit function to a triangle mesh with CGAL's Surface_mesher or Mesh_3, and to a
// tetrahedral volume mesh with Mesh_3, seeded in every part of the inside so that several components
// (and components inside others) all come out.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/make_surface_mesh.h>

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <functional>
#include <utility>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

/// \ingroup PkgVariationalImplicit3Ref
/// Criteria of the meshers, in the function's units, with fluent setters. Facet criteria serve both
/// Surface_mesher and Mesh_3; cell criteria serve Mesh_3's volume meshes. A size or distance of 0 (the
/// default) is derived: the facet size from the bounding sphere (1/50 of its diameter), the facet
/// distance from the fit's tolerance (a quarter of it, so that the mesh honours the tolerance), or
/// 1/4000 of the diameter for a function that does not come from a fit; the cell size equals the
/// facet size.
class Surface_meshing_options
{
public:
  /// Upper bound on the circumradius of tetrahedra (Mesh_3 volume meshes; 0: the facet size).
  Surface_meshing_options& cell_size(double s) { cell_size_ = s; return *this; }
  /// Upper bound on the radius-edge ratio of tetrahedra (default 3; at least 2 guarantees termination).
  Surface_meshing_options& cell_radius_edge_ratio(double r) { ratio_ = r; return *this; }
  /// Run Mesh_3's sliver perturbation and exudation after refinement (default false: faster, and the
  /// output stays a deterministic function of the criteria).
  Surface_meshing_options& optimize_cells(bool b) { optimize_ = b; return *this; }
  double cell_size() const { return cell_size_; }                    ///< see the setter
  double cell_radius_edge_ratio() const { return ratio_; }           ///< see the setter
  bool optimize_cells() const { return optimize_; }                  ///< see the setter

  /// Lower bound on facet angles, in degrees (default 30; at most 30 guarantees termination).
  Surface_meshing_options& angle(double degrees) { angle_ = degrees; return *this; }
  /// Upper bound on the radius of facets' surface Delaunay balls.
  Surface_meshing_options& facet_size(double s) { size_ = s; return *this; }
  /// Upper bound on the distance between a facet's circumcentre and the surface.
  Surface_meshing_options& facet_distance(double d) { distance_ = d; return *this; }
  /// Refuse criteria whose estimated facet count exceeds this (default 20 million).
  Surface_meshing_options& max_facets(double n) { max_facets_ = n; return *this; }

  double angle() const { return angle_; }            ///< see the setter
  double facet_size() const { return size_; }        ///< see the setter
  double facet_distance() const { return distance_; }///< see the setter
  double max_facets() const { return max_facets_; }  ///< see the setter

private:
  double angle_ = 30, size_ = 0, distance_ = 0, max_facets_ = 2e7;
  double cell_size_ = 0, ratio_ = 3;
  bool optimize_ = false;
};

namespace internal {

// A point on the zero set along the ray from `inner` (f < 0) towards `direction`, found by marching
// then bisecting; false if the ray leaves the sphere without a sign change.
template <class Function, class Point_3, class Vector_3>
bool zero_on_ray(const Function& f, const Point_3& inner, const Vector_3& direction, double length, double precision,
                 Point_3& result)
{
  const int steps = 256;
  double lo = 0, hi = 0;
  bool found = false;
  for(int i = 1; i <= steps; ++i) {
    const double t = length * i / steps;
    if(f(inner + t * direction) >= 0) { hi = t; lo = length * (i - 1) / steps; found = true; break; }
  }
  if(!found) return false;
  while(hi - lo > precision) {
    const double mid = (lo + hi) / 2;
    (f(inner + mid * direction) < 0 ? lo : hi) = mid;
  }
  result = inner + ((lo + hi) / 2) * direction;
  return true;
}

// The facet size and distance the criteria resolve to; refuses criteria that would not terminate in
// reasonable time.
inline std::pair<double, double> checked_facet_criteria(double radius, const Surface_meshing_options& options)
{
  if(!(radius > 0) || !std::isfinite(radius)) throw Invalid_input_error("the bounding sphere's radius must be positive");
  const double size = options.facet_size() > 0 ? options.facet_size() : 0.04 * radius;
  const double distance = options.facet_distance() > 0 ? options.facet_distance() : radius / 2000;
  if(!(options.angle() > 0 && options.angle() <= 30.0 + 1e-9))
    throw Invalid_input_error("the facet angle bound must lie in (0, 30] degrees (larger bounds may not terminate)");
  if(!(size > 0) || !(distance > 0) || !std::isfinite(size) || !std::isfinite(distance))
    throw Invalid_input_error("facet size and distance must be positive");
  // A sphere of this radius would take about 4 pi r^2 / (0.4 s^2) facets at facet size s (and facet
  // distance d allows s ~ sqrt(8 r d)); refuse what would not finish.
  const double s_eff = (std::min)(size, std::sqrt(8.0 * radius * distance));
  const double estimate = 4 * M_PI * radius * radius / (0.4 * s_eff * s_eff);
  if(estimate > options.max_facets())
    throw Invalid_input_error("these facet criteria would make about " + std::to_string(long(estimate)) +
                              " facets; use a larger facet size or distance");
  return std::make_pair(size, distance);
}

// Rays from every inner point (f < 0) give surface points in each part of the inside: for each hit,
// the bracketing pair (inside, outside) along the ray.
template <class Function, class Point_3, class Vector_3>
std::vector<std::pair<Point_3, Point_3>> seed_brackets(const Function& f, const std::vector<Point_3>& seeds,
                                                       double length, double precision)
{
  std::vector<std::pair<Point_3, Point_3>> result;
  const double phi = M_PI * (3 - std::sqrt(5.0));
  for(const Point_3& s : seeds) {
    for(int i = 0; i < 24; ++i) {  // deterministic, evenly spread directions
      const double z = 1 - 2 * (i + 0.5) / 24, r = std::sqrt(1 - z * z);
      const Vector_3 dir(r * std::cos(phi * i), r * std::sin(phi * i), z);
      const int steps = 256;
      double lo = 0, hi = 0;
      bool found = false;
      for(int k = 1; k <= steps; ++k) {
        const double t = length * k / steps;
        if(f(s + t * dir) >= 0) { hi = t; lo = length * (k - 1) / steps; found = true; break; }
      }
      if(!found) continue;
      while(hi - lo > precision) {
        const double mid = (lo + hi) / 2;
        (f(s + mid * dir) < 0 ? lo : hi) = mid;
      }
      result.emplace_back(s + lo * dir, s + hi * dir);
    }
  }
  return result;
}

} // namespace internal

/// \ingroup PkgVariationalImplicit3Ref
/// Meshes the zero set of `f` inside the sphere (`centre`, `radius`) with CGAL's Surface_mesher
/// (`Implicit_surface_3` + `make_surface_mesh`, manifold output) into `out`, oriented outward
/// (f < 0 inside). Rays from every point of `inner_points` (f < 0 there) seed the mesher, so that each
/// part of the surface is found; the result is deterministic.
///
/// \tparam Function callable with `Point_3` of `Surface_mesh_default_triangulation_3`'s traits
///         (Epick), returning a number; negative inside
/// \tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `Surface_mesh`)
/// \throws Invalid_input_error if no inner point has f < 0, the radius is not positive, or the
///         criteria would make more than `options.max_facets()` facets (they would not terminate
///         in reasonable time)
template <class Function, class TriangleMesh>
void mesh_implicit_surface(const Function& f, const std::array<double, 3>& centre, double radius,
                           const std::vector<std::array<double, 3>>& inner_points, TriangleMesh& out,
                           const Surface_meshing_options& options = Surface_meshing_options())
{
  typedef CGAL::Surface_mesh_default_triangulation_3 Tr;
  typedef CGAL::Complex_2_in_triangulation_3<Tr> C2t3;
  typedef Tr::Geom_traits GT;
  typedef GT::Point_3 Point_3;
  typedef GT::Vector_3 Vector_3;
  typedef CGAL::Implicit_surface_3<GT, Function> Surface;

  const std::pair<double, double> criteria_sd = internal::checked_facet_criteria(radius, options);
  const double size = criteria_sd.first, distance = criteria_sd.second;

  std::vector<Point_3> seeds;
  for(const auto& p : inner_points) {
    const Point_3 q(p[0], p[1], p[2]);
    if(f(q) < 0) seeds.push_back(q);
  }
  if(seeds.empty()) throw Invalid_input_error("no inner point with f < 0: the zero set encloses nothing to mesh");

  // Implicit_surface_3 wants f < 0 at its sphere's centre: centre it on the first seed, large enough
  // to hold the given sphere.
  const Point_3 c0(centre[0], centre[1], centre[2]);
  const double big = radius + std::sqrt(CGAL::squared_distance(seeds.front(), c0));
  const Surface surface(f, GT::Sphere_3(seeds.front(), big * big), 0.1 * distance / big);

  Tr tr;
  C2t3 c2t3(tr);
  const double phi = M_PI * (3 - std::sqrt(5.0));
  for(const Point_3& s : seeds) {
    std::vector<Point_3> on_surface;
    for(int i = 0; i < 24; ++i) {  // deterministic, evenly spread directions
      const double z = 1 - 2 * (i + 0.5) / 24, r = std::sqrt(1 - z * z);
      const Vector_3 dir(r * std::cos(phi * i), r * std::sin(phi * i), z);
      Point_3 hit;
      if(internal::zero_on_ray(f, s, dir, 2 * big, 0.01 * distance, hit)) on_surface.push_back(hit);
    }
    tr.insert(on_surface.begin(), on_surface.end());
  }
  CGAL::Surface_mesh_default_criteria_3<Tr> criteria(options.angle(), size, distance);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag(), 0);
  if(c2t3.number_of_facets() == 0) throw Invalid_input_error("the mesher found no surface (empty zero set?)");

  clear(out);
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, out);
  if(CGAL::is_closed(out)) CGAL::Polygon_mesh_processing::orient_to_bound_a_volume(out);
}

/// \ingroup PkgVariationalImplicit3Ref
/// The CGAL mesher that turns a zero set into a surface mesh.
enum class Implicit_mesher
{
  surface_mesher, ///< `make_surface_mesh` (Surface_mesher; deprecated from CGAL 6.0)
  mesh_3          ///< `make_mesh_3` on a `Labeled_mesh_domain_3`, boundary facets of the volume mesh
};

/// \ingroup PkgVariationalImplicit3Ref
/// The default mesher: Surface_mesher with CGAL 5.x, Mesh_3 from CGAL 6.0 (where Surface_mesher is
/// deprecated).
constexpr Implicit_mesher default_implicit_mesher =
#if CGAL_VERSION_NR >= 1060000000
    Implicit_mesher::mesh_3;
#else
    Implicit_mesher::surface_mesher;
#endif

/// \ingroup PkgVariationalImplicit3Ref
/// The Mesh_3 domain of an implicit function (`Labeled_mesh_domain_3` on Epick, label 1 where
/// f < 0), whose initial points lie on every part of the zero set that the seeds reach: Mesh_3 only
/// refines what its initial points touch, and random rays from the sphere's centre miss components.
class Implicit_mesh_domain_3 : public CGAL::Labeled_mesh_domain_3<CGAL::Exact_predicates_inexact_constructions_kernel>
{
public:
  typedef CGAL::Labeled_mesh_domain_3<CGAL::Exact_predicates_inexact_constructions_kernel> Base; ///< the CGAL domain
  typedef Base::Point_3 Point_3; ///< point type
  typedef Base::Index Index;     ///< index of a vertex's face in the input complex

  /// Wraps `base` with `seeds`, points on the surface with their index.
  Implicit_mesh_domain_3(Base base, std::vector<std::pair<Point_3, Index>> seeds)
    : Base(std::move(base)), seeds_(std::move(seeds)) {}

  /// Model of `MeshDomain_3::Construct_initial_points`: writes the seeds (ignoring `n`).
  struct Construct_initial_points
  {
    const Implicit_mesh_domain_3* domain; ///< the domain
    /// Writes the seeds to `pts`.
    template <class OutputIterator>
    OutputIterator operator()(OutputIterator pts, const int /* n */ = 12) const
    {
      return std::copy(domain->seeds_.begin(), domain->seeds_.end(), pts);
    }
  };
  /// The seeding functor `make_mesh_3` uses.
  Construct_initial_points construct_initial_points_object() const { return Construct_initial_points{this}; }
  /// The seeds.
  const std::vector<std::pair<Point_3, Index>>& seeds() const { return seeds_; }

private:
  std::vector<std::pair<Point_3, Index>> seeds_;
};

/// \ingroup PkgVariationalImplicit3Ref
/// The triangulation of Mesh_3 output (sequential, for reproducible results).
typedef CGAL::Mesh_triangulation_3<Implicit_mesh_domain_3, CGAL::Default, CGAL::Sequential_tag>::type
    Implicit_mesh_triangulation_3;
/// \ingroup PkgVariationalImplicit3Ref
/// Mesh_3's complex: tetrahedra inside (f < 0), boundary facets on the zero set.
typedef CGAL::Mesh_complex_3_in_triangulation_3<Implicit_mesh_triangulation_3> Implicit_c3t3;

/// \ingroup PkgVariationalImplicit3Ref
/// A tetrahedral mesh of the inside (f < 0) of `f` within the sphere (`centre`, `radius`) by CGAL's
/// Mesh_3 (`Labeled_mesh_domain_3::create_implicit_mesh_domain` + `make_mesh_3`, manifold boundary),
/// with facet criteria as `mesh_implicit_surface()` and cell criteria (`cell_size`, default the facet
/// size; `cell_radius_edge_ratio`). The domain's initial points lie on the zero set along rays from
/// every inner point, so each component (also one inside another) is meshed. `CGAL::get_default_random()`
/// is reseeded (0) so that the output is reproducible.
///
/// \tparam Function callable with Epick's `Point_3`, returning a number; negative inside
/// \throws Invalid_input_error as `mesh_implicit_surface()`, or if the cell criteria would make more
///         than 20 million tetrahedra
template <class Function>
Implicit_c3t3 make_implicit_mesh_3(const Function& f, const std::array<double, 3>& centre, double radius,
                                   const std::vector<std::array<double, 3>>& inner_points,
                                   const Surface_meshing_options& options = Surface_meshing_options())
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point_3;
  typedef K::Vector_3 Vector_3;
  typedef Implicit_mesh_domain_3::Base Base;
  namespace params = CGAL::parameters;

  const std::pair<double, double> sd = internal::checked_facet_criteria(radius, options);
  const double size = sd.first, distance = sd.second;
  const double cell = options.cell_size() > 0 ? options.cell_size() : size;
  if(!std::isfinite(cell)) throw Invalid_input_error("the cell size must be finite");
  if(!(options.cell_radius_edge_ratio() >= 2))
    throw Invalid_input_error("the cell radius-edge ratio must be at least 2 (smaller bounds may not terminate)");
  const double cells = (4.0 / 3.0) * M_PI * radius * radius * radius / (0.1 * cell * cell * cell);
  if(cells > 2e7)
    throw Invalid_input_error("this cell size would make about " + std::to_string(long(cells)) +
                              " tetrahedra; use a larger cell size");

  std::vector<Point_3> inner;
  for(const auto& p : inner_points) {
    const Point_3 q(p[0], p[1], p[2]);
    if(f(q) < 0) inner.push_back(q);
  }
  if(inner.empty()) throw Invalid_input_error("no inner point with f < 0: the zero set encloses nothing to mesh");

  const Point_3 c(centre[0], centre[1], centre[2]);
  double big = radius;
  for(const Point_3& q : inner) big = (std::max)(big, std::sqrt(CGAL::squared_distance(q, c)));
  const std::function<double(const Point_3&)> fn = [f](const Point_3& p) { return double(CGAL::to_double(f(p))); };
  Base base = Base::create_implicit_mesh_domain(fn, K::Sphere_3(c, big * big),
                                                params::relative_error_bound = 0.01 * distance / big);

  const auto brackets = internal::seed_brackets<std::function<double(const Point_3&)>, Point_3, Vector_3>(
      fn, inner, 2 * (big + radius), 0.01 * distance);
  std::vector<std::pair<Point_3, Implicit_mesh_domain_3::Index>> seeds;
  const auto intersect = base.construct_intersection_object();
  for(const auto& b : brackets) {
    const auto hit = intersect(K::Segment_3(b.first, b.second));
    if(std::get<2>(hit) == 2) seeds.emplace_back(std::get<0>(hit), std::get<1>(hit));
  }
  if(seeds.size() < 4) throw Invalid_input_error("the mesher found no surface around the inner points (empty zero set?)");
  const Implicit_mesh_domain_3 domain(std::move(base), std::move(seeds));

  typedef CGAL::Mesh_criteria_3<Implicit_mesh_triangulation_3> Criteria;
  const Criteria criteria(params::facet_angle = options.angle(), params::facet_size = size,
                          params::facet_distance = distance,
                          params::cell_radius_edge_ratio = options.cell_radius_edge_ratio(), params::cell_size = cell);
  CGAL::get_default_random() = CGAL::Random(0);
  Implicit_c3t3 c3t3 = options.optimize_cells()
      ? CGAL::make_mesh_3<Implicit_c3t3>(domain, criteria, params::manifold())
      : CGAL::make_mesh_3<Implicit_c3t3>(domain, criteria, params::manifold(), params::no_perturb(), params::no_exude());
  if(c3t3.number_of_facets_in_complex() == 0) throw Invalid_input_error("the mesher found no surface (empty zero set?)");
  return c3t3;
}

/// \ingroup PkgVariationalImplicit3Ref
/// The boundary of a Mesh_3 complex as a triangle mesh, oriented outward when closed.
/// \tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `Surface_mesh`)
template <class TriangleMesh>
void boundary_of_mesh_3(const Implicit_c3t3& c3t3, TriangleMesh& out)
{
  clear(out);
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, out);
  if(CGAL::is_closed(out)) CGAL::Polygon_mesh_processing::orient_to_bound_a_volume(out);
}

/// \ingroup PkgVariationalImplicit3Ref
/// Meshes the zero set of `f` with CGAL's Mesh_3: the boundary facets of `make_implicit_mesh_3()`
/// (with cell criteria as loose as allowed, since only the surface is kept), oriented outward.
/// \throws Invalid_input_error as `make_implicit_mesh_3()`
template <class Function, class TriangleMesh>
void mesh_implicit_surface_with_mesh_3(const Function& f, const std::array<double, 3>& centre, double radius,
                                       const std::vector<std::array<double, 3>>& inner_points, TriangleMesh& out,
                                       Surface_meshing_options options = Surface_meshing_options())
{
  if(options.cell_size() <= 0) options.cell_size(radius);  // no volume criterion beyond the shape's
  boundary_of_mesh_3(make_implicit_mesh_3(f, centre, radius, inner_points, options), out);
}

namespace internal {
// The defaults of a function: a fitted one's facet distance comes from its tolerance.
template <class F>
Surface_meshing_options fitted_options(const F&, const Surface_meshing_options& options)
{
  return options;
}
template <class Gt>
Surface_meshing_options fitted_options(const Variational_implicit_function_3<Gt>& f, Surface_meshing_options options)
{
  const auto& m = f.model();
  if(options.facet_distance() <= 0 && m.tolerance > 0) options.facet_distance(0.25 * m.tolerance * m.scale);
  return options;
}
template <class F>
std::array<double, 3> sphere_centre(const F& f)
{
  const auto c = f.bounding_sphere().center();
  return {{CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())}};
}
template <class F>
double sphere_radius(const F& f)
{
  return std::sqrt(CGAL::to_double(f.bounding_sphere().squared_radius()));
}
template <class F>
std::vector<std::array<double, 3>> inner_point_array(const F& f)
{
  std::vector<std::array<double, 3>> result;
  for(const auto& p : f.inner_points())
    result.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  return result;
}
} // namespace internal

/// \ingroup PkgVariationalImplicit3Ref
/// Meshes the zero set of `f` (a fitted or interpolated `Variational_implicit_function_3`, a CSG or
/// morph of them, or any model of `BoundedImplicitFunction_3`) with Surface_mesher, within its bounding
/// sphere and seeded at its inner points. A facet distance left at 0 becomes a quarter of a fitted
/// function's tolerance (1/4000 of the sphere's diameter otherwise).
/// \throws Invalid_input_error as the general overload
template <class BoundedImplicitFunction, class TriangleMesh>
void mesh_implicit_surface(const BoundedImplicitFunction& f, TriangleMesh& out,
                           const Surface_meshing_options& options = Surface_meshing_options())
{
  mesh_implicit_surface(f, internal::sphere_centre(f), internal::sphere_radius(f), internal::inner_point_array(f), out,
                        internal::fitted_options(f, options));
}

/// \ingroup PkgVariationalImplicit3Ref
/// `make_implicit_mesh_3()` for a model of `BoundedImplicitFunction_3` (e.g. a fitted function),
/// within its bounding sphere and seeded at its inner points; a facet distance left at 0 becomes a
/// quarter of a fitted function's tolerance.
template <class BoundedImplicitFunction>
Implicit_c3t3 make_implicit_mesh_3(const BoundedImplicitFunction& f,
                                   const Surface_meshing_options& options = Surface_meshing_options())
{
  return make_implicit_mesh_3(f, internal::sphere_centre(f), internal::sphere_radius(f), internal::inner_point_array(f),
                              internal::fitted_options(f, options));
}

/// \ingroup PkgVariationalImplicit3Ref
/// `mesh_implicit_surface_with_mesh_3()` for a model of `BoundedImplicitFunction_3` (see
/// `make_implicit_mesh_3()`).
template <class BoundedImplicitFunction, class TriangleMesh>
void mesh_implicit_surface_with_mesh_3(const BoundedImplicitFunction& f, TriangleMesh& out,
                                       const Surface_meshing_options& options = Surface_meshing_options())
{
  mesh_implicit_surface_with_mesh_3(f, internal::sphere_centre(f), internal::sphere_radius(f),
                                    internal::inner_point_array(f), out, internal::fitted_options(f, options));
}

/// \ingroup PkgVariationalImplicit3Ref
/// Meshes the zero set of a model of `BoundedImplicitFunction_3` with the chosen mesher (default:
/// `default_implicit_mesher`). Instantiates both meshers; call `mesh_implicit_surface()` or
/// `mesh_implicit_surface_with_mesh_3()` directly to compile only one.
template <class BoundedImplicitFunction, class TriangleMesh>
void mesh_implicit(const BoundedImplicitFunction& f, TriangleMesh& out,
                   const Surface_meshing_options& options = Surface_meshing_options(),
                   Implicit_mesher mesher = default_implicit_mesher)
{
  if(mesher == Implicit_mesher::mesh_3) mesh_implicit_surface_with_mesh_3(f, out, options);
  else mesh_implicit_surface(f, out, options);
}

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_H
