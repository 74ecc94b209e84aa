// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// Pictures of a model (its zero set meshed coarsely with Surface_mesher, shaded with f's gradient)
// and of a mesh file, for varimp render and fit --montage.
#ifndef VARIMP_RENDER_MODEL_H
#define VARIMP_RENDER_MODEL_H

#include "mesh_output.h"
#include "render.h"

#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

namespace varimp {

/// The zero set of `f` as a renderable mesh: Surface_mesher at facet size `facet_size` and distance
/// `facet_size / 10` (fractions of the model's diagonal), vertex normals from the gradient of f.
inline Render_mesh render_mesh_of(const CGAL::Variational_implicit_function_3<Kernel>& f, double facet_size = 0.012)
{
  const double diag = f.model().scale;
  Mesh mesh;
  CGAL::Variational_implicit_3::mesh_implicit_surface(
      f, mesh,
      CGAL::Variational_implicit_3::Surface_meshing_options().facet_size(facet_size * diag).facet_distance(facet_size * diag / 10));
  Render_mesh r;
  std::vector<std::size_t> id(mesh.number_of_vertices());
  for(auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    id[v] = r.points.size();
    r.points.push_back({{p.x(), p.y(), p.z()}});
    const auto g = f.gradient(p);
    r.normals.push_back(v_unit({{g.x(), g.y(), g.z()}}));
  }
  for(auto fc : mesh.faces()) {
    auto h = mesh.halfedge(fc);
    r.triangles.push_back({{id[mesh.source(h)], id[mesh.target(h)], id[mesh.target(mesh.next(h))]}});
  }
  return r;
}

/// A mesh file (read as a soup) with area-weighted vertex normals (`flat`: face normals).
inline Render_mesh render_mesh_of_file(const std::string& path, bool flat)
{
  const auto soup = CGAL::Variational_implicit_3::read_triangle_soup<Kernel>(path);
  Render_mesh r;
  for(const auto& p : soup.points) r.points.push_back({{p.x(), p.y(), p.z()}});
  r.triangles = soup.triangles;
  if(!flat) {
    r.normals.assign(r.points.size(), V3{{0, 0, 0}});
    for(const auto& t : r.triangles) {
      const V3 n = v_cross(v_sub(r.points[t[1]], r.points[t[0]]), v_sub(r.points[t[2]], r.points[t[0]]));
      for(std::size_t k : t)
        for(int d = 0; d < 3; ++d) r.normals[k][d] += n[d];
    }
    for(V3& n : r.normals) n = v_unit(n);
  }
  return r;
}

} // namespace varimp

#endif
