// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fitting part: the loop behind make_variational_implicit() (Yngve & Turk 2002, Section 5) —
// seed, solve, measure, check, select, stop — and its stages, one header each:
//   Fitting_context.h         what every stage shares: oracle, options, report, coordinates, draws
//   separating_triangles.h    which input triangles bound the solid (the others are not followed)
//   Surface_sampler.h         samples of the input: random points, vertices, creases, rims
//   Fitting_measure.h         a function measured both ways (Measurement.h: what it says)
//   Validation_grid.h         the grid of exact signed distances the measurement evaluates
//   Zero_set_check.h          the mesh check: distances, topology (its probes: Thin_parts.h; which: topology_to_keep.h)
//   Constraint_selection.h    the seed and the constraints added after each measurement
//   Measurement.h             the stopping rules: passes(), score_of(), stalled()
//   check_fitting_options.h   options and memory, checked before any work
//   Zero_set_grid_mesh.h      a zero set by marching tetrahedra (not yet the loop's check)
// What this part may use: the interpolant (internal/Interpolant/: the solver, kernel sums) and
// internal/ itself. The oracle reaches it only as the template parameter `Oracle`
// (Mesh_oracle_3), the mesher only as a callback (Zero_set_mesher).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_LOOP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_LOOP_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Constraint_selection.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_measure.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Zero_set_check.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/check_fitting_options.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/separating_triangles.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/topology_to_keep.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

template <class Oracle>
class Fitting_loop
{
  typedef Fitting_context<Oracle> Context;
  typedef typename Context::Clock Clock;

public:
  Fitting_loop(const Oracle& oracle, const Fitting_options& options, Fitting_report& report,
               Zero_set_mesher mesher = Zero_set_mesher())
    : c_(oracle, options, report), mesher_(std::move(mesher)), selection_(c_), solver_(options.dense_limit())
  {
    solver_.set_cancel_flag(c_.stop.flag());
    solver_.set_residual_target(Context::residual_fraction * c_.tol);
  }

