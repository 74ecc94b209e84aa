// SPDX-License-Identifier: GPL-3.0-or-later
// Meshing a model for the tool (fit --mesh, csg, render; Surface_mesher only: `mesh` adds Mesh_3) and
// writing the result safely.
#ifndef VARIMP_MESH_OUTPUT_H
#define VARIMP_MESH_OUTPUT_H

#include "cli.h"
#include "output_file.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>
#include <CGAL/Variational_implicit_function_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Variational_implicit_3/internal/Reading/mesh_file_checks.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <string>

namespace varimp {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

/// The meshing flags every command that meshes accepts.
inline const std::map<std::string, int>& meshing_flags()
{
  static const std::map<std::string, int> flags{{"--facet-distance", 1}, {"--facet-size", 1}, {"--angle", 1}};
  return flags;
}

/// Surface_mesher criteria from the flags; relative lengths are fractions of the model's diagonal.
inline CGAL::Variational_implicit_3::Surface_meshing_options meshing_options(const Arguments& a, double diagonal)
{
  CGAL::Variational_implicit_3::Surface_meshing_options o;
  o.angle(a.real("--angle", 30.0));
  if(a.has("--facet-distance")) o.facet_distance(a.real("--facet-distance", 0) * diagonal);
  if(a.has("--facet-size")) o.facet_size(a.real("--facet-size", 0) * diagonal);
  if(a.has("--facet-distance") && !(o.facet_distance() > 0)) throw Usage_error("--facet-distance must be positive");
  if(a.has("--facet-size") && !(o.facet_size() > 0)) throw Usage_error("--facet-size must be positive");
  return o;
}

/// `check_output_path()` for a mesh, whose format comes from its extension.
inline void check_mesh_path(const std::string& path, const std::string& what)
{
  const std::string ext = CGAL::Variational_implicit_3::internal::file_extension(path);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
    throw Usage_error(what + " '" + path + "' has no mesh extension: use .off, .obj, .ply or .stl");
  check_output_path(path, what);
}

/// Writes `mesh` to `path` (format by extension), never leaving a partial file.
inline void write_mesh(const std::string& path, const Mesh& mesh)
{
  write_atomically(path, [&](const std::string& tmp) {
    if(!CGAL::IO::write_polygon_mesh(tmp, mesh, CGAL::parameters::stream_precision(17)))
      throw CGAL::Variational_implicit_3::IO_error("cannot write mesh '" + path + "' (unknown extension? use .off, .obj, .ply or .stl)");
  });
}

} // namespace varimp

#endif
