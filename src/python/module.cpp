// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module `variational_implicit`: the package's exceptions as Python ones, and its parts.
#include "python_function.h"

#include <CGAL/Variational_implicit_3/exceptions.h>

namespace {

namespace VI = CGAL::Variational_implicit_3;
namespace py = pybind11;

// The module's own exception classes: created once with the module and kept for its life (as
// CPython keeps its built-in ones).
PyObject* error_class = nullptr;
PyObject* numerical_error_class = nullptr;

PyObject* new_exception_class(py::module_& m, const char* name, const char* doc, PyObject* base)
{
  const std::string qualified = std::string("variational_implicit.") + name;
  PyObject* c = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, base, nullptr);
  if(!c) throw py::error_already_set();
  m.add_object(name, py::reinterpret_borrow<py::object>(c));
  return c;
}

} // namespace

PYBIND11_MODULE(variational_implicit, m)
{
  m.doc() = R"(Variational implicit surfaces from polygonal meshes (Yngve & Turk 2002) on CGAL.

    f, report = variational_implicit.fit(vertices, faces)   # or fit("mesh.obj")
    values = f(points)                                       # (n, 3) -> (n,), negative inside
    vertices, faces = f.mesh()                               # the zero set, by CGAL's mesher

Also interpolate() (scattered constraints), load() / Function.save() (.vif models), union(),
intersection(), difference(), blend() and morph() (composites that evaluate and mesh), sign() (the
mesh oracle's winding numbers and distances). Errors: ValueError for invalid input, OSError for files,
MemoryError when a computation would need more memory than the machine has, NumericalError (a
subclass of variational_implicit.Error) for a numerical breakdown, KeyboardInterrupt for Ctrl-C.)";
  m.attr("__version__") = VARIMP_VERSION;

  error_class = new_exception_class(m, "Error", "The base of the package's own errors.", PyExc_RuntimeError);
  numerical_error_class = new_exception_class(
      m, "NumericalError", "A numerical method failed where no fallback exists (a numerically singular system).", error_class);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const VI::Invalid_input_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch(const VI::IO_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch(const VI::Resource_error& e) {
      PyErr_SetString(PyExc_MemoryError, e.what());
    } catch(const VI::Numerical_error& e) {
      PyErr_SetString(numerical_error_class, e.what());
    } catch(const VI::Interrupted_error& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch(const VI::Error& e) {
      PyErr_SetString(error_class, e.what());
    }
  });

  // For the tests of the translation above: Numerical_error, for one, has no input that reaches it
  // through the public calls.
  m.def("_throw_for_test", [](const std::string& kind, const std::string& message) {
    if(kind == "invalid_input") throw VI::Invalid_input_error(message);
    if(kind == "io") throw VI::IO_error(message);
    if(kind == "resource") throw VI::Resource_error(message);
    if(kind == "numerical") throw VI::Numerical_error(message);
    if(kind == "interrupted") throw VI::Interrupted_error(message);
    throw VI::Error(message);
  }, "Throws the package's exception of `kind` (tests only).");

  varimp_python::bind_function(m);
  varimp_python::bind_fit(m);
}