  Cubic_rbf_model run()
  {
    const Fitting_options& options = c_.options;
    Fitting_report& report = c_.report;
    const Thread_limit limit(options.threads());
    report = Fitting_report();
    report.input = c_.oracle.facts();
    report.orientation = c_.oracle.options().orientation();
    report.parts = c_.oracle.parts();
    report.diagonal = c_.diagonal;
    solver_.reserve(options.max_centers());

    const auto t_oracle = Clock::now();
    std::vector<char> separating = separating_triangles(c_);
    warn_of_shells_bounding_nothing(c_, separating);
    if(std::find(separating.begin(), separating.end(), char(1)) == separating.end()) separating.clear();  // all, then
    const Surface_sampler sampler(c_.points, c_.oracle.triangles(), c_.oracle.triangle_signs(), separating);
    report.inner_triangles = c_.oracle.triangles().size() - sampler.number_of_separating_triangles();
    // A few faces with the inside on both sides leave the solid's topology the surface's (horse's two
    // of 97k at four crossings, 1.6e-5 of its area; two slivers of cheburashka's), beast's limbs through
    // its body (1.4e-3) do not. Without such sheets rims are followed (the topology kept: topology_to_keep.h).
    const bool no_inner_sheets = sampler.total_area() - sampler.area() <= inner_sheets_area * sampler.total_area();
    c_.set_sampler(sampler, no_inner_sheets);
    measure_.emplace(c_);
    check_.emplace(c_, *measure_, std::move(mesher_), topology_to_keep(c_, sampler, no_inner_sheets));
    selection_.seed();
    report.seconds_oracle += Context::seconds_since(t_oracle);

    Cubic_rbf_model best;
    double best_score = std::numeric_limits<double>::infinity();
    for(std::size_t it = 1;; ++it) try {
      c_.poll();
      const auto t_solve = Clock::now();
      c_.phase("solve");
      selection_.take_pending(solver_);
      try {
        solver_.solve();
      } catch(const Numerical_error&) {
        if(it == 1) throw;
        report.stop_reason = "numerical_breakdown";
        break;
      }
      report.lu_fallback = report.lu_fallback || solver_.lu_fallback();
      report.seconds_solve += Context::seconds_since(t_solve);

      const Current_function f{Cubic_centers_view{solver_.x().data(), solver_.y().data(), solver_.z().data(),
                                                  solver_.weights().data(), solver_.size()},
                               solver_.polynomial()};
      c_.poll();
      c_.phase("measure");
      Measurement m = (*measure_)(f, solver_.size());
      // The maximum over one fresh sample fluctuates: a lucky one can pass a function that is not
      // within the tolerance. Convergence must survive a second, independent measurement (its
      // random samples drawn afresh; what the grid and the zero set's points gave is the same).
      if(passes(m)) {
        Measurement again = (*measure_)(f, solver_.size(), &m);
        if(!passes(again)) m = std::move(again);
      }
      // Samples cannot see everything the meshers will: the last word is the mesh itself.
      if(passes(m) && check_->enabled()) {
        if(report.mesh_checks < max_mesh_checks) {
          check_by_meshing(f, m);
          if(!m.mesher_failed) check_->check_topology(f, m);
          // The input against the mesh, last and only where all else passed: the other checks'
          // constraints come first, and a check that fails anyway is spared its cost (a second or
          // so on horse).
          if(passes(m)) check_->measure_input(f, check_->points(), check_->triangles(), m);
        }
        else m.unchecked = true;
      }
      const Fitting_iteration fi = iteration_of(it, m);
      report.iterations.push_back(fi);
      worst_trail_.push_back(worst_point(m));

      // Keep the best function seen: a converged one, else the one nearest the input (score_of).
      const double score = score_of(m);
      if(m.mesh_checked && !m.mesher_failed && !passes(m) && score < best_checked_.score)
        best_checked_ = Checked{score, model_of(f), figures_of(m), check_->points(), check_->triangles()};
      if(passes(m) || score < best_score) {
        best_score = score;
        best = model_of(f);
        publish(figures_of(m));
        report.surface_points.clear();
        report.surface_triangles.clear();
        if(passes(m) && m.mesh_checked) {
          report.surface_points.swap(check_->points());
          report.surface_triangles.swap(check_->triangles());
        }
      }
      c_.stop.arm();  // there is a function to return: the budget may now stop any phase
      if(options.model_callback()) options.model_callback()(fi, finished(model_of(f), m.max_error));
      // Every iteration is told, the converging one too (its answer then changes nothing).
      const bool go_on = !options.callback() || options.callback()(fi);
      if(passes(m)) { report.converged = true; report.stop_reason = "converged"; break; }
      if(!go_on) { report.stop_reason = "callback"; break; }
      if(it >= options.max_iterations()) { report.stop_reason = "max_iterations"; break; }
      if(options.time_budget() > 0 && Context::seconds_since(c_.start) >= options.time_budget()) { report.stop_reason = "time_budget"; break; }
      if(m.unchecked) { report.stop_reason = m.mesher_failed ? "mesh_check_failed" : "mesh_check_limit"; break; }
      if(stalled(report.iterations, worst_trail_, c_.tol)) { report.stop_reason = "stalled"; break; }
      if(solver_.size() >= options.max_centers()) { report.stop_reason = "max_centers"; break; }
      c_.poll();
      if(!selection_.select(m, solver_.size())) {
        report.stop_reason = only_topology_fails(m, c_.tol) ? "topology_differs" : "no_admissible_constraints";
        break;
      }
    } catch(const Interrupted_error&) {
      // The iteration under way is dropped; `best` and the report hold the last finished one's.
      report.stop_reason = c_.stop.deadline_passed() ? "time_budget" : "interrupted";
      if(best.size() == 0) {
        report.seconds_total = Context::seconds_since(c_.start);
        throw;
      }
      break;
    }
    check_unconverged(best);
    warn_of_unfollowable_input();
    finish(best);
    std::vector<std::array<double, 3>> places = std::move(report.topology.places);
    report.topology = check_->topology_of(report.surface_points, report.surface_triangles);
    if(report.topology.kept == false) report.topology.places = std::move(places);
    report.encloses_volume = report.encloses_volume && !best.inner_points.empty();
    if(!report.encloses_volume) report.max_error = std::numeric_limits<double>::infinity();
    report.seconds_total = Context::seconds_since(c_.start);
    return best;
  }

private:
  static constexpr std::size_t max_mesh_checks = 8;  // each costs a meshing of the zero set

  bool passes(const Measurement& m) const { return internal::passes(m, c_.tol); }

