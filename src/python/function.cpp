// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module's function object: evaluation, the model's data, .vif files, interpolation of
// scattered constraints, and CSG / morphing.
#include "python_function.h"

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/Implicit_csg.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace varimp_python {

namespace VI = CGAL::Variational_implicit_3;

namespace {

Any_implicit any_of(const Fitted& f)
{
  return Any_implicit{[f](const K::Point_3& p) { return f(p); }, f.bounding_sphere(), f.inner_points()};
}

} // namespace

Function::Function(Fitted f) : implicit_(any_of(f))
{
  // f(x) = s g((x - o) / s) with g(u) = sum w |u - c|^3 + b + a.u is, in user coordinates,
  // sum (w / s^2) |x - (o + s c)|^3 + a.x + (s b - a.o).
  const VI::Cubic_rbf_model& m = f.model();
  auto centers = std::make_shared<std::vector<double>>(3 * m.size());
  auto weights = std::make_shared<std::vector<double>>(m.size());
  for(std::size_t i = 0; i < m.size(); ++i) {
    (*centers)[3 * i] = m.origin[0] + m.scale * m.cx[i];
    (*centers)[3 * i + 1] = m.origin[1] + m.scale * m.cy[i];
    (*centers)[3 * i + 2] = m.origin[2] + m.scale * m.cz[i];
    (*weights)[i] = m.weights[i] / (m.scale * m.scale);
  }
  centers_ = std::move(centers);
  weights_ = std::move(weights);
  diagonal_ = m.scale;
  tolerance_ = m.tolerance * m.scale;
  fitted_.emplace(std::move(f));
}

Function::Function(Any_implicit composite, double diagonal, double tolerance)
  : implicit_(std::move(composite)), diagonal_(diagonal), tolerance_(tolerance)
{}

const Fitted& Function::require_fitted(const char* what) const
{
  if(!fitted_)
    throw py::type_error(std::string(what) +
                         " needs a fitted or interpolated function; a CSG or morph result has values and meshes only");
  return *fitted_;
}

std::vector<K::Point_3> to_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const char* what)
{
  const bool one = a.ndim() == 1 && a.shape(0) == 3;
  if(!one && !(a.ndim() == 2 && a.shape(1) == 3))
    throw py::value_error(std::string(what) + " must be an (n, 3) array of coordinates (or one point of 3)");
  const std::size_t n = one ? 1 : std::size_t(a.shape(0));
  const double* d = a.data();
  std::vector<K::Point_3> points;
  points.reserve(n);
  for(std::size_t i = 0; i < n; ++i) points.emplace_back(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return points;
}

std::vector<std::vector<std::size_t>> to_polygons(const py::object& faces)
{
  std::vector<std::vector<std::size_t>> polygons;
  auto index = [](long long v, std::size_t face) {
    if(v < 0) throw py::value_error("face " + std::to_string(face) + " has a negative vertex index");
    return std::size_t(v);
  };
  if(py::isinstance<py::array>(faces)) {
    const py::array raw = py::reinterpret_borrow<py::array>(faces);
    const char kind = raw.dtype().kind();
    if(kind != 'i' && kind != 'u')
      throw py::type_error("faces must be an integer array (any integer type), not of dtype " + std::string(py::str(raw.dtype())));
    if(raw.ndim() != 2 || raw.shape(1) < 3)
      throw py::value_error("faces must be an (m, k) array of vertex indices with k >= 3 (or a list of index lists)");
    const auto a = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(raw);
    if(!a) throw py::error_already_set();
    const std::size_t m = std::size_t(a.shape(0)), k = std::size_t(a.shape(1));
    const long long* d = a.data();
    polygons.resize(m);
    for(std::size_t f = 0; f < m; ++f) {
      polygons[f].resize(k);
      for(std::size_t j = 0; j < k; ++j) polygons[f][j] = index(d[f * k + j], f);
    }
    return polygons;
  }
  if(!py::isinstance<py::sequence>(faces) || py::isinstance<py::str>(faces))
    throw py::type_error("faces must be an (m, k) integer array or a list of index lists");
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(faces);
  polygons.reserve(seq.size());
  for(std::size_t f = 0; f < seq.size(); ++f) {
    const py::object face = seq[f];
    if(!py::isinstance<py::sequence>(face) && !py::isinstance<py::array>(face))
      throw py::type_error("face " + std::to_string(f) + " is not a list of vertex indices");
    std::vector<std::size_t> polygon;
    for(const py::handle v : face) {
      if(!PyIndex_Check(v.ptr())) throw py::type_error("face " + std::to_string(f) + " has an index that is not an integer");
      polygon.push_back(index(py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr())).cast<long long>(), f));
    }
    if(polygon.size() < 3) throw py::value_error("face " + std::to_string(f) + " has fewer than 3 vertices");
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

py::array read_only_view(const std::shared_ptr<const std::vector<double>>& data, std::size_t columns)
{
  // The capsule owns a copy of the shared pointer: the array keeps the data alive, whatever becomes
  // of the function.
  auto* keep = new std::shared_ptr<const std::vector<double>>(data);
  py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<const std::vector<double>>*>(p); });
  const py::ssize_t rows = py::ssize_t(data->size() / columns);
  py::array a = columns == 1 ? py::array(py::dtype::of<double>(), {rows}, {py::ssize_t(sizeof(double))}, data->data(), owner)
                             : py::array(py::dtype::of<double>(), {rows, py::ssize_t(columns)},
                                         {py::ssize_t(columns * sizeof(double)), py::ssize_t(sizeof(double))}, data->data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

namespace {

typedef py::array_t<double, py::array::c_style | py::array::forcecast> Points_array;

bool is_one_point(const Points_array& a) { return a.ndim() == 1; }

// Values for (n, 3) points as an (n,) array, or a float for one point of shape (3,).
template <class PerPoint>
py::object per_point_values(const Points_array& a, PerPoint value)
{
  const std::vector<K::Point_3> points = to_points(a, "points");
  py::array_t<double> out(py::ssize_t(points.size()));
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    VI::internal::parallel_for_ranges(points.size(), 64, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) o[i] = value(points[i]);
    });
  }
  if(is_one_point(a)) return py::float_(o[0]);
  return std::move(out);
}

