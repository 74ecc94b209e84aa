// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The variational implicit function f(x) = sum_i w_i |x - c_i|^3 + a.x + b (the 3D generalization of
// thin-plate interpolation), as a functor that models CGAL's implicit-function concept.

#ifndef CGAL_VARIATIONAL_IMPLICIT_FUNCTION_3_H
#define CGAL_VARIATIONAL_IMPLICIT_FUNCTION_3_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/Evaluation_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Chebyshev_far_field.h>
#include <CGAL/Variational_implicit_3/internal/morton_order.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_sum_in_halves.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/Interpolation_report.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/interpolate_constraints.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/number_utils.h>

#include <array>
#include <atomic>
#include <cmath>
#include <iterator>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {

/// \ingroup PkgVariationalImplicit3Ref
///
/// A smooth implicit function defined by radial basis functions φ(r) = r³ and a linear polynomial:
/// f(x) = Σᵢ wᵢ‖x − cᵢ‖³ + a·x + b, negative inside. It is the variational (thin-plate energy
/// minimizing) interpolant of its constraints, and, when produced by `make_variational_implicit()`,
/// approximates the signed distance to the input mesh near its surface, in the input's units.
///
/// The functor models the implicit-function concept of CGAL's meshers (`FT operator()(Point_3)`):
/// pass it to `Implicit_surface_3` / `make_surface_mesh()` or to
/// `Labeled_mesh_domain_3::create_implicit_mesh_domain()`. It is cheap to copy (the data is shared and
/// immutable) and all its member functions are thread-safe.
///
/// Internally the centres live in normalized coordinates (the input's bounding box centred at the
/// origin with unit diagonal) for conditioning; every member answers in the user's coordinates.
///
/// Evaluation: values are those of direct summation to within `error_bound()` (a fraction of the
/// diagonal, default 1e-7), up to direct summation's own rounding. A function of many centres that
/// is evaluated many times (meshing: millions of calls) switches to its far field: an octree whose
/// cells interpolate the part of the sum due to centres away from them, built once and shared by
/// copies (see `Variational_implicit_3::Evaluation_options` for when; calls 3-5x faster at
/// 6,000-18,000 centres, 17x at 50,000, and their cost hardly grows with the centres). Gradients, and
/// `exact_value()` and `exact_value_and_gradient()`, always sum directly.
/// A single-point call on a function of 12,000 centres or more sums the two halves of its centres
/// on two cores when the machine has them and TBB's parallelism limit allows two threads (the
/// meshers ask one point at a time; meshing measured 1.1-1.24x faster at 15,000-16,000 centres); the
/// result is the same bits either way, and `evaluate()`, parallel over its points, gives exactly
/// the values of `operator()`.
///
/// \tparam Gt a geometric traits class (a CGAL kernel) whose number type has a square root and
///         converts to `double`; default `Exact_predicates_inexact_constructions_kernel`.
template <class Gt = Exact_predicates_inexact_constructions_kernel>
class Variational_implicit_function_3
{
  static_assert(!std::is_same<typename Algebraic_structure_traits<typename Gt::FT>::Sqrt, Null_functor>::value,
                "Variational_implicit_function_3 needs a kernel whose number type has a square root "
                "(for example Exact_predicates_inexact_constructions_kernel); exact-constructions kernels "
                "such as Epeck are not supported");

public:
  /// \name Types
  /// @{
  typedef Gt Geom_traits;                   ///< the geometric traits
  typedef typename Gt::FT FT;               ///< number type
  typedef typename Gt::Point_3 Point_3;     ///< point type
  typedef typename Gt::Vector_3 Vector_3;   ///< vector type
  typedef typename Gt::Sphere_3 Sphere_3;   ///< sphere type
  typedef Variational_implicit_3::Cubic_rbf_model Model;  ///< the plain data behind the function
  /// @}

  /// \name Creation
  /// @{

  /// Builds the function from its plain data (as produced by the fitting or read from a .vif file).
  /// \throws Variational_implicit_3::Invalid_input_error if the data is inconsistent (array sizes,
  ///         non-finite numbers, a non-positive scale).
  ///
  /// \param model the centres, weights, polynomial, normalization, bounding sphere and inner points
  /// \param options how to evaluate (error bound of the far-field evaluation, when to use it).
  /// \throws Variational_implicit_3::Invalid_input_error also for a negative or non-finite error bound.
  explicit Variational_implicit_function_3(Model model,
                                           const Variational_implicit_3::Evaluation_options& options = {})
    : data_(std::make_shared<const Data>(checked(std::move(model)), checked(options)))
  {}

