// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module's fit() and sign(): a mesh (arrays or a file) to a fitted function, and the
// oracle's answers at points.
#include "fitting_report_json.h"
#include "python_function.h"
#include "run_interruptible.h"

#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/make_variational_implicit.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <optional>
#include <string>

namespace varimp_python {

namespace VI = CGAL::Variational_implicit_3;
typedef VI::Mesh_oracle_3<VI::Triangle_soup<K>, K> Oracle;

namespace {

VI::Mesh_oracle_options oracle_options(const std::string& orientation)
{
  VI::Orientation_handling m;
  if(VI::orientation_from_string(orientation, m)) return VI::Mesh_oracle_options().orientation(m);
  throw py::value_error("orientation takes \"nesting\", \"per-component\", \"global\" or \"as-given\", not \"" + orientation + "\"");
}

// The input of a fit or a query: a file's path (str or os.PathLike), or vertices and faces.
struct Mesh_input
{
  std::optional<std::string> path;
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
};

Mesh_input mesh_input(const py::object& mesh, const py::object& faces)
{
  Mesh_input in;
  if(py::isinstance<py::str>(mesh) || py::hasattr(mesh, "__fspath__")) {
    if(!faces.is_none()) throw py::type_error("give either a mesh file's path or vertices and faces, not a path and faces");
    in.path = py::str(py::module_::import("os").attr("fspath")(mesh)).cast<std::string>();
    return in;
  }
  if(faces.is_none()) throw py::type_error("vertices need their faces: fit(vertices, faces, ...) or fit(path, ...)");
  const auto vertices = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(mesh);
  if(!vertices) throw py::type_error("vertices must be an (n, 3) float array (or give a mesh file's path)");
  if(vertices.ndim() != 2) throw py::value_error("vertices must be an (n, 3) array of coordinates");
  in.points = to_points(vertices, "vertices");
  in.polygons = to_polygons(faces);
  return in;
}

// The oracle the input describes; a file is read as `varimp fit` reads it.
Oracle make_oracle(const Mesh_input& in, const VI::Mesh_oracle_options& options, const VI::Fitting_options* fitting)
{
  // A fit's memory estimate is checked before the oracle takes the memory.
  if(!in.path) {
    if(fitting) VI::internal::check_fitting_options(*fitting, in.polygons.size());
    return Oracle(in.points, in.polygons, options);
  }
  const VI::Triangle_soup<K> soup = VI::read_triangle_soup<K>(*in.path);
  if(fitting) VI::internal::check_fitting_options(*fitting, soup.triangles.size());
  return Oracle(soup, options);
}

py::object json_value(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

struct Fit_result
{
  std::unique_ptr<Fitted> f;
  VI::Fitting_report report;
};

py::tuple fit(const py::object& mesh, const py::object& faces, double tolerance, std::size_t max_centers,
              std::size_t max_iterations, double time_budget, double offset, unsigned long seed, int threads,
              std::size_t dense_limit, bool mesh_check, double thickening, const std::string& orientation,
              const py::object& callback)
{
  const auto start = std::chrono::steady_clock::now();
  VI::Fitting_options o;
  o.tolerance(tolerance).max_centers(max_centers).max_iterations(max_iterations).time_budget(time_budget).offset(offset);
  o.seed(seed).threads(threads).dense_limit(dense_limit).mesh_check(mesh_check).thickening(thickening);
  o.oracle_options(oracle_options(orientation));
  VI::internal::check_fitting_options(o);  // refuse bad options before reading a large mesh
  std::atomic<bool> cancel{false};
  o.cancel_flag(&cancel);
  // The callback runs on the fit's thread, with the GIL taken for it; its exception stops the fit
  // and is raised once the fit has returned.
  std::exception_ptr callback_error;
  if(!callback.is_none())
    o.callback([&](const VI::Fitting_iteration& it) {
      py::gil_scoped_acquire gil;
      try {
        const py::object answer = callback(json_value(varimp::json_text(varimp::iteration_json(it), -1)));
        if(answer.is_none()) return true;  // None, or anything true, goes on
        const int go = PyObject_IsTrue(answer.ptr());
        if(go < 0) throw py::error_already_set();
        return go == 1;
      } catch(...) {
        callback_error = std::current_exception();
        return false;
      }
    });
  const Mesh_input in = mesh_input(mesh, faces);
  Fit_result r = run_interruptible(cancel, [&] {
    Fit_result result;
    const auto t_oracle = std::chrono::steady_clock::now();
    const Oracle oracle = make_oracle(in, o.oracle_options(), &o);
    const double oracle_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_oracle).count();
    result.f = std::make_unique<Fitted>(CGAL::make_variational_implicit(oracle, o, &result.report));
    result.report.seconds_oracle += oracle_build;
    return result;
  });
  if(callback_error) std::rethrow_exception(callback_error);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const varimp::Json report = varimp::report_json(r.report, varimp::outcome_of(r.report, false), nullptr, total);
  return py::make_tuple(Function(std::move(*r.f)), json_value(varimp::json_text(report, -1)));
}

py::tuple sign(const py::object& mesh, const py::object& faces, const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
               const std::string& orientation)
{
  const VI::Mesh_oracle_options options = oracle_options(orientation);
  const Mesh_input in = mesh_input(mesh, faces);
  const std::vector<K::Point_3> q = to_points(points, "points");
  const std::size_t n = q.size();
  py::array_t<double> winding{py::ssize_t(n)}, distance{py::ssize_t(n)};
  py::array_t<bool> inside{py::ssize_t(n)};
  {
    double* w = winding.mutable_data();
    double* d = distance.mutable_data();
    bool* i = inside.mutable_data();
    py::gil_scoped_release release;
    const Oracle oracle = make_oracle(in, options, nullptr);
    const auto answers = oracle.queries(q);
    for(std::size_t k = 0; k < n; ++k) {
      w[k] = answers[k].winding_number;
      i[k] = answers[k].inside;
      d[k] = CGAL::to_double(answers[k].distance);
    }
  }
  return py::make_tuple(winding, inside, distance);
}

} // namespace

void bind_fit(py::module_& m)
{
  const VI::Fitting_options defaults;
  m.def("fit", &fit, py::arg("mesh"), py::arg("faces") = py::none(), py::kw_only(),
        py::arg("tolerance") = defaults.tolerance(), py::arg("max_centers") = defaults.max_centers(),
        py::arg("max_iterations") = defaults.max_iterations(), py::arg("time_budget") = defaults.time_budget(),
        py::arg("offset") = defaults.offset(), py::arg("seed") = defaults.seed(), py::arg("threads") = defaults.threads(),
        py::arg("dense_limit") = defaults.dense_limit(), py::arg("mesh_check") = defaults.mesh_check(),
        py::arg("thickening") = defaults.thickening(),
        py::arg("orientation") = std::string(VI::to_string(defaults.oracle_options().orientation())),
        py::arg("callback") = py::none(),
        R"(Fits a variational implicit function to a mesh: fit(vertices, faces, ...) or fit(path, ...).

vertices is an (n, 3) float array, faces an (m, k) integer array (any integer type, k >= 3) or a list
of index lists (faces of any degree, triangulated); path a mesh file (.off, .obj, .ply, .stl) read as
`varimp fit` reads it. The fit is that of `varimp fit` with the same options (Yngve & Turk's loop on
an AABB-tree / winding-number oracle): the zero set follows the surface within `tolerance` of the
bounding-box diagonal, f < 0 inside, and f approximates the signed distance near the surface.

Options (keywords): tolerance (1e-3), max_centers (50000), max_iterations (60), time_budget in seconds
(0: none), offset (0.01 of the diagonal), seed (0), threads (0: all), dense_limit (16000 to 32000 by the machine's memory),
mesh_check (True: convergence is confirmed on the meshed zero set), thickening (0.4: how far, in
tolerances, a sheet of a wall too thin for an offset may move outward to thicken it; 0: never), orientation ("nesting",
"per-component", "global" or "as-given"), callback (called after every iteration with its figures, a
dict as the report's "iterations" entries; returning False stops the fit with the best function so
far; an exception it raises stops the fit and is raised).

Returns (function, report): report is a dict with the fields of `varimp fit --report` (input facts,
parts, warnings, iterations, centers, max_error, converged, stop_reason, outcome, worst, seconds, ...;
no distance is infinite but an empty result's max_error, which is None).

The GIL is released while the fit runs. Ctrl-C raises KeyboardInterrupt within about a second.
Raises ValueError for options out of range and unusable meshes, OSError for unreadable files,
MemoryError when max_centers would need more memory than the machine has.)");

  m.def("sign", &sign, py::arg("mesh"), py::arg("faces"), py::arg("points"), py::kw_only(),
        py::arg("orientation") = std::string(VI::to_string(VI::Mesh_oracle_options().orientation())),
        R"(The oracle's answers at points: (winding_numbers, inside, distances), as `varimp sign`.

mesh and faces as for fit() (vertices and faces; or a path, with faces None); points an (n, 3) array.
winding_numbers are the raw generalized winding numbers as the faces give them (n,), inside the
flags after orientation handling (n,) bool, distances the unsigned distances to the surface (n,).)");
}

} // namespace varimp_python