py::object values(const Function& f, const Points_array& a)
{
  const Fitted* fitted = f.fitted();
  if(!fitted) return per_point_values(a, [&](const K::Point_3& p) { return f.implicit()(p); });
  // A fitted function evaluates as one batch, as `evaluate()` (and `varimp eval`) do: the same bits.
  const std::vector<K::Point_3> points = to_points(a, "points");
  py::array_t<double> out(py::ssize_t(points.size()));
  {
    double* o = out.mutable_data();
    py::gil_scoped_release release;
    fitted->evaluate(points, o);
  }
  if(is_one_point(a)) return py::float_(out.at(0));
  return std::move(out);
}

py::object gradients(const Function& f, const Points_array& a)
{
  const Fitted& fitted = f.require_fitted("gradient()");
  const std::vector<K::Point_3> points = to_points(a, "points");
  py::array_t<double> out({py::ssize_t(points.size()), py::ssize_t(3)});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    VI::internal::parallel_for_ranges(points.size(), 64, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) {
        const K::Vector_3 g = fitted.gradient(points[i]);
        o[3 * i] = g.x();
        o[3 * i + 1] = g.y();
        o[3 * i + 2] = g.z();
      }
    });
  }
  if(is_one_point(a)) return out[py::int_(0)];
  return std::move(out);
}

Function combined(VI::Csg_operation op, const Function& a, const Function& b, double parameter)
{
  VI::Implicit_csg_3<Any_implicit, Any_implicit>* made = nullptr;
  {
    // Construction seeds the result's inner points on a 32^3 grid: evaluations, without the GIL.
    py::gil_scoped_release release;
    made = new VI::Implicit_csg_3<Any_implicit, Any_implicit>(op, a.implicit(), b.implicit(), parameter);
  }
  const std::shared_ptr<const VI::Implicit_csg_3<Any_implicit, Any_implicit>> csg(made);
  Any_implicit any{[csg](const K::Point_3& p) { return (*csg)(p); }, csg->bounding_sphere(), csg->inner_points()};
  return Function(std::move(any), (std::max)(a.diagonal(), b.diagonal()),
                  (std::max)(a.tolerance_length(), b.tolerance_length()));
}

double relative_to_diagonal(const Function& a, const Function& b, double relative, const char* what)
{
  if(!(relative > 0) || !std::isfinite(relative)) throw py::value_error(std::string(what) + " must be a positive number");
  return relative * (std::max)(a.diagonal(), b.diagonal());
}

} // namespace

