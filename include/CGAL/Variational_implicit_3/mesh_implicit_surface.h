// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// From an implicit function to a triangle mesh with CGAL's Surface_mesher, seeded in every part of the
// inside so that several components (and components inside others) all come out. Kept apart from
// Mesh_3 (mesh_implicit.h) so that code that needs only this mesher does not parse Mesh_3.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_SURFACE_H
#define CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_SURFACE_H

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Meshing/Zero_set_surface_3.h>
#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR < 1060000000
#include <CGAL/Robust_weighted_circumcenter_filtered_traits_3.h>
#else
#include <CGAL/Robust_circumcenter_traits_3.h>
#endif
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/exceptions.h>
#include <CGAL/make_surface_mesh.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <string>
#include <utility>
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
  /// Refuse criteria whose estimated facet count exceeds this (default 20 million), and stop
  /// Surface_mesher once its mesh has more facets than this: a zero set larger or more detailed than
  /// its bounding sphere suggests would otherwise be refined without an end in sight.
  Surface_meshing_options& max_facets(double n) { max_facets_ = n; return *this; }

  double angle() const { return angle_; }            ///< see the setter
  double facet_size() const { return size_; }        ///< see the setter
  double facet_distance() const { return distance_; }///< see the setter
  double max_facets() const { return max_facets_; }  ///< see the setter

  /// A flag that another thread, or a signal handler, raises to stop the meshing (default none; it
  /// must outlive the call): polled at every evaluation of the function, it makes
  /// `mesh_implicit_surface()` and the Mesh_3 functions throw `Interrupted_error`, their output
  /// untouched.
  Surface_meshing_options& cancel_flag(const std::atomic<bool>* flag) { cancel_flag_ = flag; return *this; }
  const std::atomic<bool>* cancel_flag() const { return cancel_flag_; } ///< see the setter

private:
  double angle_ = 30, size_ = 0, distance_ = 0, max_facets_ = 2e7;
  double cell_size_ = 0, ratio_ = 3;
  bool optimize_ = false;
  const std::atomic<bool>* cancel_flag_ = nullptr;
};

