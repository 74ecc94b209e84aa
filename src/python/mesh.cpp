// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module's Function.mesh(): the zero set by Surface_mesher or Mesh_3, as `varimp mesh`
// (and `varimp csg`) mesh it. Apart from the rest: it is the one translation unit that parses Mesh_3.
#include "python_function.h"
#include "run_interruptible.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>
#include <CGAL/Variational_implicit_3/mesh_implicit.h>

#include <atomic>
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

} // namespace

const char* default_mesher_name()
{
  return VI::default_implicit_mesher == VI::Implicit_mesher::mesh_3 ? "mesh3" : "surface";
}

py::tuple mesh_function(const Function& f, const std::string& mesher, double facet_distance, double facet_size,
                        double angle, int threads)
{
  if(mesher != "surface" && mesher != "mesh3") throw py::value_error("mesher takes \"surface\" or \"mesh3\", not \"" + mesher + "\"");
  if(threads < 0) throw py::value_error("threads must not be negative");
  VI::Surface_meshing_options o;
  o.angle(angle);
  if(checked_length(facet_distance, "facet_distance") > 0) o.facet_distance(facet_distance * f.diagonal());
  if(checked_length(facet_size, "facet_size") > 0) o.facet_size(facet_size * f.diagonal());
  // A composite's default facet distance is a quarter of its coarser operand's tolerance, as for one model.
  if(!f.fitted() && o.facet_distance() <= 0 && f.tolerance_length() > 0) o.facet_distance(0.25 * f.tolerance_length());
  std::atomic<bool> cancel{false};
  o.cancel_flag(&cancel);
  const Mesh_arrays a = run_interruptible(cancel, [&] {
    const VI::internal::Thread_limit limit(threads);
    if(const Fitted* fitted = f.fitted())
      return mesh_of(VI::internal::meshing_function<K>(fitted->model(), o), mesher == "mesh3", o);
    return mesh_of(f.implicit(), mesher == "mesh3", o);
  });
  return mesh_arrays(a.points, a.triangles);
}

} // namespace varimp_python