  Fitting_iteration iteration_of(std::size_t it, const Measurement& m) const
  {
    Fitting_iteration fi;
    fi.iteration = it;
    fi.centers = solver_.size();
    fi.solver_iterations = solver_.iterations();
    fi.interpolation_residual = solver_.max_residual();
    fi.max_error = m.max_error;
    fi.max_surface_error = m.max_surface_error;
    fi.max_zero_set_error = m.zero_set_measured ? m.max_zero_set_error : std::numeric_limits<double>::quiet_NaN();
    fi.mean_error = m.mean_error;
    fi.sign_errors = m.sign_errors.size();
    fi.farthest_sign_error = farthest_sign_error(m);
    fi.mesh_checked = m.mesh_checked;
    fi.topology_kept = m.topology_kept;
    fi.seconds = Context::seconds_since(c_.start);
    return fi;
  }

  // The mesh check of a function that passed its measurements: its zero set meshed as the user will
  // mesh it, at the facet distance its measured error gives (Zero_set_check).
  void check_by_meshing(const Current_function& f, Measurement& m)
  {
    c_.phase("mesh check");
    const Cubic_rbf_model snapshot = finished(model_of(f), m.max_error);
    m.mesh_checked = true;
    if(check_->mesh_and_measure(snapshot, m)) m.max_error = (std::max)(m.max_error, m.max_zero_set_error);
    else m.unchecked = m.mesher_failed = true;
  }

  // A fit that stops short of the tolerance (a cap, a stall) is judged on its mesh too, both ways:
  // the error it reports is then the mesh's, which its samples underestimate (ogre: samples 0.125%,
  // mesh 0.41%; a plate half a tolerance thick, stopped at 20,000 centres: samples 12%, its input
  // up to 90% of the diagonal from the mesh of what was left of it), and `varimp fit --mesh` writes
  // that mesh. Not after the time budget or the caller's stop.
  // The best function by its samples may be worse on its mesh than an earlier one whose mesh was
  // checked (teapot: samples 0.10%, its mesh 0.90%, an earlier checked mesh 0.35%): then the
  // earlier one is the result.
  void check_unconverged(Cubic_rbf_model& best)
  {
    Fitting_report& report = c_.report;
    if(report.converged || !check_->enabled() || best.size() == 0 ||
       report.stop_reason == "time_budget" || report.stop_reason == "callback" || report.stop_reason == "interrupted")
      return;
    c_.phase("final mesh check");
    Cubic_rbf_model snapshot = best;
    finish(snapshot);
    Measurement m;
    if(!check_->mesh_and_measure(snapshot, m)) {  // the function kept has nothing to mesh, or the mesher failed
      if(check_->mesher_error().empty()) report.encloses_volume = false;
      return;
    }
    report.max_error = (std::max)(report.max_error, m.max_zero_set_error);
    check_->check_topology(Current_function::of(snapshot), m);
    report.topology.places = m.topology_places;
    if(best_checked_.score < score_of(report.max_error, report.farthest_sign_error)) {
      Checked& c = best_checked_;
      best = std::move(c.model);
      publish(std::move(c.figures));
      report.surface_points = std::move(c.points);
      report.surface_triangles = std::move(c.triangles);
    } else {
      std::vector<Fitting_error_location> worst = error_locations(m);
      worst.insert(worst.end(), report.worst.begin(), report.worst.end());
      report.worst = c_.spread_worst(std::move(worst));
      report.surface_points.swap(check_->points());
      report.surface_triangles.swap(check_->triangles());
    }
    // The input against the mesh it gets, and that distance in its error.
    Measurement returned;
    check_->measure_input(Current_function::of(best), report.surface_points, report.surface_triangles, returned);
    report.input_to_mesh = returned.max_input_to_mesh;
    report.max_error = (std::max)(report.max_error, report.input_to_mesh);
    std::vector<Fitting_error_location> worst = error_locations(returned);
    worst.insert(worst.end(), report.worst.begin(), report.worst.end());
    report.worst = c_.spread_worst(std::move(worst));
  }

  // A converged fit whose mesh the input lies farther from than a mesh check allows: only where the
  // input bounds no solid or gap a solid's surface can follow (Zero_set_check::measure_input()).
  void warn_of_unfollowable_input() const
  {
    Fitting_report& report = c_.report;
    if(!report.converged || !(report.input_to_mesh > Zero_set_check<Oracle>::missed_input_fraction * c_.tol)) return;
    std::ostringstream w;
    w << "the input lies up to " << report.input_to_mesh << " of the diagonal from the mesh where it bounds no solid or gap a third "
      << "of the tolerance across, which a solid's surface cannot follow (a fold or a fin of no volume, a slit; the worst places)";
    report.warnings.push_back(w.str());
  }

