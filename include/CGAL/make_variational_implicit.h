// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// make_variational_implicit(): a polygonal mesh to a variational implicit function by the iteration
// of Yngve & Turk (2002), with an AABB-tree / winding-number oracle in place of their voxel grid.

#ifndef CGAL_MAKE_VARIATIONAL_IMPLICIT_H
#define CGAL_MAKE_VARIATIONAL_IMPLICIT_H

#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_loop.h>
#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <chrono>
#include <type_traits>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

// Keeps the FaceGraph overload out of overload resolution for oracles.
template <class T>
struct Is_mesh_oracle : std::false_type {};
template <class M, class G>
struct Is_mesh_oracle<Mesh_oracle_3<M, G>> : std::true_type {};

// The fit's mesh check meshes as `varimp mesh` and `mesh_implicit_surface()` of `meshing_function()`
// do by default, so that a converged fit is judged on the mesh a user extracts (and `varimp fit
// --mesh` can reuse it): the far field from the first call, at a 25th of the facet distance.
inline void mesh_zero_set_for_check(const Cubic_rbf_model& model, std::vector<std::array<double, 3>>& points,
                                    std::vector<std::array<std::size_t, 3>>& triangles, const std::atomic<bool>* cancel,
                                    double max_facets)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  const Surface_meshing_options options = Surface_meshing_options().cancel_flag(cancel).max_facets(max_facets);
  const Variational_implicit_function_3<K> f = meshing_function<K>(model, options);
  Mesh mesh;
  mesh_implicit_surface(f, mesh, options);
  triangle_arrays(mesh, points, triangles);
}

} // namespace internal
} // namespace Variational_implicit_3

/// \ingroup PkgVariationalImplicit3Ref
///
/// Fits a variational implicit function to the surface known by `oracle`: the zero set follows the
/// surface to within `options.tolerance()` of its bounding-box diagonal where the centre cap allows,
/// f is negative inside (as the oracle's winding number decides) and approximates the signed distance
/// near the surface, in the input's units.
///
/// The loop (Yngve & Turk 2002, Section 5): well-spread surface constraints (value 0) with
/// off-surface constraints at ±offset along the normal (value: the exact signed distance there,
/// the offset halved where the offset point's closest surface point is not its own); solve; measure
/// on fresh samples each iteration — dense random surface points, mesh vertices and points on sharp
/// creases (distance to the zero set |f|/|∇f|), and volume points across the meshers' bounding sphere
/// and in a band around the surface (sign of f against the oracle) — then add the worst surface
/// points (and an offset where |∇f| leaves [0.7, 1.4], and the wrongly signed volume points with
/// their exact signed distance), kept apart by a minimum spacing, about 40% more constraints per
/// iteration, and solve again by extending the factorization. Stops when the measured maximum error
/// is within the tolerance with no sign errors — confirmed, unless `options.mesh_check(false)`, on the
/// zero set meshed as `mesh_implicit_surface()` meshes it, every vertex measured and, where the input
/// is manifold and free of inner sheets, its Euler characteristic (an open input's with a disc over
/// each hole) and components the input's (where they are not, probes beside the mesh find where f's
/// sign is wrong and become constraints) — or at a cap; the report says which, and gives the
/// topology of the input and of the checked mesh (`Fitting_report::topology`, with the places where
/// they differ). Where the input has no inner sheets (faces with the inside on both sides), manifold
/// or not, its own samples count up to its holes' rims, and zero-set and volume points whose closest
/// input point lies within 1% of the diagonal of a rim (over a hole, where the cap is free) do not,
/// nor do zero-set points whose winding number is ambiguous (the middle of a wide hole's cap);
/// elsewhere (a rim may run inside another part) the input's samples that close to a rim do not
/// count either. Volume points that close to a rim, and volume samples whose winding
/// number is ambiguous, never count: an open surface cannot be followed across its holes. An input
/// whose every feature lies below the tolerance or the offset can give a function that encloses no
/// volume: the report says so (`Fitting_report::encloses_volume` false, `max_error` infinite). The
/// loop stops within about a second of `options.cancel_flag()` being raised, with the best function
/// so far.
///
/// \param oracle the surface to follow (distances and inside/outside)
/// \param options tolerance, caps, offset, seed, threads, callbacks
/// \param report if not null, receives per-iteration figures and the outcome.
/// \throws Variational_implicit_3::Invalid_input_error for options out of range, and for an input
///         doubles cannot resolve at the tolerance (the meshes and the oracle work in the input's
///         coordinates): so far from the origin for its size that doubles there are more than 1e-4
///         of the tolerance apart, or so small that the tolerance is below 1e-50.
/// \throws Variational_implicit_3::Resource_error if `options.max_centers()` would need more memory
///         than the machine has (the message gives the estimate).
/// \throws Variational_implicit_3::Interrupted_error if `options.cancel_flag()` is raised before the
///         first iteration finished (later, the fit returns its best function so far).
template <class TriangleMesh, class Gt>
Variational_implicit_function_3<Gt>
make_variational_implicit(const Variational_implicit_3::Mesh_oracle_3<TriangleMesh, Gt>& oracle,
                          const Variational_implicit_3::Fitting_options& options = Variational_implicit_3::Fitting_options(),
                          Variational_implicit_3::Fitting_report* report = nullptr)
{
  Variational_implicit_3::Fitting_report local;
  Variational_implicit_3::Fitting_report& r = report ? *report : local;
  Variational_implicit_function_3<Gt> f(
      Variational_implicit_3::internal::fit_cubic_rbf(oracle, options, r, &Variational_implicit_3::internal::mesh_zero_set_for_check));
  return f;
}

