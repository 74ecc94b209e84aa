// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology a fit's checked meshes must have: the input's where its faces bound the solid, the
// solid's where its sheets cross. A closed manifold whose sheets cross (legs through one another, a
// tail pushed into a body) bounds a solid whose surface is not the input's: CGAL's camel has the
// Euler characteristic 2 as a surface, but its knees touch, and its solid has a handle there (0).
// CGAL's autorefinement cuts the sheets along their crossings and keeps the solid's outer patches;
// that surface's Euler characteristic and components are the topology to keep.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_TOPOLOGY_TO_KEEP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_TOPOLOGY_TO_KEEP_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <exception>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Whether a fit's checked meshes must have a topology, and which (Fitting_topology::kept).
struct Topology_to_keep
{
  bool keep = false;         ///< the input has a topology to keep
  bool of_union = false;     ///< it is the union's of the input's crossing sheets (below), not the input's
  long union_euler = 0;      ///< that union's surface: Euler characteristic
  std::size_t union_components = 0; ///< and components
};

/// The surface of the solid a closed, manifold input bounds where its sheets cross, if CGAL's
/// autorefinement (`Polygon_mesh_processing::experimental::autorefine_and_remove_self_intersections`,
/// CGAL 5.5) resolves the crossings: the input's triangles as the oracle orients them, cut along
/// their intersections, the patches inside the solid removed. Its topology is trusted only if it
/// reports success, is closed, and its area is the area of the input's separating triangles
/// (`separating_area`, within 2% of the input's total area): on some clean meshes (CGAL's elk, cow)
/// Debian's CGAL 5.5 returns a few stray triangles, and on triple crossings (beast) it throws.
template <class Oracle>
bool union_topology(const Fitting_context<Oracle>& c, double separating_area, double total_area, Topology_to_keep& t)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  const auto& triangles = c.oracle.triangles();
  const auto& signs = c.oracle.triangle_signs();
  std::vector<K::Point_3> points;
  points.reserve(c.points.size());
  for(const Vec3& p : c.points) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::array<std::size_t, 3>> oriented(triangles.begin(), triangles.end());
  for(std::size_t i = 0; i < oriented.size(); ++i)
    if(signs[i] < 0) std::swap(oriented[i][1], oriented[i][2]);
  Mesh m;
  try {
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(oriented)) return false;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, oriented, m);
    if(!CGAL::Polygon_mesh_processing::experimental::autorefine_and_remove_self_intersections(m)) return false;
  } catch(const std::exception&) {  // CGAL::Failure_exception: "Non-handled triple intersection", and the like
    return false;
  }
  if(num_faces(m) == 0 || !CGAL::is_closed(m) ||
     !(std::abs(CGAL::Polygon_mesh_processing::area(m) - separating_area) <= 0.02 * total_area))
    return false;
  m.collect_garbage();
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(num_faces(m));
  for(const auto f : m.faces()) {
    std::array<std::size_t, 3> ids;
    std::size_t k = 0;
    for(const auto v : vertices_around_face(m.halfedge(f), m)) ids[k++] = std::size_t(v);
    faces.push_back(ids);
  }
  const Soup_topology s = analyze_soup(m.number_of_vertices(), [&](std::size_t i) {
    const K::Point_3& p = m.point(Mesh::Vertex_index(Mesh::size_type(i)));
    return std::array<double, 3>{{p.x(), p.y(), p.z()}};
  }, faces);
  t.of_union = true;
  t.union_euler = s.euler_characteristic(faces.size());
  t.union_components = s.number_of_components;
  return true;
}

/// A manifold input's own topology is kept where its faces all separate its inside from its outside
/// (`no_inner_sheets`); a closed one whose sheets cross keeps the topology of their union, where
/// that union can be computed (union_topology()); other inputs keep none.
template <class Oracle>
Topology_to_keep topology_to_keep(const Fitting_context<Oracle>& c, const Surface_sampler& sampler, bool no_inner_sheets)
{
  Topology_to_keep t;
  const Mesh_facts& input = c.report.input;
  if(!input.manifold()) return t;
  t.keep = no_inner_sheets || (input.closed && union_topology(c, sampler.area(), sampler.total_area(), t));
  return t;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_TOPOLOGY_TO_KEEP_H