void bind_function(py::module_& m)
{
  py::class_<Function>(m, "Function", R"(A variational implicit function f (negative inside, zero on the surface).

Returned by fit(), interpolate() and load() (a fitted or interpolated function: values, gradients,
its centres and weights, save()), and by union(), intersection(), difference(), blend() and morph()
(a composite: values and meshes). Calls release the GIL: one function may be evaluated from several
threads at once.)")
      .def("__call__", &values, py::arg("points"),
           R"(f at points: an (n, 3) array gives an (n,) array, one point of shape (3,) a float.

A fitted function evaluates the points as one batch, exactly as the C++ evaluate() and `varimp eval`
(without --exact) do: a large batch builds the far field first (values within 1e-7 of the diagonal
of direct sums), a small one sums directly; later calls use the far field once it is built.)")
      .def("gradient", &gradients, py::arg("points"),
           "The gradient of f at points, by direct summation: (n, 3) for (n, 3), (3,) for one point.\n"
           "Fitted or interpolated functions only (TypeError for a composite).")
      .def("exact",
           [](const Function& f, const Points_array& a) {
             const Fitted& fitted = f.require_fitted("exact()");
             return per_point_values(a, [&](const K::Point_3& p) { return fitted.exact_value(p); });
           },
           py::arg("points"),
           "f at points by direct summation over every centre (never the far field), as `varimp eval --exact`.\n"
           "Fitted or interpolated functions only.")
      .def_property_readonly("bounding_sphere",
                             [](const Function& f) {
                               const K::Sphere_3 s = f.implicit().bounding_sphere();
                               const K::Point_3 c = s.center();
                               return py::make_tuple(py::make_tuple(c.x(), c.y(), c.z()), std::sqrt(s.squared_radius()));
                             },
                             "((x, y, z), radius): a sphere holding the zero set, where the meshers look for it.")
      .def_property_readonly("inner_points",
                             [](const Function& f) {
                               const auto& inner = f.implicit().inner_points();
                               py::array_t<double> a({py::ssize_t(inner.size()), py::ssize_t(3)});
                               for(std::size_t i = 0; i < inner.size(); ++i)
                                 for(int k = 0; k < 3; ++k) a.mutable_at(i, k) = inner[i][k];
                               return a;
                             },
                             "(k, 3) points where f < 0, at least one in each part of the inside (the meshers' seeds).")
      .def_property_readonly("centers", [](const Function& f) {
                               f.require_fitted("centers");
                               return read_only_view(f.user_centers(), 3);
                             },
                             R"((n, 3) read-only array: the radial basis centres c_i in user coordinates, where
f(x) = sum_i w_i |x - c_i|^3 + a.x + b. Computed once per function (the model keeps them normalized)
and shared by every array returned; it stays valid after the function is gone.)")
      .def_property_readonly("weights", [](const Function& f) {
                               f.require_fitted("weights");
                               return read_only_view(f.user_weights(), 1);
                             },
                             "(n,) read-only array: the weights w_i in user coordinates (see centers).")
      .def_property_readonly("polynomial",
                             [](const Function& f) {
                               const VI::Cubic_rbf_model& m = f.require_fitted("polynomial").model();
                               const auto& c = m.polynomial;
                               const double b = m.scale * c[0] - (c[1] * m.origin[0] + c[2] * m.origin[1] + c[3] * m.origin[2]);
                               return py::make_tuple(py::make_tuple(c[1], c[2], c[3]), b);
                             },
                             "((a_x, a_y, a_z), b): the linear part a.x + b of f in user coordinates (see centers).")
      .def_property_readonly("number_of_centers",
                             [](const Function& f) { return f.fitted() ? f.fitted()->number_of_centers() : std::size_t(0); },
                             "The number of centres (0 for a composite).")
      .def_property_readonly("tolerance",
                             [](const Function& f) { return f.require_fitted("tolerance").tolerance(); },
                             "The maximum error the fit reached, relative to its input's diagonal (0 if interpolated).")
      .def_property_readonly("diagonal", &Function::diagonal,
                             "The length relative lengths are fractions of: the input's bounding-box diagonal (the\n"
                             "larger operand's for a composite).")
      .def_property_readonly("is_composite", [](const Function& f) { return f.fitted() == nullptr; },
                             "True for a CSG or morph result.")
      .def("save",
           [](const Function& f, const std::string& path) { VI::write_VIF(path, f.require_fitted("save()")); },
           py::arg("path"), "Writes the function to a .vif model file (as `varimp fit -o` does). OSError if it cannot.")
      .def("mesh", &mesh_function, py::kw_only(), py::arg("mesher") = std::string(default_mesher_name()),
           py::arg("facet_distance") = 0.0, py::arg("facet_size") = 0.0, py::arg("angle") = 30.0, py::arg("threads") = 0,
           R"(The zero set as a triangle mesh: (vertices (n, 3) float64, faces (m, 3) int64), oriented outward.

As `varimp mesh` (and `varimp csg` for a composite): mesher "surface" (CGAL's Surface_mesher, the
default with CGAL 5) or "mesh3" (the boundary of a Mesh_3 volume mesh); facet_distance and facet_size
are fractions of the diagonal (0: the defaults, a quarter of the fit's tolerance and 1/50 of the
bounding sphere's diameter); angle the lowest facet angle in degrees. Ctrl-C stops it
(KeyboardInterrupt). ValueError if the mesher finds no surface or the criteria are out of range.)")
      .def("volume_mesh", &volume_mesh_function, py::kw_only(), py::arg("facet_distance") = 0.0,
           py::arg("facet_size") = 0.0, py::arg("angle") = 30.0, py::arg("cell_size") = 0.0,
           py::arg("cell_radius_edge_ratio") = 3.0, py::arg("threads") = 0,
           R"(Mesh_3's tetrahedral mesh of the inside (f < 0): (vertices, tetrahedra).

Returns (vertices (n, 3) float64, tetrahedra (t, 4) int64), as `varimp mesh --volume`: facet criteria as
mesh(), cell_size a fraction of the diagonal (0: the facet size), cell_radius_edge_ratio at least 2.
Ctrl-C stops it (KeyboardInterrupt); ValueError for criteria out of range or a function with no inside.)")
      .def("__or__", [](const Function& a, const Function& b) { return combined(VI::Csg_operation::union_, a, b, 0); },
           py::arg("other"), "f | g: union(f, g).")
      .def("__and__", [](const Function& a, const Function& b) { return combined(VI::Csg_operation::intersection, a, b, 0); },
           py::arg("other"), "f & g: intersection(f, g).")
      .def("__sub__", [](const Function& a, const Function& b) { return combined(VI::Csg_operation::difference, a, b, 0); },
           py::arg("other"), "f - g: difference(f, g).")
      .def("__repr__", [](const Function& f) {
        if(!f.fitted()) return std::string("<variational_implicit.Function: composite>");
        return "<variational_implicit.Function: " + std::to_string(f.fitted()->number_of_centers()) + " centres>";
      });

  m.def("_batch_evaluation_seconds",
        [](const Function& f, const Points_array& a) {
          const Fitted& fitted = f.require_fitted("_batch_evaluation_seconds()");
          const std::vector<K::Point_3> points = to_points(a, "points");
          py::gil_scoped_release release;
          const auto start = std::chrono::steady_clock::now();
          const std::vector<double> values = fitted.evaluate(points);
          return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        },
        py::arg("function"), py::arg("points"),
        "Seconds of the C++ batch evaluation (evaluate() of the points, converted beforehand) of a fitted\n"
        "function: the baseline the benchmark of f(points) compares with (benchmarks only).");

  m.def("load", [](const std::string& path) { return Function(VI::read_VIF<K>(path)); }, py::arg("path"),
        "Reads a .vif model file (any version the package reads). OSError if it cannot be read or is malformed.");

  m.def("interpolate",
        [](const Points_array& points, const py::array_t<double, py::array::c_style | py::array::forcecast>& values) {
          const std::vector<K::Point_3> p = to_points(points, "points");
          if(values.ndim() != 1 || std::size_t(values.shape(0)) != p.size())
            throw py::value_error("values must be an (n,) array with one value per point");
          const std::vector<double> h(values.data(), values.data() + p.size());
          py::gil_scoped_release release;
          return Function(Fitted(p, h));
        },
        py::arg("points"), py::arg("values"),
        R"(The variational interpolant of scattered constraints: f(points[i]) = values[i] (Turk and O'Brien).

points an (n, 3) array, values (n,). Points closer than 1e-5 of their diagonal are merged (mean value).
ValueError for fewer than 4 points apart, coplanar points, contradictory duplicates or non-finite
numbers; NumericalError for a numerically singular system.)");

  const char* operand_doc = " a and b are Functions (fitted, interpolated or composite); the result evaluates and meshes.";
  m.def("union",
        [](const Function& a, const Function& b) { return combined(VI::Csg_operation::union_, a, b, 0); },
        py::arg("a"), py::arg("b"), (std::string("Inside either: min(f_a, f_b).") + operand_doc).c_str());
  m.def("intersection",
        [](const Function& a, const Function& b) { return combined(VI::Csg_operation::intersection, a, b, 0); },
        py::arg("a"), py::arg("b"), (std::string("Inside both: max(f_a, f_b).") + operand_doc).c_str());
  m.def("difference",
        [](const Function& a, const Function& b) { return combined(VI::Csg_operation::difference, a, b, 0); },
        py::arg("a"), py::arg("b"), (std::string("Inside a, outside b: max(f_a, -f_b).") + operand_doc).c_str());
  m.def("blend",
        [](const Function& a, const Function& b, double radius) {
          return combined(VI::Csg_operation::blend, a, b, relative_to_diagonal(a, b, radius, "the blend radius"));
        },
        py::arg("a"), py::arg("b"), py::arg("radius"),
        (std::string("A smooth union rounding the crease within about radius, a fraction of the larger diagonal "
                     "(as `varimp csg blend --radius`).") + operand_doc).c_str());
  m.def("morph",
        [](const Function& a, const Function& b, double t) { return combined(VI::Csg_operation::morph, a, b, t); },
        py::arg("a"), py::arg("b"), py::arg("t"),
        (std::string("The morph (1 - t) f_a + t f_b: a at t = 0, b at t = 1.") + operand_doc).c_str());
}

} // namespace varimp_python