  /// Interpolates scattered constraints: the function takes the value `values[i]` at `points[i]`
  /// (Turk and O'Brien's variational implicit surfaces). Points with exactly the same coordinates and
  /// the same value are merged; so are points closer than 1e-5 of the points' bounding-box diagonal,
  /// whatever their values, into one that takes their mean value (closer points make the system
  /// unsolvable in double precision). Both are counted in `report`, whose residual covers every
  /// point given.
  ///
  /// \tparam PointRange a range of `Point_3`
  /// \tparam ValueRange a range of numbers convertible to `double`
  /// \param points where the values are prescribed
  /// \param values the value at each point (negative inside)
  /// \param report if not null, receives what the solve did (merged duplicates, residual, method).
  /// \throws Variational_implicit_3::Invalid_input_error for fewer than 4 points apart, points
  ///         that are all coplanar, duplicate points with different values, non-finite numbers, or
  ///         ranges of different sizes.
  /// \throws Variational_implicit_3::Numerical_error if the system is numerically singular.
  template <class PointRange, class ValueRange>
  Variational_implicit_function_3(const PointRange& points, const ValueRange& values,
                                  Variational_implicit_3::Interpolation_report* report = nullptr)
    : Variational_implicit_function_3(interpolate(points, values, report))
  {}
  /// @}

  /// \name Evaluation
  /// @{

  /// The value f(p): negative inside, positive outside, zero on the surface.
  FT operator()(const Point_3& p) const { return value(p, false); }

  /// The gradient ∇f(p) (in the user's coordinates; near the surface its length is about 1).
  Vector_3 gradient(const Point_3& p) const { return value_and_gradient(p).second; }

  /// f(p) and ∇f(p) in one pass over the centres.
  std::pair<FT, Vector_3> value_and_gradient(const Point_3& p) const
  {
    const Data& d = *data_;
    const std::array<double, 3> u = d.normalize(p);
    const Variational_implicit_3::internal::Value_and_gradient g = d.normalized_value_and_gradient(u[0], u[1], u[2]);
    return std::make_pair(FT(d.model.scale * g.value), Vector_3(FT(g.gx), FT(g.gy), FT(g.gz)));
  }

  /// f(p) by direct summation over all centres (never the far field), whatever the size.
  FT exact_value(const Point_3& p) const { return value(p, true); }

  /// f(p) and ∇f(p) by direct summation over all centres (as `value_and_gradient()`: gradients
  /// always sum directly).
  std::pair<FT, Vector_3> exact_value_and_gradient(const Point_3& p) const { return value_and_gradient(p); }

  /// Evaluates f at every point of `points` and writes the values to `out`, in order. Runs in
  /// parallel when TBB is available; the values are those of `operator()`.
  /// \tparam PointRange a random-access range of `Point_3`
  template <class PointRange, class OutputIterator>
  OutputIterator evaluate(const PointRange& points, OutputIterator out) const
  {
    const std::vector<FT> values = evaluate(points);
    return std::copy(values.begin(), values.end(), out);
  }

  /// Evaluates f at every point of `points`, in parallel when TBB is available. A batch knows the
  /// work ahead: it uses the far field when the function already has one, or when the batch alone
  /// earns its build back (at least twice `Evaluation_options::far_field_after()` points; the far
  /// field is then built first and the points visited along a Morton curve, which keeps its cells in
  /// the cache); otherwise it sums directly and its points count toward the switch of later calls.
  template <class PointRange>
  std::vector<FT> evaluate(const PointRange& points) const
  {
    const Data& d = *data_;
    const std::size_t n = std::size(points);
    std::vector<std::array<double, 3>> u;
    u.reserve(n);
    for(const auto& p : points) u.push_back(d.normalize(p));
    std::vector<FT> values(n);
    const bool far = d.batch_uses_tree(n);
    std::vector<std::size_t> order;
    if(far) {
      const auto& b = d.model.bounding_sphere;
      const double r = b[3] / d.model.scale;
      std::array<double, 3> lo;
      for(int a = 0; a < 3; ++a) lo[a] = (b[a] - d.model.origin[a]) / d.model.scale - r;
      order = Variational_implicit_3::internal::morton_order(n, [&](std::size_t i) { return u[i]; }, lo, 2 * r);
    }
    Variational_implicit_3::internal::parallel_for_ranges(n, 64, [&](std::size_t b, std::size_t e) {
      for(std::size_t k = b; k < e; ++k) {
        const std::size_t i = far ? order[k] : k;
        values[i] = FT(d.model.scale * d.normalized_value_by(u[i][0], u[i][1], u[i][2], far));
      }
    });
    return values;
  }
  /// @}

