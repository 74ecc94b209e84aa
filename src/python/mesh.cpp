// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module's Function.mesh() and volume_mesh(): the zero set by Surface_mesher or Mesh_3,
// and Mesh_3's tetrahedra of the inside, as `varimp mesh` (and `varimp csg`) mesh them. Apart from the rest: it is the one translation unit that parses Mesh_3.
#include "python_function.h"
#include "run_interruptible.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>
#include <CGAL/Variational_implicit_3/mesh_implicit.h>

#include <atomic>
#include <map>
#include <cmath>
#include <string>

namespace varimp_python {

namespace VI = CGAL::Variational_implicit_3;

namespace {

struct Mesh_arrays
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

template <class BoundedImplicitFunction>
Mesh_arrays mesh_of(const BoundedImplicitFunction& f, bool mesh_3, const VI::Surface_meshing_options& o)
{
  CGAL::Surface_mesh<K::Point_3> mesh;
  if(mesh_3) VI::mesh_implicit_surface_with_mesh_3(f, mesh, o);
  else VI::mesh_implicit_surface(f, mesh, o);
  Mesh_arrays a;
  VI::internal::triangle_arrays(mesh, a.points, a.triangles);
  return a;
}

double checked_length(double relative, const char* what)
{
  if(!(relative >= 0) || !std::isfinite(relative))
    throw py::value_error(std::string(what) + " must be a fraction of the diagonal >= 0 (0: the default)");
  return relative;
}

// The facet criteria, relative lengths made the function's (as the tool's flags are).
VI::Surface_meshing_options meshing_options(const Function& f, double facet_distance, double facet_size, double angle)
{
  VI::Surface_meshing_options o;
  o.angle(angle);
  if(checked_length(facet_distance, "facet_distance") > 0) o.facet_distance(facet_distance * f.diagonal());
  if(checked_length(facet_size, "facet_size") > 0) o.facet_size(facet_size * f.diagonal());
  // A composite's default facet distance is a quarter of its coarser operand's tolerance, as for one model.
  if(!f.fitted() && o.facet_distance() <= 0 && f.tolerance_length() > 0) o.facet_distance(0.25 * f.tolerance_length());
  return o;
}

} // namespace

const char* default_mesher_name()
{
  return VI::default_implicit_mesher == VI::Implicit_mesher::mesh_3 ? "mesh3" : "surface";
}

namespace {

struct Volume_arrays
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 4>> tetrahedra;
};

// The complex's tetrahedra (those inside) and the vertices they use, numbered in order of use.
Volume_arrays volume_arrays(const VI::Implicit_c3t3& c3t3)
{
  Volume_arrays a;
  std::map<VI::Implicit_c3t3::Vertex_handle, std::size_t> index;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    std::array<std::size_t, 4> t;
    for(int k = 0; k < 4; ++k) {
      const auto v = c->vertex(k);
      const auto found = index.emplace(v, a.points.size());
      if(found.second) {
        const auto p = c3t3.triangulation().point(v);
        a.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
      }
      t[std::size_t(k)] = found.first->second;
    }
    a.tetrahedra.push_back(t);
  }
  return a;
}

} // namespace

py::tuple volume_mesh_function(const Function& f, double facet_distance, double facet_size, double angle, double cell_size,
                               double cell_radius_edge_ratio, int threads)
{
  if(threads < 0) throw py::value_error("threads must not be negative");
  VI::Surface_meshing_options o = meshing_options(f, facet_distance, facet_size, angle);
  if(checked_length(cell_size, "cell_size") > 0) o.cell_size(cell_size * f.diagonal());
  o.cell_radius_edge_ratio(cell_radius_edge_ratio);
  std::atomic<bool> cancel{false};
  o.cancel_flag(&cancel);
  const Volume_arrays a = run_interruptible(cancel, [&] {
    const VI::internal::Thread_limit limit(threads);
    if(const Fitted* fitted = f.fitted())
      return volume_arrays(VI::make_implicit_mesh_3(VI::internal::meshing_function<K>(fitted->model(), o), o));
    return volume_arrays(VI::make_implicit_mesh_3(f.implicit(), o));
  });
  return py::make_tuple(rows_array<double>(a.points), rows_array<std::int64_t>(a.tetrahedra));
}

py::tuple mesh_function(const Function& f, const std::string& mesher, double facet_distance, double facet_size,
                        double angle, int threads)
{
  if(mesher != "surface" && mesher != "mesh3") throw py::value_error("mesher takes \"surface\" or \"mesh3\", not \"" + mesher + "\"");
  if(threads < 0) throw py::value_error("threads must not be negative");
  VI::Surface_meshing_options o = meshing_options(f, facet_distance, facet_size, angle);
  std::atomic<bool> cancel{false};
  o.cancel_flag(&cancel);
  const Mesh_arrays a = run_interruptible(cancel, [&] {
    const VI::internal::Thread_limit limit(threads);
    if(const Fitted* fitted = f.fitted())
      return mesh_of(VI::internal::meshing_function<K>(fitted->model(), o), mesher == "mesh3", o);
    return mesh_of(f.implicit(), mesher == "mesh3", o);
  });
  return py::make_tuple(rows_array<double>(a.points), rows_array<std::int64_t>(a.triangles));
}

} // namespace varimp_python
