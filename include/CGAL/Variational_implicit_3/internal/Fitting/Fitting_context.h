// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What every stage of a fit shares (Fitting_loop.h): the oracle, the options and the report, the
// normalized coordinates, the tolerance and the offset, the surface sampler, the holes' rims, the
// random draws, and the function being fitted. Everything works in normalized coordinates
// u = (x - o) / d (o: the input's bounding-box centre, d: its diagonal), so distances and the
// tolerance are fractions of the diagonal; the oracle is asked in user coordinates.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_CONTEXT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_CONTEXT_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/Deadline_flag.h>
#include <CGAL/Variational_implicit_3/internal/Point_hash_grid.h>
#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <random>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Meshes a model's zero set for the fit's mesh check: vertices (user coordinates) and triangles;
/// throws Interrupted_error once the cancel flag (if any) is raised, and an Error if the mesh would
/// have more than `max_facets` facets. make_variational_implicit() passes Surface_mesher here; the
/// loop itself stays free of meshers.
typedef std::function<void(const Cubic_rbf_model&, std::vector<std::array<double, 3>>&,
                           std::vector<std::array<std::size_t, 3>>&, const std::atomic<bool>* cancel, double max_facets)>
    Zero_set_mesher;

/// The function being fitted, evaluated from the solver's current weights (normalized units).
struct Current_function
{
  Cubic_centers_view view;
  std::array<double, 4> c;
  Value_and_gradient operator()(const Vec3& u) const
  {
    Value_and_gradient g = cubic_sum_and_gradient(view, u[0], u[1], u[2]);
    g.value += c[0] + c[1] * u[0] + c[2] * u[1] + c[3] * u[2];
    g.gx += c[1];
    g.gy += c[2];
    g.gz += c[3];
    return g;
  }
  double value(const Vec3& u) const
  {
    return cubic_sum(view, u[0], u[1], u[2]) + c[0] + c[1] * u[0] + c[2] * u[1] + c[3] * u[2];
  }
  /// The function of a finished model (its centres, weights and polynomial).
  static Current_function of(const Cubic_rbf_model& m)
  {
    return Current_function{Cubic_centers_view{m.cx.data(), m.cy.data(), m.cz.data(), m.weights.data(), m.size()}, m.polynomial};
  }
};

template <class Oracle>
struct Fitting_context
{
  typedef typename Oracle::Point_3 Point_3;
  typedef std::chrono::steady_clock Clock;

  // The meshers' bounding sphere: the box's circumsphere with a 10% margin (normalized radius).
  static constexpr double sphere_radius = 0.55;
  static constexpr double rim_radius = 0.01;  // off-surface points this close to a hole's rim do not count
  // Samples above this fraction of the tolerance are candidates for new constraints: the maximum
  // over fresh samples fluctuates around its limit, and aiming only at samples above the tolerance
  // leaves a long tail of iterations that each add a handful of points.
  static constexpr double select_fraction = 0.7;
  // The dense solves refine their solution until the residual at the constraints is this fraction
  // of the tolerance, not on to the rounding floor (Dense_cubic_rbf_solver::set_residual_target()
  // says what a step costs): the measurement judges f as it is, and a residual that small moves its
  // zero set by a thousandth of what the fit allows.
  static constexpr double residual_fraction = 1e-3;