namespace internal {

// Surface_mesher keeps vertices and cells in ordered containers (std::set<Vertex_handle>, sets of
// facets and edges), and plain handles compare by address: the order, and so the mesh, depended on
// what the heap had held before (one function, two different meshes in one process). With time
// stamps, as Mesh_3's bases carry, handles compare by creation order and the mesh is a function of
// f and the criteria alone — which the fit's mesh check needs to stay reproducible.
template <class Base>
class Time_stamped_base_3 : public Base
{
public:
  template <class TDS2>
  struct Rebind_TDS
  {
    typedef Time_stamped_base_3<typename Base::template Rebind_TDS<TDS2>::Other> Other;
  };
  typedef CGAL::Tag_true Has_timestamp;
  using Base::Base;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(const std::size_t& ts) { time_stamp_ = ts; }

private:
  std::size_t time_stamp_ = std::size_t(-1);
};

// Surface_mesh_default_triangulation_3 with time-stamped vertices and cells, and circumcentres
// filtered as Poisson_reconstruction_function's are: computed in doubles and taken when they pass a
// check, exactly only near degenerate cells. The default traits construct every one exactly
// (Epeck), a tenth of a mesh's time (benchmark/README.md, "Filtered circumcentres"). The filtered
// traits are those of CGAL 5.x's Robust_weighted_circumcenter_filtered_traits_3.h; with CGAL 6,
// where Mesh_3 is the default mesher and that class is not relied on, the exact ones stay.
#if CGAL_VERSION_NR < 1060000000
typedef CGAL::Robust_circumcenter_filtered_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel> Surface_mesher_traits;
#else
typedef CGAL::Robust_circumcenter_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel> Surface_mesher_traits;
#endif
typedef CGAL::Delaunay_triangulation_3<
    Surface_mesher_traits,
    CGAL::Triangulation_data_structure_3<
        Time_stamped_base_3<CGAL::Surface_mesh_vertex_base_3<Surface_mesher_traits>>,
        Time_stamped_base_3<CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<
            Surface_mesher_traits, CGAL::Surface_mesh_cell_base_3<Surface_mesher_traits>>>>>
    Surface_mesher_triangulation;

// What Surface_mesher evaluates: `f` inside the sphere (`centre`, `radius`) and, beyond it, the
// larger of f and the distance to the sphere. Its zero set is f's within the sphere, closed by the
// sphere where f < 0 on it: the domain Mesh_3 meshes too. Implicit_surface_3 wants f < 0 at its own
// sphere's centre, so that sphere is centred on a seed and reaches beyond the given one, where
// nothing measured a fitted f: a zero set that went on out there was cut by Implicit_surface_3's
// sphere into a surface with a boundary, which Surface_mesher's manifold refinement never finishes
// (a fitted bowl: 1.1 million vertices after two minutes, most of them 0.7-0.9 diagonals from the
// bowl; the fit's mesh check of it ran for 927 s). Throws Interrupted_error once `flag` is raised,
// so that a meshing stops at its next evaluation (Surface_mesher has no hook of its own).
template <class Function>
struct Function_in_sphere
{
  const Function* f;
  std::array<double, 3> centre;
  double radius;
  const std::atomic<bool>* flag;
  template <class Point_3>
  double operator()(const Point_3& p) const
  {
    throw_if_cancelled(flag);
    const double value = double(CGAL::to_double((*f)(p)));
    const double beyond = beyond_sphere(p);
    return beyond > 0 ? (std::max)(value, beyond) : value;
  }
  // A value of the same sign, which does not evaluate f beyond the sphere: Mesh_3's domain needs
  // signs only, and asks for them at the circumcentres of the large outer cells too, far outside
  // the region a fitted function's far field covers, where each value is a direct sum.
  template <class Point_3>
  double same_sign(const Point_3& p) const
  {
    throw_if_cancelled(flag);
    const double beyond = beyond_sphere(p);
    return beyond > 0 ? beyond : double(CGAL::to_double((*f)(p)));
  }
  // The distance to the sphere, negative inside.
  template <class Point_3>
  double beyond_sphere(const Point_3& p) const
  {
    const double dx = CGAL::to_double(p.x()) - centre[0], dy = CGAL::to_double(p.y()) - centre[1],
                 dz = CGAL::to_double(p.z()) - centre[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz) - radius;
  }
};

// Surface_mesher's default criteria with a cap on the mesh's size: the refinement asks them about
// every facet it considers, so a mesh that has grown beyond `max_facets` stops there (Surface_mesher
// has no hook of its own).
template <class C2t3>
class Size_capped_criteria_3 : public CGAL::Surface_mesh_default_criteria_3<typename C2t3::Triangulation>
{
  typedef CGAL::Surface_mesh_default_criteria_3<typename C2t3::Triangulation> Base;

public:
  Size_capped_criteria_3(double angle, double size, double distance, const C2t3& c2t3, double max_facets)
    : Base(angle, size, distance), c2t3_(&c2t3), max_facets_(max_facets)
  {}
  bool is_bad(const typename Base::Facet& f, typename Base::Quality& q) const
  {
    if(double(c2t3_->number_of_facets()) > max_facets_)
      throw Resource_error("the mesh grew beyond " + std::to_string(long(max_facets_)) +
                                " facets: the zero set is larger or more detailed than these criteria suggest; "
                                "use a larger facet size or distance");
    return Base::is_bad(f, q);
  }

private:
  const C2t3* c2t3_;
  double max_facets_;
};

// The given inner points where f < 0 indeed (the meshers' seeds); refuses if there is none.
template <class Point_3, class Function>
std::vector<Point_3> points_inside(const Function& f, const std::vector<std::array<double, 3>>& inner_points)
{
  std::vector<Point_3> inside;
  for(const auto& p : inner_points) {
    const Point_3 q(p[0], p[1], p[2]);
    if(f(q) < 0) inside.push_back(q);
  }
  if(inside.empty()) throw Invalid_input_error("no inner point with f < 0: the zero set encloses nothing to mesh");
  return inside;
}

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
/// (f < 0 inside). What lies beyond the sphere is outside: where f < 0 on the sphere, the mesh is
/// closed by a piece of it, as Mesh_3's (`make_implicit_mesh_3()`) is. Rays from every point of
/// `inner_points` (f < 0 there) seed the mesher, so that each part of the surface is found; the
/// result is deterministic.
///
/// \tparam Function callable with `Point_3` of `Surface_mesh_default_triangulation_3`'s traits
///         (Epick), returning a number; negative inside
/// \tparam TriangleMesh a model of `MutableFaceGraph` (e.g. `Surface_mesh`)
/// \throws Invalid_input_error if no inner point has f < 0, the radius is not positive, or the
///         criteria would make more than `options.max_facets()` facets (they would not terminate
///         in reasonable time)
/// \throws Resource_error if the mesh grows beyond `options.max_facets()` facets (`out` untouched)
/// \throws Numerical_error if Surface_mesher fails one of its own assertions (`out` untouched)
/// \throws Interrupted_error once `options.cancel_flag()` is raised (`out` untouched)
template <class Function, class TriangleMesh>
void mesh_implicit_surface(const Function& user_function, const std::array<double, 3>& centre, double radius,
                           const std::vector<std::array<double, 3>>& inner_points, TriangleMesh& out,
                           const Surface_meshing_options& options = Surface_meshing_options())
{
  const internal::Function_in_sphere<Function> f{&user_function, centre, radius, options.cancel_flag()};
  typedef internal::Surface_mesher_triangulation Tr;
  typedef CGAL::Complex_2_in_triangulation_3<Tr> C2t3;
  typedef Tr::Geom_traits GT;
  typedef GT::Point_3 Point_3;
  typedef GT::Vector_3 Vector_3;
  typedef internal::Zero_set_surface_3<GT, internal::Function_in_sphere<Function>> Surface;  // Implicit_surface_3, fewer evaluations

  const std::pair<double, double> criteria_sd = internal::checked_facet_criteria(radius, options);
  const double size = criteria_sd.first, distance = criteria_sd.second;

  const std::vector<Point_3> seeds = internal::points_inside<Point_3>(f, inner_points);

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
  const internal::Size_capped_criteria_3<C2t3> criteria(options.angle(), size, distance, c2t3, options.max_facets());
  try {
    CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag(), 0);
  } catch(const CGAL::Failure_exception& e) {  // an assertion of Surface_mesher's (spot 1e10 from the origin raised one)
    std::string why = e.what();
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw Numerical_error("Surface_mesher failed: " + why);
  }
  if(c2t3.number_of_facets() == 0) throw Invalid_input_error("the mesher found no surface (empty zero set?)");