/// \ingroup PkgVariationalImplicit3Ref
///
/// Fits a variational implicit function to a triangle mesh given as a `FaceGraph` (`Surface_mesh`,
/// `Polyhedron_3`, ...); faces of any degree are triangulated. See the oracle overload for the method.
///
/// \tparam FaceGraph a model of `FaceGraph`
/// \param mesh the input surface
/// \param options see the oracle overload; `options.oracle_options()` configures the oracle built
///        from `mesh` (orientation handling: by default closed shells are oriented by their nesting,
///        so hollow solids keep their cavities)
/// \param report if not null, receives per-iteration figures and the outcome
/// \param np optional named parameters: `vertex_point_map` (default `get(CGAL::vertex_point, mesh)`)
/// \throws Variational_implicit_3::Invalid_input_error for a mesh without usable faces,
///         non-finite coordinates, a flat mesh or one too small or too far from the origin for
///         doubles (see `clean_triangle_soup()` and the oracle overload), and for options out of range.
/// \throws Variational_implicit_3::Resource_error, Variational_implicit_3::Interrupted_error see the
///         oracle overload.
template <class FaceGraph, class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!Variational_implicit_3::internal::Is_mesh_oracle<FaceGraph>::value>>
Variational_implicit_function_3<typename Variational_implicit_3::internal::Oracle_default_traits<FaceGraph>::type>
make_variational_implicit(const FaceGraph& mesh,
                          const Variational_implicit_3::Fitting_options& options = Variational_implicit_3::Fitting_options(),
                          Variational_implicit_3::Fitting_report* report = nullptr,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename Variational_implicit_3::internal::Oracle_default_traits<FaceGraph>::type Gt;
  const auto start = std::chrono::steady_clock::now();
  const Variational_implicit_3::Mesh_oracle_3<Variational_implicit_3::Triangle_soup<Gt>, Gt> oracle(mesh, np, options.oracle_options());
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Variational_implicit_3::Fitting_report local;
  Variational_implicit_3::Fitting_report& r = report ? *report : local;
  auto f = make_variational_implicit(oracle, options, &r);
  r.seconds_oracle += build;
  r.seconds_total += build;
  return f;
}

} // namespace CGAL

#endif // CGAL_MAKE_VARIATIONAL_IMPLICIT_H