  Fitting_context(const Oracle& o, const Fitting_options& opts, Fitting_report& r)
    : oracle(o), options(opts), report(r), start(Clock::now()), rng(opts.seed()), tol(opts.tolerance()), delta(opts.offset()),
      stop(opts.cancel_flag(), opts.time_budget() > 0, deadline(start, opts.time_budget()))
  {
    const CGAL::Bbox_3& b = oracle.bbox();
    origin = {{(b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2}};
    diagonal = CGAL::to_double(oracle.diagonal());
    for(const Point_3& p : oracle.points()) points.push_back(normalize(p));
  }

  /// Samples the input with `s` from now on, and marks its holes' rims. `surface_with_holes`: the
  /// input is a surface the result must follow up to its rims (it has no inner sheets; manifold or
  /// not: elephant-with-holes' 65 pinched vertices kept 7% of its area, near its 106 rims, from
  /// counting, and its result up to 0.90% from it); elsewhere a rim may run inside another part (the
  /// teapot's spout and handle end in its body, among inner faces), and the samples near it do not count.
  void set_sampler(const Surface_sampler& s, bool surface_with_holes)
  {
    sampler = &s;
    rim = Point_hash_grid(rim_radius);
    for(const Vec3& p : s.boundary_points(rim_radius / 4)) rim.insert(p);
    follow_rims = surface_with_holes && !rim.empty();
  }

  Vec3 normalize(const Point_3& p) const
  {
    return {{(CGAL::to_double(p.x()) - origin[0]) / diagonal, (CGAL::to_double(p.y()) - origin[1]) / diagonal,
             (CGAL::to_double(p.z()) - origin[2]) / diagonal}};
  }
  Point_3 user(const Vec3& u) const
  {
    return Point_3(origin[0] + diagonal * u[0], origin[1] + diagonal * u[1], origin[2] + diagonal * u[2]);
  }
  std::vector<Point_3> user(const std::vector<Vec3>& us) const
  {
    std::vector<Point_3> q;
    q.reserve(us.size());
    for(const Vec3& u : us) q.push_back(user(u));
    return q;
  }
  static std::array<double, 3> to_array(const Point_3& p)
  {
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }
  bool near_rim(const Vec3& u) const { return !rim.empty() && rim.has_point_within(u, rim_radius); }
  /// Whether an input sample at `u` counts: up to the rims where the input is followed there
  /// (follow_rims), else away from them.
  bool sample_counts(const Vec3& u) const { return follow_rims || !near_rim(u); }

  /// \throws Interrupted_error once the caller's cancel flag is raised, or the time budget is
  /// spent (after stop.arm()).
  void poll() const { throw_if_cancelled(stop.flag()); }
  void phase(const char* name) const
  {
    if(options.phase_callback()) options.phase_callback()(name);
  }
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  static Clock::time_point deadline(Clock::time_point start, double budget)
  {
    const double at_most = 1e9;  // seconds: 30 years, well inside the clock's range
    return start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((std::min)(budget, at_most)));
  }

  /// Whether two places the report lists (user coordinates) are at least 2% of the diagonal apart.
  bool apart(const std::array<double, 3>& a, const std::array<double, 3>& b) const
  {
    return squared_distance(a, b) > 4e-4 * diagonal * diagonal;
  }

  // The largest of `locations`, at most 10, each at least 2% of the diagonal from the others.
  std::vector<Fitting_error_location> spread_worst(std::vector<Fitting_error_location> locations) const
  {
    std::stable_sort(locations.begin(), locations.end(), [](const auto& a, const auto& b) { return a.error > b.error; });
    std::vector<Fitting_error_location> out;
    for(const Fitting_error_location& l : locations) {
      if(out.size() >= 10) break;
      if(std::all_of(out.begin(), out.end(), [&](const Fitting_error_location& o) { return apart(o.point, l.point); }))
        out.push_back(l);
    }
    return out;
  }

  // One point with f < 0 per part of the input (normalized coordinates; a part is a closed shell or
  // a component's other faces, so a ball touching its cavity at a vertex gets its own): the most
  // negative of points just inside up to 64 of its triangles. These seed the meshers.
  std::vector<Vec3> inner_points(const Current_function& f) const
  {
    const auto& tris = oracle.triangles();
    std::vector<std::vector<std::size_t>> by_part(oracle.parts().size());
    for(std::size_t t = 0; t < tris.size(); ++t) by_part[oracle.part(t)].push_back(t);
    std::vector<Vec3> out;
    for(const auto& faces : by_part) {
      if(faces.empty()) continue;
      double best = 0;
      Vec3 best_point{{0, 0, 0}};
      const std::size_t step = (std::max)(std::size_t(1), faces.size() / 64);
      for(std::size_t k = 0; k < faces.size(); k += step) {
        const auto& t = tris[faces[k]];
        const Vec3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
        const Vec3& n = sampler->normal(faces[k]);
        if(dot(n, n) == 0) continue;  // degenerate
        const Vec3 centre{{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
        for(double depth : {delta, delta / 4, 4 * tol, tol}) {
          const Vec3 p = add_scaled(centre, -depth, n);
          const double v = f.value(p);
          if(v < best) { best = v; best_point = p; }
        }
      }
      if(best < 0) out.push_back(best_point);
    }
    return out;
  }

  const Oracle& oracle;
  const Fitting_options& options;
  Fitting_report& report;
  Clock::time_point start;
  std::mt19937_64 rng;
  std::array<double, 3> origin{{0, 0, 0}};
  double diagonal = 1;
  std::vector<Vec3> points;  // the input's vertices, normalized
  double tol, delta;
  const Surface_sampler* sampler = nullptr;
  Point_hash_grid rim{rim_radius};  // points along the holes' rims (set_sampler())
  bool follow_rims = false;         // the input's samples count up to the rims, the volume over a hole is the cap's
  // What the phases poll: the caller's cancel flag, and the time budget once the loop arms it.
  Deadline_flag stop;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_CONTEXT_H
