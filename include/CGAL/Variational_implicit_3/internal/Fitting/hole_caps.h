// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A cap over each hole of a triangle soup, to tell which points lie over a hole rather than by the
// surface: for each set of connected boundary edges, the fan from the edges' centre (their
// midpoints weighted by length) over every edge of the set.
//
// A fan is not the smoothest cap (CGAL's triangulate_hole_polyline gives a minimal one), but it
// needs no order along the rim, so it takes the rims of broken soups as they come (pinched
// vertices where loops meet, loops that do not close), in time linear in the rims' size; what it
// is for is only the region a hole's filling occupies. Loops that meet at a vertex make one set
// and share one centre.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_HOLE_CAPS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_HOLE_CAPS_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Fans over holes as a triangle soup: the surface's points, then one centre per hole.
struct Hole_caps
{
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// The fans over the holes of the surface that `sampler` samples, whose points are `points`; no
/// triangle where the surface has no boundary edge.
inline Hole_caps hole_caps(const std::vector<Vec3>& points, const Surface_sampler& sampler)
{
  const std::vector<Surface_sampler::Edge>& edges = sampler.boundary_edges();
  Union_find holes(points.size());
  for(const auto& e : edges) holes.unite(e.a, e.b);
  std::vector<Vec3> weighted_sum(points.size(), Vec3{{0, 0, 0}});
  std::vector<double> length(points.size(), 0);
  for(const auto& e : edges) {
    const std::size_t h = holes.find(e.a);
    const double l = std::sqrt(squared_distance(points[e.a], points[e.b]));
    weighted_sum[h] = add_scaled(weighted_sum[h], l / 2, add_scaled(points[e.a], 1, points[e.b]));
    length[h] += l;
  }
  Hole_caps caps{points, {}};
  std::vector<std::size_t> centre(points.size(), std::size_t(-1));
  for(const auto& e : edges) {
    const std::size_t h = holes.find(e.a);
    if(!(length[h] > 0)) continue;  // a set of zero-length edges covers nothing
    if(centre[h] == std::size_t(-1)) {
      centre[h] = caps.points.size();
      caps.points.push_back(add_scaled(Vec3{{0, 0, 0}}, 1 / length[h], weighted_sum[h]));
    }
    caps.triangles.push_back({{centre[h], e.a, e.b}});
  }
  return caps;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_HOLE_CAPS_H