  /// \name Queries
  /// @{

  /// A sphere enclosing the region the function was fitted over (and its zero set), in user
  /// coordinates, for the meshers.
  Sphere_3 bounding_sphere() const
  {
    const auto& s = data_->model.bounding_sphere;
    return Sphere_3(Point_3(s[0], s[1], s[2]), FT(s[3] * s[3]));
  }

  /// A point where f < 0 (as `Poisson_reconstruction_function::get_inner_point()`).
  /// \throws Variational_implicit_3::Invalid_input_error if no such point is known (the function
  ///         has no inside).
  Point_3 get_inner_point() const
  {
    const auto& pts = data_->model.inner_points;
    if(pts.empty()) throw Variational_implicit_3::Invalid_input_error("the implicit function has no inside (f >= 0 everywhere it was sampled)");
    return Point_3(pts.front()[0], pts.front()[1], pts.front()[2]);
  }

  /// One point with f < 0 in each separate part of the inside that is known (a fit stores one per
  /// component of the input), in user coordinates; meshers need a seed in every part.
  std::vector<Point_3> inner_points() const
  {
    std::vector<Point_3> result;
    for(const auto& p : data_->model.inner_points) result.emplace_back(p[0], p[1], p[2]);
    return result;
  }

  /// The number of radial basis centres.
  std::size_t number_of_centers() const { return data_->model.size(); }

  /// The maximum error the fit reached, relative to the bounding-box diagonal of its input (0 for a
  /// function interpolating given constraints).
  double tolerance() const { return data_->model.tolerance; }

  /// The plain data (centres, weights, polynomial, normalization).
  const Model& model() const { return data_->model; }

  /// The bound on evaluation errors, a fraction of the diagonal (0: direct summation only).
  double error_bound() const { return data_->options.error_bound(); }

  /// The evaluation options the function was built with.
  const Variational_implicit_3::Evaluation_options& evaluation_options() const { return data_->options; }

