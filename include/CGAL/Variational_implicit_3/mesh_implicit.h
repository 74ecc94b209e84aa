// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// From an implicit function to a triangle mesh with CGAL's Surface_mesher (mesh_implicit_surface.h)
// or Mesh_3, and to a tetrahedral volume mesh with Mesh_3, seeded in every part of the inside so that
// several components (and components inside others) all come out.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_MESH_IMPLICIT_H

#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>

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
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {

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
/// A tetrahedral mesh of the inside (f < 0) of `f` within the sphere (`centre`, `radius`; beyond it
/// is outside, so that where f < 0 on the sphere the boundary is closed by a piece of it) by CGAL's
/// Mesh_3 (`Labeled_mesh_domain_3::create_implicit_mesh_domain` + `make_mesh_3`, manifold boundary),
/// with facet criteria as `mesh_implicit_surface()` and cell criteria (`cell_size`, default the facet
/// size; `cell_radius_edge_ratio`). The domain's initial points lie on the zero set along rays from
/// every inner point, so each component (also one inside another) is meshed. `CGAL::get_default_random()`
/// is reseeded (0) so that the output is reproducible.
///
/// \tparam Function callable with Epick's `Point_3`, returning a number; negative inside
/// \throws Invalid_input_error as `mesh_implicit_surface()`, or if the cell criteria would make more
///         than 20 million tetrahedra
/// \throws Interrupted_error once `options.cancel_flag()` is raised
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

  // Beyond the sphere is outside, as for Surface_mesher: Labeled_mesh_domain_3 uses its sphere for
  // initial points and intersections only, and labels any point by f, so that a zero set that went
  // on beyond the sphere made an unbounded domain (an infinite cylinder: 22 GB and no end). Inner
  // points beyond it are outside too, so the domain's sphere is the given one.
  const internal::Function_in_sphere<Function> in_sphere{&f, centre, radius, options.cancel_flag()};
  const std::function<double(const Point_3&)> fn = [in_sphere](const Point_3& p) { return in_sphere.same_sign(p); };
  const std::vector<Point_3> inner = internal::points_inside<Point_3>(fn, inner_points);

  const Point_3 c(centre[0], centre[1], centre[2]);
  Base base = Base::create_implicit_mesh_domain(fn, K::Sphere_3(c, radius * radius),
                                                params::relative_error_bound = 0.01 * distance / radius);

  const auto brackets = internal::seed_brackets<std::function<double(const Point_3&)>, Point_3, Vector_3>(
      fn, inner, 4 * radius, 0.01 * distance);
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
