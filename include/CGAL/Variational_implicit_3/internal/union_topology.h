// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The topology of the solid a closed manifold bounds where its sheets cross (legs through one
// another, knees that touch), which is not the surface's: CGAL's camel has the Euler characteristic
// 2 as a surface, but its knees touch, and its solid has a handle there (0). CGAL's autorefinement
// cuts the sheets along their crossings and removes the patches inside the solid; the surface left
// has the solid's topology. Used by the fit's topology check (Fitting/topology_to_keep.h) and by
// `varimp compare`.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_UNION_TOPOLOGY_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_UNION_TOPOLOGY_H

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
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// The share of an input's area its faces with the inside on both sides may take, and its topology
/// still be its surface's (horse: 1.6e-5; beast's limbs through its body: 1.4e-3).
constexpr double inner_sheets_area = 1e-4;

/// The topology of a closed surface: Euler characteristic and connected components.
struct Union_topology
{
  long euler = 0;
  std::size_t components = 0;
};

/// The topology of the surface of the solid that `triangles` (indices into `points`, oriented with
/// the inside behind, a closed manifold whose sheets cross) bound, by CGAL's autorefinement
/// (`Polygon_mesh_processing::experimental::autorefine_and_remove_self_intersections`, CGAL 5.5).
/// Trusted only if the autorefinement reports success, its surface is closed, and its area is
/// `separating_area` (the area of the triangles that separate the inside from the outside, in the
/// units of `points`) within 2% of `total_area`: on some meshes Debian's CGAL 5.5 returns a few
/// stray triangles (CGAL's elk and cow, whose sheets do not cross), and it throws on triple
/// crossings (beast). Empty otherwise, and for degenerate triangles, which it does not accept:
/// pass the input's own points (the oracle's, from which degenerate triangles were dropped), not
/// rounded ones.
template <class Point_3>
std::optional<Union_topology> union_topology(const std::vector<Point_3>& points,
                                             const std::vector<std::array<std::size_t, 3>>& triangles,
                                             double separating_area, double total_area)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  std::vector<K::Point_3> corners;
  corners.reserve(points.size());
  for(const auto& p : points) corners.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  for(const auto& t : triangles)
    if(CGAL::collinear(corners[t[0]], corners[t[1]], corners[t[2]])) return std::nullopt;
  Mesh m;
  try {
    if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles)) return std::nullopt;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(corners, triangles, m);
    if(!CGAL::Polygon_mesh_processing::experimental::autorefine_and_remove_self_intersections(m)) return std::nullopt;
  } catch(const std::exception&) {  // CGAL::Failure_exception: "Non-handled triple intersection", and the like
    return std::nullopt;
  }
  if(num_faces(m) == 0 || !CGAL::is_closed(m) ||
     !(std::abs(CGAL::Polygon_mesh_processing::area(m) - separating_area) <= 0.02 * total_area))
    return std::nullopt;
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
  return Union_topology{s.euler_characteristic(faces.size()), s.number_of_components};
}

/// `triangles` with those whose sign (+1 or -1, the oracle's orientation) is negative turned.
inline std::vector<std::array<std::size_t, 3>> oriented_triangles(std::vector<std::array<std::size_t, 3>> triangles,
                                                                  const std::vector<signed char>& signs)
{
  for(std::size_t i = 0; i < triangles.size(); ++i)
    if(signs[i] < 0) std::swap(triangles[i][1], triangles[i][2]);
  return triangles;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_UNION_TOPOLOGY_H
