// SPDX-License-Identifier: GPL-3.0-or-later
// What the Python module's `Function` holds: a fitted or interpolated function, or a CSG / morph of
// such functions, behind one type-erased model of BoundedImplicitFunction_3 that the CSG operations
// compose and the meshers mesh.
#ifndef VARIMP_PYTHON_FUNCTION_H
#define VARIMP_PYTHON_FUNCTION_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Variational_implicit_function_3.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace varimp_python {

namespace py = pybind11;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Variational_implicit_function_3<K> Fitted;

/// Any implicit function with a bounding sphere and inner points (BoundedImplicitFunction_3), its
/// value behind a `std::function`: what `Implicit_csg_3` combines and the meshers mesh.
struct Any_implicit
{
  typedef K::FT FT;
  typedef K::Point_3 Point_3;
  typedef K::Sphere_3 Sphere_3;
  std::function<FT(const Point_3&)> value;
  Sphere_3 sphere;
  std::vector<Point_3> inner;

  FT operator()(const Point_3& p) const { return value(p); }
  Sphere_3 bounding_sphere() const { return sphere; }
  const std::vector<Point_3>& inner_points() const { return inner; }
};

/// The Python `Function`: a fitted (or interpolated) function, which evaluates, saves and exposes its
/// centres, or a composite, which evaluates and meshes. Copies are cheap (the data is shared).
class Function
{
public:
  /// A fitted or interpolated function; its centres and weights in user coordinates are computed
  /// once here (the model keeps them normalized, structure of arrays) and shared with the arrays
  /// that `centers` and `weights` return.
  explicit Function(Fitted f);
  /// A CSG or morph result: `diagonal` is the larger of its operands' (what relative lengths are
  /// fractions of), `tolerance` the coarser operand's in the functions' units (0: none).
  Function(Any_implicit composite, double diagonal, double tolerance);

  const Any_implicit& implicit() const { return implicit_; }
  /// The fitted function, or null for a composite.
  const Fitted* fitted() const { return fitted_ ? &*fitted_ : nullptr; }
  /// The fitted function; throws TypeError naming `what` for a composite.
  const Fitted& require_fitted(const char* what) const;
  double diagonal() const { return diagonal_; }
  double tolerance_length() const { return tolerance_; }

  const std::shared_ptr<const std::vector<double>>& user_centers() const { return centers_; }
  const std::shared_ptr<const std::vector<double>>& user_weights() const { return weights_; }

private:
  std::optional<Fitted> fitted_;
  Any_implicit implicit_;
  double diagonal_ = 1, tolerance_ = 0;
  std::shared_ptr<const std::vector<double>> centers_, weights_;
};

/// (n, 3) (or one point, (3,)) float array to points; throws ValueError naming `what` otherwise.
std::vector<K::Point_3> to_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, const char* what);

/// Faces as an (m, k) integer array (k >= 3, any integer type) or a sequence of index sequences
/// (polygons of any degree) to index lists; TypeError / ValueError otherwise.
std::vector<std::vector<std::size_t>> to_polygons(const py::object& faces);

/// A read-only 1-D or 2-D float array viewing `data`, which it keeps alive.
py::array read_only_view(const std::shared_ptr<const std::vector<double>>& data, std::size_t columns);

/// Rows of N numbers (mesh vertices, triangles, tetrahedra) as an (n, N) array of T.
template <class T, class S, std::size_t N>
py::array_t<T> rows_array(const std::vector<std::array<S, N>>& rows)
{
  py::array_t<T> a({py::ssize_t(rows.size()), py::ssize_t(N)});
  T* d = a.mutable_data();
  for(std::size_t i = 0; i < rows.size(); ++i)
    for(std::size_t k = 0; k < N; ++k) d[N * i + k] = T(rows[i][k]);
  return a;
}

// The parts of the module, each in its own translation unit (CGAL's meshers and the fitter are heavy).
void bind_function(py::module_& m);
void bind_fit(py::module_& m);
/// The default mesher's name for `f.mesh()`: "surface" with CGAL 5, "mesh3" from CGAL 6 (mesh.cpp).
const char* default_mesher_name();
/// `f.mesh(...)`: the zero set by Surface_mesher or Mesh_3 (mesh.cpp).
py::tuple mesh_function(const Function& f, const std::string& mesher, double facet_distance, double facet_size,
                        double angle, int threads);
/// `f.volume_mesh(...)`: Mesh_3's tetrahedra of the inside (mesh.cpp).
py::tuple volume_mesh_function(const Function& f, double facet_distance, double facet_size, double angle, double cell_size,
                               double cell_radius_edge_ratio, int threads);

} // namespace varimp_python

#endif