  /// True if values are evaluated through the far field: from the first call with
  /// `force_far_field()`, else once the function has been evaluated `far_field_after()` times.
  bool uses_far_field() const
  {
    return data_->tree_built.load() || (data_->eligible() && data_->options.force_far_field());
  }
  /// @}

private:
  // A single-point call may sum its centres on two cores (cubic_sum_in_halves.h; same result
  // either way); calls from parallel loops over points keep to their thread.
  FT value(const Point_3& p, bool exact) const
  {
    const Data& d = *data_;
    const std::array<double, 3> u = d.normalize(p);
    return FT(d.model.scale * d.normalized_value(u[0], u[1], u[2], exact));
  }
  struct Data
  {
    typedef Variational_implicit_3::internal::Chebyshev_far_field Tree;
    Data(Model m, const Variational_implicit_3::Evaluation_options& o) : model(std::move(m)), options(o) {}
    Variational_implicit_3::internal::Cubic_centers_view view() const
    {
      return {model.cx.data(), model.cy.data(), model.cz.data(), model.weights.data(), model.size()};
    }
    // Above this many centres the far field would take 1 GB or more (2.1-2.8 KB a centre measured):
    // such functions sum directly rather than risk the machine's memory at some call of a mesher.
    static constexpr std::size_t far_field_max_centers = 500000;
    bool eligible() const
    {
      return options.error_bound() > 0 && model.size() > 0 && model.size() >= options.far_field_min_centers() &&
             model.size() <= far_field_max_centers;
    }
    // A batch of n points: the far field if built, or built now when the batch alone pays for it;
    // else direct sums, the points counted toward the single calls' switch (use_tree()).
    bool batch_uses_tree(std::size_t n) const
    {
      if(tree_built.load(std::memory_order_acquire)) return true;
      if(!eligible()) return false;
      if(options.force_far_field() || n / 2 >= options.far_field_after()) {
        std::call_once(tree_once, [this] { Variational_implicit_3::internal::run_isolated([this] { build_tree(); }); });
        return true;
      }
      evaluations.fetch_add(n, std::memory_order_relaxed);
      return false;
    }
    // Counts the calls until the far field pays for itself, then builds it (once, thread-safe: other
    // callers wait for it) and uses it from then on.
    bool use_tree() const
    {
      if(tree_built.load(std::memory_order_acquire)) return true;
      if(!eligible()) return false;
      if(!options.force_far_field() && evaluations.fetch_add(1, std::memory_order_relaxed) + 1 < options.far_field_after())
        return false;
      std::call_once(tree_once, [this] { Variational_implicit_3::internal::run_isolated([this] { build_tree(); }); });
      return true;
    }
    void build_tree() const
    {
      Tree::Options o;
      o.error_bound = options.error_bound();
      o.leaf_degree = options.order();
      // The meshers ask within the bounding sphere (normalized coordinates here).
      const auto& b = model.bounding_sphere;
      std::array<double, 3> lo, hi;
      for(int a = 0; a < 3; ++a) {
        const double c = (b[a] - model.origin[a]) / model.scale, r = b[3] / model.scale;
        lo[a] = c - r;
        hi[a] = c + r;
      }
      tree_.reset(new Tree(view(), lo, hi, o));
      tree_built.store(true, std::memory_order_release);
    }
    std::array<double, 3> normalize(const Point_3& p) const
    {
      return {{(to_double(p.x()) - model.origin[0]) / model.scale, (to_double(p.y()) - model.origin[1]) / model.scale,
               (to_double(p.z()) - model.origin[2]) / model.scale}};
    }
    double normalized_value(double ux, double uy, double uz, bool exact) const
    {
      return normalized_value_by(ux, uy, uz, !exact && use_tree());
    }
    double normalized_value_by(double ux, double uy, double uz, bool tree) const
    {
      const auto& c = model.polynomial;
      const double s = tree ? tree_->value(ux, uy, uz) : Variational_implicit_3::internal::cubic_sum_in_halves(view(), ux, uy, uz);
      return s + c[0] + c[1] * ux + c[2] * uy + c[3] * uz;
    }
    // Gradients sum directly: the interpolant's gradient is worse than its value by about
    // degree^2 / cell width (measured 1e-4 where values are within 5e-8).
    Variational_implicit_3::internal::Value_and_gradient normalized_value_and_gradient(double ux, double uy, double uz) const
    {
      const auto& c = model.polynomial;
      Variational_implicit_3::internal::Value_and_gradient g =
          Variational_implicit_3::internal::cubic_sum_and_gradient_in_halves(view(), ux, uy, uz);
      g.value += c[0] + c[1] * ux + c[2] * uy + c[3] * uz;
      g.gx += c[1];
      g.gy += c[2];
      g.gz += c[3];
      return g;
    }
    Model model;
    Variational_implicit_3::Evaluation_options options;
    mutable std::atomic<std::size_t> evaluations{0};
    mutable std::atomic<bool> tree_built{false};
    mutable std::once_flag tree_once;
    mutable std::unique_ptr<const Tree> tree_;
  };

  static const Variational_implicit_3::Evaluation_options& checked(const Variational_implicit_3::Evaluation_options& o)
  {
    if(!(o.error_bound() >= 0) || !std::isfinite(o.error_bound()))
      throw Variational_implicit_3::Invalid_input_error("the evaluation error bound must be a finite number >= 0");
    return o;
  }

  template <class PointRange, class ValueRange>
  static Model interpolate(const PointRange& points, const ValueRange& values,
                           Variational_implicit_3::Interpolation_report* report)
  {
    std::vector<std::array<double, 3>> p;
    std::vector<double> h;
    for(const auto& q : points) p.push_back({{to_double(q.x()), to_double(q.y()), to_double(q.z())}});
    for(const auto& v : values) h.push_back(to_double(v));
    return Variational_implicit_3::internal::interpolate_constraints(p, h, report);
  }

  static Model checked(Model m)
  {
    Variational_implicit_3::internal::check_model(m);
    return m;
  }

  std::shared_ptr<const Data> data_;
};

} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_FUNCTION_3_H