  // What the report says of the function it returns.
  struct Figures
  {
    double max_error = 0, mean_error = 0, farthest_sign_error = 0, input_to_mesh = 0;
    std::size_t sign_errors = 0, centers = 0;
    std::vector<Fitting_error_location> worst;
    std::vector<std::array<double, 3>> topology_places;
  };

  Figures figures_of(const Measurement& m) const
  {
    return Figures{m.max_error, m.mean_error, farthest_sign_error(m), m.max_input_to_mesh, m.sign_errors.size(), solver_.size(),
                   c_.spread_worst(error_locations(m)), m.topology_places};
  }

  void publish(Figures r)
  {
    Fitting_report& report = c_.report;
    report.max_error = r.max_error;
    report.mean_error = r.mean_error;
    report.sign_errors = r.sign_errors;
    report.farthest_sign_error = r.farthest_sign_error;
    report.input_to_mesh = r.input_to_mesh;
    report.centers = r.centers;
    report.worst = std::move(r.worst);
    report.topology.places = std::move(r.topology_places);
  }

  // The best function whose mesh was checked (and failed), with its figures and its mesh.
  struct Checked
  {
    double score = std::numeric_limits<double>::infinity();
    Cubic_rbf_model model;
    Figures figures;
    std::vector<std::array<double, 3>> points;
    std::vector<std::array<std::size_t, 3>> triangles;
  };

  // Every error of a measurement beyond the tolerance, both ways (input samples far from the zero
  // set, zero-set points far from the input), in user coordinates.
  std::vector<Fitting_error_location> error_locations(const Measurement& m) const
  {
    std::vector<Fitting_error_location> out;
    auto add = [&](const Vec3& u, double error) { out.push_back(Fitting_error_location{Context::to_array(c_.user(u)), error}); };
    for(const Candidate& x : m.surface) {
      if(x.error <= c_.tol) break;
      add(x.p, x.error);
    }
    for(const auto& z : m.zero_set_errors) {
      if(z.error <= c_.tol) break;
      add(z.p, z.error);
    }
    for(const auto& [p, d] : m.missed_input) add(p, d);
    for(const auto& [p, d] : m.unfollowable_input) add(p, d);
    return out;
  }

  Cubic_rbf_model model_of(const Current_function& f) const
  {
    Cubic_rbf_model m;
    m.origin = c_.origin;
    m.scale = c_.diagonal;
    m.cx = solver_.x();
    m.cy = solver_.y();
    m.cz = solver_.z();
    m.weights = solver_.weights();
    m.polynomial = f.c;
    return m;
  }

  // The bounding sphere, the reached tolerance, and one inner point per component of the input.
  void finish(Cubic_rbf_model& m) const
  {
    m.bounding_sphere = {{c_.origin[0], c_.origin[1], c_.origin[2], Context::sphere_radius * c_.diagonal}};
    m.tolerance = c_.report.max_error;
    for(const Vec3& u : c_.inner_points(Current_function::of(m))) m.inner_points.push_back(Context::to_array(c_.user(u)));
  }

  // `m` finished as if the report had reached `max_error` (this iteration's function, complete:
  // the mesh check's facet distance and the model callback's tolerance follow its measured error).
  Cubic_rbf_model finished(Cubic_rbf_model m, double max_error) const
  {
    const double reached = c_.report.max_error;
    c_.report.max_error = max_error;
    finish(m);
    c_.report.max_error = reached;
    return m;
  }

  Context c_;
  Zero_set_mesher mesher_;
  std::optional<Fitting_measure<Oracle>> measure_;
  std::optional<Zero_set_check<Oracle>> check_;
  Constraint_selection<Oracle> selection_;
  Cubic_rbf_solver solver_;
  Checked best_checked_;
  std::vector<Vec3> worst_trail_;  // where each iteration's largest error lay (stalled())
};

/// Runs the fitting loop; see make_variational_implicit().
template <class Oracle>
Cubic_rbf_model fit_cubic_rbf(const Oracle& oracle, const Fitting_options& options, Fitting_report& report,
                              Zero_set_mesher mesher = Zero_set_mesher())
{
  check_fitting_options(options, oracle.triangles().size());
  check_input_precision(oracle, options);
  Fitting_loop<Oracle> loop(oracle, options, report, std::move(mesher));
  return loop.run();
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_LOOP_H