  clear(out);
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, out);
  if(CGAL::is_closed(out)) CGAL::Polygon_mesh_processing::orient_to_bound_a_volume(out);
}


namespace internal {
// The facet distance a fitted model is meshed at by default (its units; 0 if not from a fit): a
// quarter of its tolerance, so that the mesh honours the tolerance.
inline double default_facet_distance(const Cubic_rbf_model& m) { return 0.25 * m.tolerance * m.scale; }

// A model evaluated as finely as meshing it with `options` needs: the far field from the first call
// at `meshing_evaluation_options()` of the facet distance asked for, or of the default one. What
// `varimp mesh` and the Python module's `Function.mesh()` mesh.
template <class Gt>
Variational_implicit_function_3<Gt> meshing_function(Cubic_rbf_model model, const Surface_meshing_options& options)
{
  const double distance = options.facet_distance() > 0 ? options.facet_distance() : default_facet_distance(model);
  const double relative_distance = distance / model.scale;
  return Variational_implicit_function_3<Gt>(std::move(model), meshing_evaluation_options(relative_distance));
}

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
  if(options.facet_distance() <= 0 && m.tolerance > 0) options.facet_distance(default_facet_distance(m));
  return options;
}
// A surface mesh as plain arrays: its points (in vertex order) and its triangles as indices into
// them (faces that are not triangles are skipped).
template <class P>
void triangle_arrays(const CGAL::Surface_mesh<P>& mesh, std::vector<std::array<double, 3>>& points,
                     std::vector<std::array<std::size_t, 3>>& triangles)
{
  points.clear();
  triangles.clear();
  std::vector<std::size_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for(const auto v : mesh.vertices()) {
    index[std::size_t(v)] = points.size();
    const P& p = mesh.point(v);
    points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }
  for(const auto fc : mesh.faces()) {
    std::array<std::size_t, 3> t{{0, 0, 0}};
    int k = 0;
    for(const auto v : vertices_around_face(mesh.halfedge(fc), mesh))
      if(k++ < 3) t[std::size_t(k - 1)] = index[std::size_t(v)];
    if(k == 3) triangles.push_back(t);
  }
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

} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_SURFACE_H
