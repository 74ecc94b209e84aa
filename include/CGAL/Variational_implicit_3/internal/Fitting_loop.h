// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fitting loop behind make_variational_implicit(). Everything here works in normalized
// coordinates u = (x - o) / d (o: the input's bounding-box centre, d: its diagonal), so distances and
// the tolerance are fractions of the diagonal; the oracle is asked in user coordinates.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_LOOP_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_LOOP_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/Point_hash_grid.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>
#include <CGAL/Variational_implicit_3/internal/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Validation_grid.h>
#include <CGAL/Variational_implicit_3/internal/cancel_flag.h>
#include <CGAL/Variational_implicit_3/internal/cubic_kernel_sum.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Physical memory in bytes (0 if unknown).
inline double physical_memory_bytes()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return (pages > 0 && size > 0) ? double(pages) * double(size) : 0.0;
}

/// Peak bytes of a fit of an input of `faces` triangles: the oracle with the loop's samples and grids
/// (measured with `varimp fit` on tori of 40,000 to 1.6 million faces: about 30 MB and 720 bytes a
/// face, benchmark/README.md) and the solver at the centre cap.
inline double fit_bytes_for(std::size_t faces, const Fitting_options& o)
{
  return 3e7 + 720.0 * double(faces) + Cubic_rbf_solver::bytes_for(o.max_centers(), o.dense_limit());
}

/// Refuses options out of range, and a fit that would need more than 80% of the machine's memory
/// for an input of `faces` triangles (0: the solver alone, before the input is read).
inline void check_fitting_options(const Fitting_options& o, std::size_t faces = 0)
{
  auto bad = [](const std::string& m) { throw Invalid_input_error(m); };
  if(!(o.tolerance() > 0 && o.tolerance() < 0.5)) bad("the tolerance must lie in (0, 0.5) (a fraction of the diagonal)");
  if(!(o.offset() > 0 && o.offset() <= 0.25)) bad("the offset must lie in (0, 0.25] (a fraction of the diagonal)");
  if(o.max_centers() < 40) bad("the centre cap must be at least 40");
  if(o.max_iterations() < 1) bad("at least one iteration is needed");
  if(!(o.time_budget() >= 0) || !std::isfinite(o.time_budget())) bad("the time budget must be a non-negative number of seconds");
  const double solver = Cubic_rbf_solver::bytes_for(o.max_centers(), o.dense_limit());
  const double need = faces > 0 ? fit_bytes_for(faces, o) : solver;
  const double have = physical_memory_bytes();
  if(have > 0 && need > 0.8 * have) {
    std::ostringstream s;
    s.precision(3);
    if(faces > 0)
      s << "fitting " << faces << " faces with a centre cap of " << o.max_centers() << " needs about " << need / 1e9
        << " GB (the solver " << solver / 1e9 << " GB, the input's oracle " << (need - solver) / 1e9 << " GB); ";
    else
      s << "a centre cap of " << o.max_centers() << " needs about " << need / 1e9 << " GB for the solver; ";
    s << "this machine has " << have / 1e9 << " GB (lower --max-centers" << (faces > 0 ? " or simplify the mesh)" : ")");
    throw Resource_error(s.str());
  }
}

/// Meshes a model's zero set for the fit's mesh check: vertices (user coordinates) and triangles;
/// throws Interrupted_error once the cancel flag (if any) is raised.
/// make_variational_implicit() passes Surface_mesher here; the loop itself stays free of meshers.
typedef std::function<void(const Cubic_rbf_model&, std::vector<std::array<double, 3>>&,
                           std::vector<std::array<std::size_t, 3>>&, const std::atomic<bool>* cancel)>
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
};

template <class Oracle>
class Fitting_loop
{
  typedef typename Oracle::Point_3 Point_3;
  typedef std::chrono::steady_clock Clock;

public:
  Fitting_loop(const Oracle& oracle, const Fitting_options& options, Fitting_report& report,
               Zero_set_mesher mesher = Zero_set_mesher())
    : oracle_(oracle), options_(options), report_(report), mesher_(std::move(mesher)), start_(Clock::now()),
      rng_(options.seed()), solver_(options.dense_limit())
  {
    const CGAL::Bbox_3& b = oracle.bbox();
    origin_ = {{(b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2}};
    diagonal_ = CGAL::to_double(oracle.diagonal());
    for(const Point_3& p : oracle.points()) points_.push_back(normalize(p));
    solver_.set_cancel_flag(options.cancel_flag());
  }

  Cubic_rbf_model run()
  {
    const Thread_limit limit(options_.threads());
    report_ = Fitting_report();
    report_.input = oracle_.facts();
    report_.orientation = oracle_.options().orientation();
    report_.parts = oracle_.parts();
    report_.diagonal = diagonal_;
    tol_ = options_.tolerance();
    delta_ = options_.offset();
    constraints_grid_ = Point_hash_grid(tol_ / 2);
    topology_grid_ = Point_hash_grid(tol_ / 2);
    solver_.reserve(options_.max_centers());

    const auto t_oracle = Clock::now();
    std::vector<char> separating = separating_triangles();
    warn_of_shells_bounding_nothing(separating);
    if(std::find(separating.begin(), separating.end(), char(1)) == separating.end()) separating.clear();  // all, then
    Surface_sampler sampler(points_, oracle_.triangles(), oracle_.triangle_signs(), separating);
    report_.inner_triangles = oracle_.triangles().size() - sampler.number_of_separating_triangles();
    // A few faces with the inside on both sides leave the solid's topology the surface's: two of
    // horse's 97k, where four pairs of faces cross (1.6e-5 of its area), and two slivers of
    // cheburashka's, which has no crossing (1.8e-6); the sheets of beast's limbs through its body
    // (1.4e-3) do not.
    keep_topology_ = report_.input.closed_manifold() && sampler.total_area() - sampler.area() <= 1e-4 * sampler.total_area();
    sampler_ = &sampler;
    rim_ = std::make_unique<Point_hash_grid>(rim_radius);
    for(const Vec3& p : sampler.boundary_points(rim_radius / 4)) rim_->insert(p);
    build_validation_grid();
    seed_constraints();
    report_.seconds_oracle += seconds_since(t_oracle);

    Cubic_rbf_model best;
    double best_score = std::numeric_limits<double>::infinity();
    for(std::size_t it = 1;; ++it) try {
      poll();
      const auto t_solve = Clock::now();
      phase("solve");
      solver_.add_constraints(pending_points_, pending_values_);
      pending_points_.clear();
      pending_values_.clear();
      try {
        solver_.solve();
      } catch(const Numerical_error&) {
        if(it == 1) throw;
        report_.stop_reason = "numerical_breakdown";
        break;
      }
      report_.lu_fallback = report_.lu_fallback || solver_.lu_fallback();
      report_.seconds_solve += seconds_since(t_solve);

      const Current_function f{Cubic_centers_view{solver_.x().data(), solver_.y().data(), solver_.z().data(),
                                                  solver_.weights().data(), solver_.size()},
                               solver_.polynomial()};
      poll();
      phase("measure");
      Measurement m = measure(f);
      // The maximum over one fresh sample fluctuates: a lucky one can pass a function that is not
      // within the tolerance. Convergence must survive a second, independent measurement (its
      // random samples drawn afresh; what the grid and the zero set's points gave is the same).
      if(passes(m)) {
        Measurement again = measure(f, &m);
        if(!passes(again)) m = std::move(again);
      }
      // Samples cannot see everything the meshers will: the last word is the mesh itself.
      if(passes(m) && mesher_ && options_.mesh_check()) {
        if(report_.mesh_checks < max_mesh_checks) {
          check_by_meshing(f, m);
          if(!m.mesher_failed) check_topology(f, m);
        }
        else m.unchecked = true;
      }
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
      fi.mesh_checked = m.mesh_checked;
      fi.topology_kept = m.topology_kept;
      fi.seconds = seconds_since(start_);
      report_.iterations.push_back(fi);
      worst_trail_.push_back(worst_point(m));

      // Keep the best function seen: a converged one, else no sign errors first, then the smallest
      // maximum error.
      const double score = score_of(m.max_error, m.sign_errors.size());
      if(m.mesh_checked && !m.mesher_failed && !passes(m) && score < best_checked_.score)
        best_checked_ = Checked{score, model_of(f), figures_of(m), checked_points_, checked_triangles_};
      if(passes(m) || score < best_score) {
        best_score = score;
        best = model_of(f);
        publish(figures_of(m));
        report_.surface_points.clear();
        report_.surface_triangles.clear();
        if(passes(m) && m.mesh_checked) {
          report_.surface_points.swap(checked_points_);
          report_.surface_triangles.swap(checked_triangles_);
        }
      }
      if(options_.model_callback()) {  // this iteration's function, complete (see Fitting_options)
        Cubic_rbf_model snapshot = model_of(f);
        const double reached = report_.max_error;
        report_.max_error = m.max_error;
        finish(snapshot);
        report_.max_error = reached;
        options_.model_callback()(fi, snapshot);
      }
      // Every iteration is told, the converging one too (its answer then changes nothing).
      const bool go_on = !options_.callback() || options_.callback()(fi);
      if(passes(m)) { report_.converged = true; report_.stop_reason = "converged"; break; }
      if(!go_on) { report_.stop_reason = "callback"; break; }
      if(it >= options_.max_iterations()) { report_.stop_reason = "max_iterations"; break; }
      if(options_.time_budget() > 0 && seconds_since(start_) >= options_.time_budget()) { report_.stop_reason = "time_budget"; break; }
      if(m.unchecked) { report_.stop_reason = m.mesher_failed ? "mesh_check_failed" : "mesh_check_limit"; break; }
      if(stalled()) { report_.stop_reason = "stalled"; break; }
      if(solver_.size() >= options_.max_centers()) { report_.stop_reason = "max_centers"; break; }
      poll();
      if(!select_constraints(m)) { report_.stop_reason = only_topology_fails(m) ? "topology_differs" : "no_admissible_constraints"; break; }
    } catch(const Interrupted_error&) {
      // The iteration under way is dropped; `best` and the report hold the last finished one's.
      report_.stop_reason = "interrupted";
      if(best.size() == 0) {
        report_.seconds_total = seconds_since(start_);
        throw;
      }
      break;
    }
    check_unconverged(best);
    finish(best);
    std::vector<std::array<double, 3>> places = std::move(report_.topology.places);
    report_.topology = topology_of(report_.surface_points, report_.surface_triangles);
    if(report_.topology.kept == false) report_.topology.places = std::move(places);
    report_.encloses_volume = report_.encloses_volume && !best.inner_points.empty();
    if(!report_.encloses_volume) report_.max_error = std::numeric_limits<double>::infinity();
    report_.seconds_total = seconds_since(start_);
    return best;
  }

private:
  static constexpr double rim_radius = 0.01;  // samples this close to a hole's rim do not count
  // Samples above this fraction of the tolerance are candidates for new constraints: the maximum
  // over fresh samples fluctuates around its limit, and aiming only at samples above the tolerance
  // leaves a long tail of iterations that each add a handful of points.
  static constexpr double select_fraction = 0.7;
  static constexpr std::size_t max_mesh_checks = 8;  // each costs a meshing of the zero set

  struct Candidate
  {
    Vec3 p, n;
    double error = 0, gradient_norm = 0;
  };
  struct Measurement
  {
    std::vector<Candidate> surface;  // sorted by decreasing error
    std::vector<std::pair<Vec3, double>> sign_errors;  // point and its exact signed distance
    std::vector<std::pair<Vec3, double>> topology_errors;  // the same, beside a checked mesh of the wrong topology
    std::vector<std::array<double, 3>> topology_places;   // where that mesh's topology differs (user coordinates)
    std::optional<bool> topology_kept;  // the checked mesh's topology is the input's (where it has one)
    std::size_t grid_sign_errors = 0;  // the first of them, at the validation grid's nodes
    std::vector<Validation_grid::Disagreement> zero_set_errors;  // sorted by decreasing error
    std::vector<Validation_grid::Disagreement> weak_nodes;       // right sign, but barely (sorted)
    std::size_t barely_signed = 0;  // weak nodes that block convergence (see measure())
    bool zero_set_measured = true;  // the validation grid and the zero set's points were (see measure())
    bool mesh_checked = false;      // the zero set's mesh was measured (check_by_meshing())
    bool unchecked = false;         // it passed the samples, but no mesh check was left to confirm it
    bool mesher_failed = false;     // ... or the check's mesher found no surface
    double max_surface_error = 0, max_zero_set_error = 0;
    double max_error = 0, mean_error = 0;  // max_error: the larger of both directions
  };

  bool passes(const Measurement& m) const { return within_tolerance(m) && !m.unchecked && m.topology_kept != false; }
  bool within_tolerance(const Measurement& m) const
  {
    return m.max_error <= tol_ && m.sign_errors.empty() && m.barely_signed == 0;
  }
  // Within the tolerance everywhere, but not of the input's topology.
  bool only_topology_fails(const Measurement& m) const { return m.topology_kept == false && within_tolerance(m); }

  /// \throws Interrupted_error once the caller's cancel flag is raised.
  void poll() const { throw_if_cancelled(options_.cancel_flag()); }

  void phase(const char* name) const
  {
    if(options_.phase_callback()) options_.phase_callback()(name);
  }

  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  Vec3 normalize(const Point_3& p) const
  {
    return {{(CGAL::to_double(p.x()) - origin_[0]) / diagonal_, (CGAL::to_double(p.y()) - origin_[1]) / diagonal_,
             (CGAL::to_double(p.z()) - origin_[2]) / diagonal_}};
  }
  Point_3 user(const Vec3& u) const
  {
    return Point_3(origin_[0] + diagonal_ * u[0], origin_[1] + diagonal_ * u[1], origin_[2] + diagonal_ * u[2]);
  }
  bool near_rim(const Vec3& u) const { return !rim_->empty() && rim_->has_point_within(u, rim_radius); }

  void add_constraint(const Vec3& p, double value, bool topology = false)
  {
    pending_points_.push_back(p);
    pending_values_.push_back(value);
    (topology ? topology_grid_ : constraints_grid_).insert(p);
  }

  // No constraint within `spacing` of p (tol/2 unless the topology constraints crowd it, see
  // select_constraints()), nor a topology constraint within tol/16: they sit closer together, in
  // walls and gaps thinner than the tolerance, and must not keep the fit from following the
  // surface beside them (add_topology_constraints()).
  bool clear_of_constraints(const Vec3& p, double spacing) const
  {
    return !constraints_grid_.has_point_within(p, spacing) && !topology_grid_.has_point_within(p, tol_ / 16);
  }

  // Off-surface constraints at p + side * delta * n (side = +1 outside, -1 inside) for every sample:
  // the value is the exact signed distance there; the offset is halved (up to three times) while the
  // offset point's closest surface point is not near p or its side is wrong, then dropped.
  void add_offsets(const std::vector<Surface_sample>& samples, const std::vector<int>& sides)
  {
    std::vector<std::size_t> todo(samples.size());
    std::iota(todo.begin(), todo.end(), std::size_t(0));
    double d = delta_;
    for(int round = 0; round < 4 && !todo.empty(); ++round, d /= 2) {
      std::vector<Point_3> q;
      for(std::size_t i : todo) q.push_back(user(add_scaled(samples[i].p, sides[i] * d, samples[i].n)));
      const auto closest = oracle_.closest_points(q);
      const auto inside = oracle_.are_inside(q);
      std::vector<std::size_t> retry;
      for(std::size_t k = 0; k < todo.size(); ++k) {
        const std::size_t i = todo[k];
        const Vec3 u = normalize(q[k]);
        const Vec3 c = normalize(closest[k].first);
        const double dist = std::sqrt(squared_distance(u, c));
        const bool right_side = (inside[k] != 0) == (sides[i] < 0);
        if(right_side && squared_distance(c, samples[i].p) <= 0.25 * d * d && clear_of_constraints(u, tol_ / 2))
          add_constraint(u, sides[i] < 0 ? -dist : dist);
        else
          retry.push_back(i);
      }
      todo.swap(retry);
    }
    report_.dropped_offsets += todo.size();
  }

  // Which triangles bound the solid: the inside (winding number, as the oracle decides) on one side
  // and the outside on the other, tested just off the centroid. A sheet inside a self-intersecting
  // or overlapping input (the lid of a teapot pushed into its body, a leg through a torso) has the
  // inside on both sides: a zero set there would be a bubble or a wall inside the solid, which the
  // sign checks then fight, so such sheets get no constraints and are not measured.
  std::vector<char> separating_triangles() const
  {
    const auto& tris = oracle_.triangles();
    const auto& signs = oracle_.triangle_signs();
    std::vector<Point_3> q;
    q.reserve(2 * tris.size());
    for(std::size_t t = 0; t < tris.size(); ++t) {
      const Vec3 &a = points_[tris[t][0]], &b = points_[tris[t][1]], &c = points_[tris[t][2]];
      Vec3 n = cross(sub(b, a), sub(c, a));
      const double len = norm(n);
      // Well inside the wall it tests: far below the triangle's size and the tolerance.
      const double eps = (std::max)(1e-9, (std::min)(0.05 * tol_, 0.1 * std::sqrt(0.5 * len)));
      for(double& x : n) x *= (len > 0 ? double(signs[t]) / len : 0.0);
      const Vec3 centre{{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
      q.push_back(user(add_scaled(centre, eps, n)));
      q.push_back(user(add_scaled(centre, -eps, n)));
    }
    const auto inside = oracle_.are_inside(q);
    std::vector<char> separating(tris.size());
    for(std::size_t t = 0; t < tris.size(); ++t) separating[t] = char(inside[2 * t] != inside[2 * t + 1]);
    return separating;
  }

  // A closed shell of the input most of whose faces have the inside on both sides (say, a shell inside
  // a solid that the orientation handling did not make a cavity) bounds nothing: the fit drops it.
  void warn_of_shells_bounding_nothing(const std::vector<char>& separating)
  {
    const auto& parts = oracle_.parts();
    std::vector<std::size_t> separating_faces(parts.size(), 0);
    for(std::size_t t = 0; t < separating.size(); ++t) separating_faces[oracle_.part(t)] += separating[t] ? 1 : 0;
    for(std::size_t p = 0; p < parts.size(); ++p)
      if(parts[p].closed && 2 * separating_faces[p] < parts[p].faces) {
        std::ostringstream s;
        s << "closed shell " << p << " (" << parts[p].faces << " faces, " << parts[p].reason << ") has the inside on both sides of "
          << parts[p].faces - separating_faces[p] << " of its faces: it bounds nothing and is not followed";
        report_.warnings.push_back(s.str());
      }
  }

  // The grid of exact signed distances that checks the zero set against the mesh (Validation_grid.h):
  // the input's box with a 3% margin, 64 cells along its longest side.
  void build_validation_grid()
  {
    Vec3 lo = points_.front(), hi = points_.front();
    for(const Vec3& p : points_)
      for(int k = 0; k < 3; ++k) {
        lo[k] = (std::min)(lo[k], p[k]);
        hi[k] = (std::max)(hi[k], p[k]);
      }
    for(int k = 0; k < 3; ++k) {
      lo[k] -= 0.03;
      hi[k] += 0.03;
    }
    grid_ = std::make_unique<Validation_grid>(lo, hi, 64, [&](const std::vector<Vec3>& nodes, std::vector<double>& sd,
                                                                std::vector<char>& trusted) {
      std::vector<Point_3> q;
      q.reserve(nodes.size());
      for(const Vec3& p : nodes) q.push_back(user(p));
      const auto answers = oracle_.queries(q);
      sd.resize(nodes.size());
      trusted.resize(nodes.size());
      for(std::size_t i = 0; i < nodes.size(); ++i) {
        const double d = CGAL::to_double(answers[i].distance) / diagonal_;
        sd[i] = answers[i].inside ? -d : d;
        trusted[i] = d > tol_ && !Oracle::is_ambiguous(answers[i].oriented_winding_number) && !near_rim(nodes[i]);
      }
    });
  }

  // A zero-set point on the segment [a, b], whose ends f separates, to within tol/10.
  Vec3 bisect(const Current_function& f, Vec3 a, Vec3 b) const
  {
    const bool a_negative = f.value(a) < 0;
    const double precision = 0.1 * tol_;
    while(squared_distance(a, b) > precision * precision) {
      const Vec3 mid{{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}};
      ((f.value(mid) < 0) == a_negative ? a : b) = mid;
    }
    return {{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2}};
  }

  // Zero-set points far from the mesh: grid-edge crossings, moved onto the zero set by one Newton
  // step, then measured against the mesh. Crossings whose closest mesh point is near a hole's rim do
  // not count (the zero set must close the hole).
  void measure_zero_set(const Current_function& f, const std::vector<double>& at_nodes, Measurement& m)
  {
    // Bisection along each crossed edge down to tol/10: a point of the zero set whatever the
    // function does along the edge (linear interpolation or Newton steps can land off it).
    const double h = grid_->spacing();
    const std::vector<Validation_grid::Crossing> edges = grid_->crossings(at_nodes, 40000);
    std::vector<Vec3> x(edges.size());
    parallel_for_ranges(edges.size(), 64, [&](std::size_t b, std::size_t e) {
      poll();
      for(std::size_t i = b; i < e; ++i) x[i] = bisect(f, edges[i].a, edges[i].b);
    });
    // Rays from the meshers' seeds, marched in steps of a quarter grid cell: every zero crossing on
    // them. The meshers start from the first crossing of such rays, so a bubble or sheet smaller than
    // a grid cell that a seed ray meets would be meshed: it must be seen here.
    const std::vector<Vec3> seeds = inner_points(f);
    // 256 rays from one seed, fewer from each of many, 2048 in all: at 256 each, ogre's 44 parts cost
    // about 3 million evaluations an iteration, more than all the rest of the measurement.
    const std::size_t rays = (std::max)(std::size_t(8), (std::min)(std::size_t(256), 2048 / (std::max)(std::size_t(1), seeds.size())));
    std::vector<std::vector<Vec3>> on_ray(seeds.size() * rays);
    parallel_for_ranges(on_ray.size(), 4, [&](std::size_t b, std::size_t e) {
      poll();
      for(std::size_t r = b; r < e; ++r) {
        const Vec3& s0 = seeds[r / rays];
        const double phi = M_PI * (3 - std::sqrt(5.0)), z = 1 - 2 * (double(r % rays) + 0.5) / double(rays);
        const double rho = std::sqrt(1 - z * z);
        const Vec3 d{{rho * std::cos(phi * double(r % rays)), rho * std::sin(phi * double(r % rays)), z}};
        const double step = h / 4;
        Vec3 prev = s0;
        bool prev_negative = f.value(s0) < 0;
        for(double t = step; t < 2 * sphere_radius; t += step) {
          const Vec3 p = add_scaled(s0, t, d);
          if(dot(p, p) > sphere_radius * sphere_radius) break;
          const bool negative = f.value(p) < 0;
          if(negative != prev_negative) on_ray[r].push_back(bisect(f, prev, p));
          prev = p;
          prev_negative = negative;
        }
      }
    });
    for(const auto& hits : on_ray) x.insert(x.end(), hits.begin(), hits.end());
    std::vector<Point_3> q;
    q.reserve(x.size());
    for(const Vec3& p : x) q.push_back(user(p));
    measure_zero_set_points(x, q, m);
  }

  // Points of the zero set, `x` normalized and `q` the same in user coordinates, measured against the
  // mesh: the largest distance, and those beyond select_fraction * tol as zero-set errors (sorted,
  // worst first). Points whose closest mesh point is near a hole's rim do not count (the zero set
  // must close the hole). Returns the closest points.
  std::vector<typename Oracle::Point_and_triangle> measure_zero_set_points(const std::vector<Vec3>& x, const std::vector<Point_3>& q,
                                                                         Measurement& m)
  {
    const auto t_oracle = Clock::now();
    const auto closest = oracle_.closest_points(q);
    const auto inside = oracle_.are_inside(q);
    report_.seconds_oracle += seconds_since(t_oracle);
    for(std::size_t i = 0; i < q.size(); ++i) {
      const Vec3 c = normalize(closest[i].first);
      if(near_rim(c)) continue;
      const double d = std::sqrt(squared_distance(x[i], c));
      m.max_zero_set_error = (std::max)(m.max_zero_set_error, d);
      if(d > select_fraction * tol_) m.zero_set_errors.push_back({x[i], inside[i] ? -d : d, d});
    }
    std::stable_sort(m.zero_set_errors.begin(), m.zero_set_errors.end(),
                     [](const Validation_grid::Disagreement& a, const Validation_grid::Disagreement& b) { return a.error > b.error; });
    return closest;
  }

  // Far from the tolerance and no longer getting closer while the centres keep growing: an input
  // this fit cannot follow (walls or gaps far thinner than the tolerance, a huge opening the zero set
  // must span). Going on to the caps would cost minutes of ever larger solves for nothing.
  // Or stuck at one spot: the worst error of the last iterations sat at the same place without
  // falling (a wall or gap thinner than the tolerance there: ogre's 0.05% walls held one spot at
  // 0.4% for forty iterations while the centres crept up).
  bool stalled() const
  {
    const auto& its = report_.iterations;
    const std::size_t window = 6;
    if(its.size() < window + 2 || its.back().max_error <= tol_) return false;
    const std::size_t split = its.size() - window;
    double before = std::numeric_limits<double>::infinity(), recent = before;
    for(std::size_t i = 0; i < split; ++i) before = (std::min)(before, its[i].max_error);
    for(std::size_t i = split; i < its.size(); ++i) recent = (std::min)(recent, its[i].max_error);
    if(!(recent > 0.9 * before)) return false;
    if(its.back().max_error > 3 * tol_ && its.back().centers >= 2 * its[split - 1].centers) return true;
    bool one_spot = true;
    for(std::size_t i = split; i < its.size(); ++i)
      one_spot = one_spot && squared_distance(worst_trail_[i], worst_trail_.back()) <= 16 * tol_ * tol_;
    return one_spot;
  }

  // Where a measurement's largest error lies.
  static Vec3 worst_point(const Measurement& m)
  {
    if(!m.zero_set_errors.empty() && m.max_zero_set_error > m.max_surface_error) return m.zero_set_errors.front().p;
    return m.surface.empty() ? Vec3{{0, 0, 0}} : m.surface.front().p;
  }

  // The mesh check: the zero set meshed as the user will mesh it, every vertex measured against the
  // input. Vertices beyond select_fraction * tol join the zero-set errors (they become constraints
  // with their exact signed distance); the mesh is kept for the report if the function converges.
  void check_by_meshing(const Current_function& f, Measurement& m)
  {
    phase("mesh check");
    Cubic_rbf_model snapshot = model_of(f);
    const double reached = report_.max_error;
    report_.max_error = m.max_error;  // the mesher's facet distance follows the measured error
    finish(snapshot);
    report_.max_error = reached;
    m.mesh_checked = true;
    if(mesh_and_measure(snapshot, m)) m.max_error = (std::max)(m.max_error, m.max_zero_set_error);
    else m.unchecked = m.mesher_failed = true;
  }

  // The topology of the input and of a checked mesh, and whether they agree where the input has a
  // topology to keep (see Fitting_topology).
  Fitting_topology topology_of(const std::vector<std::array<double, 3>>& points,
                               const std::vector<std::array<std::size_t, 3>>& triangles) const
  {
    Fitting_topology t;
    t.input_euler = report_.input.euler_characteristic();
    t.input_components = report_.input.components;
    if(triangles.empty()) return t;
    const Soup_topology mesh = analyze_soup(points.size(), [&](std::size_t i) { return points[i]; }, triangles);
    t.result_meshed = true;
    t.result_euler = long(mesh.vertices) - long(mesh.edges) + long(triangles.size());
    t.result_components = mesh.number_of_components;
    if(keep_topology_) t.kept = t.result_euler == t.input_euler && t.result_components == t.input_components;
    return t;
  }

  // The checked mesh's topology against the input's (into `m`) and, where they differ, where: a
  // handle through a wall thinner than the tolerance, or a bridge across such a gap, has every
  // vertex within the tolerance of the input, so the distances pass it. The midpoints of the
  // input's thin parts are probed (probe_thin_parts()): where f's sign is not the oracle's, the
  // probe becomes a topology error (a constraint with its exact signed distance), and the places
  // reported are where they lie (else the vertices whose normal lies across the input's).
  void check_topology(const Current_function& f, Measurement& m)
  {
    const Fitting_topology t = topology_of(checked_points_, checked_triangles_);
    m.topology_kept = t.kept;
    if(t.kept != false) return;
    std::vector<Fitting_error_location> found;
    const std::vector<Fitting_error_location> across = probe_across(f, m, found);
    probe_thin_parts(f, m, found);
    for(const auto& l : spread_worst(found.empty() ? across : std::move(found))) m.topology_places.push_back(l.point);
  }

  // A handle's or a bridge's normals lie across the input's, and a bubble along a sheet has them
  // reversed. The vertices whose normal (f's gradient) is more than 60 degrees from the input's
  // normal at their closest point (returned) are probed an eighth, a quarter and half a tolerance
  // from the zero set on both sides, and a probe becomes a topology error
  // where f's sign is not the oracle's inside a thin part of the input: the sign changes again
  // within a tolerance beyond it, away from its closest point. Without that condition the probes
  // also catch the zero set lying within the tolerance but off the input, and their dense
  // constraints gave cheburashka handles. The vertices and their closest points are the last
  // mesh check's (mesh_and_measure()).
  std::vector<Fitting_error_location> probe_across(const Current_function& f, Measurement& m, std::vector<Fitting_error_location>& found)
  {
    const std::vector<Vec3>& x = checked_x_;
    const auto& closest = checked_closest_;
    static constexpr std::array<double, 6> steps{{0.125, 0.25, 0.5, -0.125, -0.25, -0.5}};  // tolerances
    std::vector<Vec3> direction(x.size());  // f's gradient, unit
    std::vector<double> cosine(x.size());  // its cosine with the input's normal
    parallel_for_ranges(x.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) {
        const Value_and_gradient g = f(x[i]);
        const double gn = std::sqrt(g.gx * g.gx + g.gy * g.gy + g.gz * g.gz);
        direction[i] = gn > 0 ? Vec3{{g.gx / gn, g.gy / gn, g.gz / gn}} : Vec3{{0, 0, 0}};
        cosine[i] = gn > 0 ? dot(direction[i], sampler_->normal(closest[i].second)) : 1.0;
      }
    });
    std::vector<Fitting_error_location> across;
    std::vector<Vec3> probes;
    for(std::size_t i = 0; i < x.size(); ++i) {
      if(!(cosine[i] < 0.5)) continue;
      across.push_back(Fitting_error_location{checked_points_[i], 1 - cosine[i]});
      for(double s : steps) probes.push_back(add_scaled(x[i], s * tol_, direction[i]));
    }
    // Wrongly signed probes, then the point a tolerance beyond each, away from its closest point.
    std::vector<Point_3> q;
    q.reserve(probes.size());
    for(const Vec3& p : probes) q.push_back(user(p));
    const auto t_oracle = Clock::now();
    const auto answers = oracle_.queries(q);
    const auto nearest = oracle_.closest_points(q);
    report_.seconds_oracle += seconds_since(t_oracle);
    std::vector<double> fv(probes.size());
    parallel_for_ranges(probes.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t j = b; j < e; ++j) fv[j] = f.value(probes[j]);
    });
    std::vector<std::size_t> wrong;
    std::vector<Point_3> beyond;
    for(std::size_t j = 0; j < probes.size(); ++j) {
      const auto& a = answers[j];
      if(Oracle::is_ambiguous(a.oriented_winding_number) || near_rim(probes[j]) || (fv[j] < 0) == a.inside) continue;
      const Vec3 away = sub(probes[j], normalize(nearest[j].first));
      const double len = norm(away);
      if(!(len > 0)) continue;
      wrong.push_back(j);
      beyond.push_back(user(add_scaled(probes[j], tol_ / len, away)));
    }
    const auto beyond_inside = oracle_.are_inside(beyond);
    std::vector<char> vertex_found(across.size(), 0);
    for(std::size_t k = 0; k < wrong.size(); ++k) {
      const std::size_t j = wrong[k];
      if((beyond_inside[k] != 0) == answers[j].inside) continue;  // no other sheet within a tolerance
      const double d = CGAL::to_double(answers[j].distance) / diagonal_;
      m.topology_errors.emplace_back(probes[j], answers[j].inside ? -d : d);
      vertex_found[j / steps.size()] = 1;
    }
    for(std::size_t k = 0; k < across.size(); ++k)
      if(vertex_found[k]) found.push_back(across[k]);
    return across;
  }

  // The input's parts thinner than the tolerance: where the input's other sheet lies, facing,
  // within tol along the normal (inward: a wall; outward: a gap). A fit that merges two parts across
  // such a gap or opens such a wall is wrong at the midpoint between the sheets, and its mesh has no
  // vertex there to probe from. 100,000 random surface samples find the thin triangles; each is
  // then sampled about every tolerance (a merged patch can be a few tolerances wide), at most
  // 200,000 in all, and the midpoints found there are kept. Done once, at the first check whose
  // topology differs; the midpoints are probed at every such check.
  void find_thin_parts()
  {
    thin_parts_found_ = true;
    std::mt19937_64 rng(options_.seed() + 1);  // the fit's own draws stay as they were
    std::vector<std::size_t> thin_triangles;
    thin_midpoints(sampler_->random_samples(100000, rng), &thin_triangles);
    std::sort(thin_triangles.begin(), thin_triangles.end());
    thin_triangles.erase(std::unique(thin_triangles.begin(), thin_triangles.end()), thin_triangles.end());
    const std::vector<Surface_sample> dense = sampler_->samples_on(thin_triangles, tol_, 200000, rng);
    thin_midpoints(dense, nullptr);
  }

  // The midpoints between `samples` and the input's facing sheet within tol (find_thin_parts())
  // into thin_midpoints_ with their exact signed distances; the triangles of the samples that have
  // one into `triangles`, if not null.
  void thin_midpoints(const std::vector<Surface_sample>& samples, std::vector<std::size_t>* triangles)
  {
    static constexpr std::array<double, 4> steps{{-0.5, -1.0, 0.5, 1.0}};  // tolerances along the outward normal
    std::vector<Point_3> q;
    q.reserve(steps.size() * samples.size());
    for(const Surface_sample& x : samples)
      for(double s : steps) q.push_back(user(add_scaled(x.p, s * tol_, x.n)));
    const auto inside = oracle_.are_inside(q);
    const auto other = oracle_.closest_points(q);
    std::vector<Vec3> mid;
    for(std::size_t i = 0; i < samples.size(); ++i)
      for(std::size_t side = 0; side < 2; ++side)
        for(std::size_t j = steps.size() * i + 2 * side; j < steps.size() * i + 2 * side + 2; ++j) {
          if((inside[j] != 0) == (side == 0)) continue;  // still on this side of the sheet
          if(dot(sampler_->normal(other[j].second), samples[i].n) < -0.5) {
            const Vec3 c = normalize(other[j].first);
            mid.push_back({{(samples[i].p[0] + c[0]) / 2, (samples[i].p[1] + c[1]) / 2, (samples[i].p[2] + c[2]) / 2}});
            if(triangles) triangles->push_back(samples[i].triangle);
          }
          break;
        }
    q.clear();
    for(const Vec3& p : mid) q.push_back(user(p));
    const auto answers = oracle_.queries(q);
    for(std::size_t k = 0; k < mid.size(); ++k) {
      const auto& a = answers[k];
      if(Oracle::is_ambiguous(a.oriented_winding_number) || near_rim(mid[k])) continue;
      const double d = CGAL::to_double(a.distance) / diagonal_;
      thin_midpoints_.emplace_back(mid[k], a.inside ? -d : d);
    }
  }

  // The midpoints of the input's thin parts (find_thin_parts()) where f's sign is not the oracle's.
  void probe_thin_parts(const Current_function& f, Measurement& m, std::vector<Fitting_error_location>& found)
  {
    if(!thin_parts_found_) {
      const auto t_oracle = Clock::now();
      find_thin_parts();
      report_.seconds_oracle += seconds_since(t_oracle);
    }
    std::vector<double> fv(thin_midpoints_.size());
    parallel_for_ranges(fv.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t k = b; k < e; ++k) fv[k] = f.value(thin_midpoints_[k].first);
    });
    for(std::size_t k = 0; k < fv.size(); ++k) {
      const auto& [p, d] = thin_midpoints_[k];
      if((fv[k] < 0) == (d < 0)) continue;
      m.topology_errors.emplace_back(p, d);
      found.push_back(Fitting_error_location{to_array(user(p)), std::abs(d)});
    }
  }

  static std::array<double, 3> to_array(const Point_3& p)
  {
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }

  // A fit that stops short of the tolerance (a cap, a stall) is judged on its mesh too: the error it
  // reports is then the mesh's, which its samples underestimate (ogre: samples 0.125%, mesh 0.41%),
  // and `varimp fit --mesh` writes that mesh. Not after the time budget or the caller's stop.
  // The best function by its samples may be worse on its mesh than an earlier one whose mesh was
  // checked (teapot: samples 0.10%, its mesh 0.90%, an earlier checked mesh 0.35%): then the
  // earlier one is the result.
  void check_unconverged(Cubic_rbf_model& best)
  {
    if(report_.converged || !mesher_ || !options_.mesh_check() || best.size() == 0 ||
       report_.stop_reason == "time_budget" || report_.stop_reason == "callback" || report_.stop_reason == "interrupted")
      return;
    phase("final mesh check");
    Cubic_rbf_model snapshot = best;
    finish(snapshot);
    Measurement m;
    if(!mesh_and_measure(snapshot, m)) {  // the function kept has nothing to mesh
      report_.encloses_volume = false;
      return;
    }
    report_.max_error = (std::max)(report_.max_error, m.max_zero_set_error);
    const Cubic_centers_view view{snapshot.cx.data(), snapshot.cy.data(), snapshot.cz.data(), snapshot.weights.data(), snapshot.size()};
    check_topology(Current_function{view, snapshot.polynomial}, m);
    report_.topology.places = m.topology_places;
    if(best_checked_.score < score_of(report_.max_error, report_.sign_errors)) {
      Checked& c = best_checked_;
      best = std::move(c.model);
      publish(std::move(c.figures));
      report_.surface_points = std::move(c.points);
      report_.surface_triangles = std::move(c.triangles);
      return;
    }
    std::vector<Fitting_error_location> worst = error_locations(m);
    worst.insert(worst.end(), report_.worst.begin(), report_.worst.end());
    report_.worst = spread_worst(std::move(worst));
    report_.surface_points.swap(checked_points_);
    report_.surface_triangles.swap(checked_triangles_);
  }

  // What the report says of the function it returns.
  struct Figures
  {
    double max_error = 0, mean_error = 0;
    std::size_t sign_errors = 0, centers = 0;
    std::vector<Fitting_error_location> worst;
    std::vector<std::array<double, 3>> topology_places;
  };

  Figures figures_of(const Measurement& m) const
  {
    return Figures{m.max_error, m.mean_error, m.sign_errors.size(), solver_.size(), worst_locations(m), m.topology_places};
  }

  void publish(Figures r)
  {
    report_.max_error = r.max_error;
    report_.mean_error = r.mean_error;
    report_.sign_errors = r.sign_errors;
    report_.centers = r.centers;
    report_.worst = std::move(r.worst);
    report_.topology.places = std::move(r.topology_places);
  }

  // Functions compare by their largest error, any sign error counting more than every distance.
  static double score_of(double max_error, std::size_t sign_errors)
  {
    return max_error + (sign_errors == 0 ? 0.0 : 1.0 + double(sign_errors));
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

  // Meshes `model` (into checked_points_ / checked_triangles_) and measures every vertex against the
  // input into `m`; false if the mesher found nothing to mesh.
  bool mesh_and_measure(const Cubic_rbf_model& model, Measurement& m)
  {
    ++report_.mesh_checks;
    checked_points_.clear();
    checked_triangles_.clear();
    checked_x_.clear();
    checked_closest_.clear();
    const auto t_mesh = Clock::now();
    try {
      mesher_(model, checked_points_, checked_triangles_, options_.cancel_flag());
    } catch(const Interrupted_error&) {
      report_.seconds_mesh_check += seconds_since(t_mesh);
      throw;
    } catch(const Error&) {  // nothing the mesher could mesh
      checked_points_.clear();
      checked_triangles_.clear();
    }
    report_.seconds_mesh_check += seconds_since(t_mesh);
    if(checked_points_.empty()) return false;
    std::vector<Point_3> q;
    q.reserve(checked_points_.size());
    for(const auto& p : checked_points_) {
      q.push_back(Point_3(p[0], p[1], p[2]));
      checked_x_.push_back(normalize(q.back()));
    }
    checked_closest_ = measure_zero_set_points(checked_x_, q, m);
    return true;
  }

  // Well-spread surface points (farthest-point sampling of random ones, creases included) with
  // offsets on both sides.
  void seed_constraints()
  {
    const std::size_t budget = (std::min)(options_.max_centers(), std::size_t(900));
    const std::size_t k = (std::max)(std::size_t(10), budget / 3);
    std::vector<Surface_sample> pool = sampler_->random_samples(30 * k, rng_);
    const std::vector<Surface_sample> creases = sampler_->crease_samples(3 * k, rng_);
    pool.insert(pool.end(), creases.begin(), creases.end());
    const std::vector<Surface_sample> seeds = Surface_sampler::farthest_point_subset(pool, k);
    for(const Surface_sample& s : seeds) add_constraint(s.p, 0.0);
    std::vector<Surface_sample> both;
    std::vector<int> sides;
    for(const Surface_sample& s : seeds) {
      both.push_back(s);
      sides.push_back(+1);
      both.push_back(s);
      sides.push_back(-1);
    }
    add_offsets(both, sides);
  }

  // Measures f: fresh random samples of the input and of the volume, and, unless `same_f` already
  // holds them (a measurement of this very f), the validation grid's nodes and the zero set's points,
  // which do not depend on the random draw.
  Measurement measure(const Current_function& f, const Measurement* same_f = nullptr)
  {
    const std::size_t N = solver_.size();
    // Fresh samples every iteration: the constraints were chosen on earlier ones, so the error
    // measured here is not biased low by them.
    const auto t_oracle = Clock::now();
    std::vector<Surface_sample> s = sampler_->random_samples((std::min)(std::max<std::size_t>(20000, 4 * N), std::size_t(80000)), rng_);
    const auto v = sampler_->vertex_samples(100000, rng_);  // all of them, up to 100k: one stray vertex is an error too
    const auto c = sampler_->crease_samples(sampler_->number_of_crease_edges() > 0 ? 5000 : 0, rng_);
    s.insert(s.end(), v.begin(), v.end());
    s.insert(s.end(), c.begin(), c.end());
    std::vector<Candidate> surface;
    surface.reserve(s.size());
    for(const Surface_sample& x : s)
      if(!near_rim(x.p)) surface.push_back(Candidate{x.p, x.n, 0, 0});

    // Volume samples: uniform in the meshers' bounding sphere, and in a band around the surface.
    std::vector<Vec3> volume;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    while(volume.size() < 10000) {
      const Vec3 p{{u(rng_), u(rng_), u(rng_)}};
      if(dot(p, p) <= 1) volume.push_back({{p[0] * sphere_radius, p[1] * sphere_radius, p[2] * sphere_radius}});
    }
    for(const Surface_sample& x : sampler_->random_samples(10000, rng_)) {
      const double t = u(rng_) * 3 * delta_;
      volume.push_back(add_scaled(x.p, t, x.n));
    }
    std::vector<Point_3> q;
    q.reserve(volume.size());
    for(const Vec3& p : volume) q.push_back(user(p));
    const auto answers = oracle_.queries(q);
    report_.seconds_oracle += seconds_since(t_oracle);

    const auto t_eval = Clock::now();
    parallel_for_ranges(surface.size(), 64, [&](std::size_t b, std::size_t e) {
      poll();  // evaluations take seconds at 50k centres: stop within a chunk
      for(std::size_t i = b; i < e; ++i) {
        const Value_and_gradient g = f(surface[i].p);
        const double gn = std::sqrt(g.gx * g.gx + g.gy * g.gy + g.gz * g.gz);
        surface[i].gradient_norm = gn;
        surface[i].error = std::abs(g.value) / (std::max)(gn, 1e-12);
      }
    });
    std::vector<double> fv(volume.size());
    parallel_for_ranges(volume.size(), 64, [&](std::size_t b, std::size_t e) {
      poll();
      for(std::size_t i = b; i < e; ++i) fv[i] = f.value(volume[i]);
    });
    report_.seconds_evaluate += seconds_since(t_eval);

    Measurement m;
    double sum = 0;
    for(const Candidate& x : surface) {
      m.max_surface_error = (std::max)(m.max_surface_error, x.error);
      sum += x.error;
    }
    std::vector<std::pair<Vec3, double>> volume_sign_errors;
    for(std::size_t i = 0; i < volume.size(); ++i) {
      const auto& a = answers[i];
      const double d = CGAL::to_double(a.distance) / diagonal_;
      if(d <= tol_ || Oracle::is_ambiguous(a.oriented_winding_number) || near_rim(volume[i])) continue;
      if((fv[i] < 0) != a.inside) volume_sign_errors.emplace_back(volume[i], a.inside ? -d : d);
    }
    // The grid's nodes and the zero set's points cost three quarters of a measurement (spot at 6,500
    // centres: 0.32 s of 0.42 s). While the samples fail on their own and the grid has found nothing
    // in its last measurement, they are measured only every fourth iteration: no function passes
    // without them.
    const bool samples_pass = m.max_surface_error <= tol_ && volume_sign_errors.empty();
    if(same_f) {
      m.grid_sign_errors = same_f->grid_sign_errors;
      m.sign_errors.assign(same_f->sign_errors.begin(), same_f->sign_errors.begin() + std::ptrdiff_t(same_f->grid_sign_errors));
      m.weak_nodes = same_f->weak_nodes;
      m.barely_signed = same_f->barely_signed;
      m.zero_set_errors = same_f->zero_set_errors;
      m.max_zero_set_error = same_f->max_zero_set_error;
    } else if(samples_pass || !grid_quiet_ || iterations_without_grid_ >= 3) {
      measure_grid_and_zero_set(f, m);
      grid_quiet_ = m.grid_sign_errors == 0 && m.zero_set_errors.empty() && m.barely_signed == 0;
      iterations_without_grid_ = 0;
    } else {
      m.zero_set_measured = false;
      ++iterations_without_grid_;
    }
    m.sign_errors.insert(m.sign_errors.end(), volume_sign_errors.begin(), volume_sign_errors.end());
    m.max_error = (std::max)(m.max_surface_error, m.max_zero_set_error);
    m.mean_error = surface.empty() ? 0.0 : sum / double(surface.size());
    std::stable_sort(surface.begin(), surface.end(), [](const Candidate& a, const Candidate& b) { return a.error > b.error; });
    m.surface.swap(surface);
    return m;
  }

  // What the validation grid's nodes and the zero set's own points say of f (into `m`).
  void measure_grid_and_zero_set(const Current_function& f, Measurement& m)
  {
    const auto t_eval = Clock::now();
    const auto& nodes = grid_->nodes();
    std::vector<double> at_nodes(nodes.size());
    parallel_for_ranges(nodes.size(), 64, [&](std::size_t b, std::size_t e) {
      poll();
      for(std::size_t i = b; i < e; ++i) at_nodes[i] = f.value(nodes[i]);
    });
    for(const auto& e : grid_->sign_errors(at_nodes)) m.sign_errors.emplace_back(e.p, e.signed_distance);
    m.grid_sign_errors = m.sign_errors.size();
    m.weak_nodes = grid_->weak_nodes(at_nodes, delta_);
    for(const auto& e : m.weak_nodes)  // f below a quarter of the distance (capped at the offset)
      if(e.error > 0.25 * (std::min)(std::abs(e.signed_distance), delta_)) ++m.barely_signed;
    measure_zero_set(f, at_nodes, m);
    report_.seconds_evaluate += seconds_since(t_eval);
  }

  // Adds the worst samples as constraints; false if none could be added.
  bool select_constraints(const Measurement& m)
  {
    if(select_constraints(m, tol_ / 2)) return true;
    // The interpolant can bulge beside the dense topology constraints of a thin wall, where the
    // surface's constraints left no room at tol/2 (horse): there, half of it.
    return !topology_grid_.empty() && select_constraints(m, tol_ / 4);
  }

  bool select_constraints(const Measurement& m, double min_spacing)
  {
    const std::size_t N = solver_.size();
    const std::size_t room = options_.max_centers() - N;
    const std::size_t budget = (std::min)(room, (std::max)(std::size_t(64), std::size_t(0.4 * double(N))));
    // New points of one batch are kept apart, so that one bulge does not take the whole batch: first
    // by half the current surface spacing, then (where errors cluster in few places) by half of that,
    // and so on down to the tolerance. Every constraint keeps min_spacing from the others but the
    // topology constraints (clear_of_constraints()).
    const double spacing = std::sqrt(sampler_->area() / double((std::max)(std::size_t(1), N / 2)));
    std::size_t added = add_topology_constraints(m, budget);
    std::vector<Surface_sample> offset_at;
    std::vector<int> offset_side;
    std::vector<char> taken(m.surface.size(), 0);
    for(double radius = (std::max)(tol_, 0.5 * spacing);; radius /= 2) {
      radius = (std::max)(radius, tol_);
      Point_hash_grid batch(radius);
      for(const Vec3& p : pending_points_) batch.insert(p);
      auto admissible = [&](const Vec3& p) {
        return clear_of_constraints(p, min_spacing) && !batch.has_point_within(p, radius);
      };
      for(const auto& [p, d] : m.sign_errors) {  // wrongly signed volume points get their exact value
        if(added >= budget / 4) break;
        if(!admissible(p)) continue;
        batch.insert(p);
        add_constraint(p, d);
        ++added;
      }
      // Points whose exact signed distance is known become constraints with it, up to `cap` a list.
      auto add_exact = [&](const auto& points, std::size_t cap) {
        std::size_t taken_here = 0;
        for(const auto& e : points) {
          if(taken_here >= cap || added >= budget) break;
          if(!admissible(e.p)) continue;
          batch.insert(e.p);
          add_constraint(e.p, e.signed_distance);
          ++added;
          ++taken_here;
        }
      };
      add_exact(m.zero_set_errors, budget / 4);  // zero-set points far from the mesh
      add_exact(m.weak_nodes, budget / 8);       // plateaus of f near 0 away from the surface
      for(std::size_t i = 0; i < m.surface.size(); ++i) {
        const Candidate& c = m.surface[i];
        if(c.error <= select_fraction * tol_ || added >= budget) break;
        if(taken[i] || !admissible(c.p)) continue;
        taken[i] = 1;
        batch.insert(c.p);
        add_constraint(c.p, 0.0);
        ++added;
        if(!(c.gradient_norm >= 0.7 && c.gradient_norm <= 1.4) && added < budget) {
          offset_at.push_back(Surface_sample{c.p, c.n});
          offset_side.push_back(+1);
          ++added;
        }
      }
      if(added >= budget / 2 || radius <= tol_) break;
    }
    const auto t_oracle = Clock::now();
    add_offsets(offset_at, offset_side);
    report_.seconds_oracle += seconds_since(t_oracle);
    return !pending_points_.empty();
  }

  // The topology errors of a checked mesh as constraints, up to `budget`. They lie within the
  // tolerance of the input, in walls and gaps thinner than it, where other constraints may be nearer
  // than the tol/2 kept elsewhere: each keeps half its distance to the input (at least tol/16) from
  // every constraint, and a quarter tolerance from the others of its batch.
  std::size_t add_topology_constraints(const Measurement& m, std::size_t budget)
  {
    std::size_t added = 0;
    Point_hash_grid batch(tol_ / 4);
    for(const auto& [p, d] : m.topology_errors) {
      if(added >= budget) break;
      const double apart = (std::min)(tol_ / 2, (std::max)(tol_ / 16, std::abs(d) / 2));
      if(constraints_grid_.has_point_within(p, apart) || topology_grid_.has_point_within(p, apart) || batch.has_point_within(p, tol_ / 4))
        continue;
      batch.insert(p);
      add_constraint(p, d, true);
      ++added;
    }
    return added;
  }

  // The largest errors of a measurement (worst first, at most 10, apart: see spread_worst()).
  std::vector<Fitting_error_location> worst_locations(const Measurement& m) const { return spread_worst(error_locations(m)); }

  // Every error of a measurement beyond the tolerance, both ways (input samples far from the zero
  // set, zero-set points far from the input), in user coordinates.
  std::vector<Fitting_error_location> error_locations(const Measurement& m) const
  {
    std::vector<Fitting_error_location> out;
    auto add = [&](const Vec3& u, double error) {
      const Point_3 p = user(u);
      out.push_back(Fitting_error_location{to_array(p), error});
    };
    for(const Candidate& c : m.surface) {
      if(c.error <= tol_) break;
      add(c.p, c.error);
    }
    for(const auto& z : m.zero_set_errors) {
      if(z.error <= tol_) break;
      add(z.p, z.error);
    }
    return out;
  }

  // The largest of `locations`, at most 10, each at least 2% of the diagonal from the others.
  std::vector<Fitting_error_location> spread_worst(std::vector<Fitting_error_location> locations) const
  {
    std::stable_sort(locations.begin(), locations.end(), [](const auto& a, const auto& b) { return a.error > b.error; });
    std::vector<Fitting_error_location> out;
    for(const Fitting_error_location& l : locations) {
      if(out.size() >= 10) break;
      bool apart = true;
      for(const auto& o : out)
        apart = apart && squared_distance(o.point, l.point) > 4e-4 * diagonal_ * diagonal_;
      if(apart) out.push_back(l);
    }
    return out;
  }

  Cubic_rbf_model model_of(const Current_function& f) const
  {
    Cubic_rbf_model m;
    m.origin = origin_;
    m.scale = diagonal_;
    m.cx = solver_.x();
    m.cy = solver_.y();
    m.cz = solver_.z();
    m.weights = solver_.weights();
    m.polynomial = f.c;
    return m;
  }

  // The bounding sphere, the reached tolerance, and one inner point per component of the input.
  void finish(Cubic_rbf_model& m)
  {
    m.bounding_sphere = {{origin_[0], origin_[1], origin_[2], sphere_radius * diagonal_}};
    m.tolerance = report_.max_error;
    const Cubic_centers_view view{m.cx.data(), m.cy.data(), m.cz.data(), m.weights.data(), m.size()};
    for(const Vec3& u : inner_points(Current_function{view, m.polynomial})) {
      const Point_3 p = user(u);
      m.inner_points.push_back(to_array(p));
    }
  }

  // One point with f < 0 per part of the input (normalized coordinates; a part is a closed shell or
  // a component's other faces, so a ball touching its cavity at a vertex gets its own): the most
  // negative of points just inside up to 64 of its triangles. These seed the meshers.
  std::vector<Vec3> inner_points(const Current_function& f) const
  {
    const auto& tris = oracle_.triangles();
    std::vector<std::vector<std::size_t>> by_part(oracle_.parts().size());
    for(std::size_t t = 0; t < tris.size(); ++t) by_part[oracle_.part(t)].push_back(t);
    std::vector<Vec3> out;
    for(const auto& faces : by_part) {
      if(faces.empty()) continue;
      double best = 0;
      Vec3 best_point{{0, 0, 0}};
      const std::size_t step = (std::max)(std::size_t(1), faces.size() / 64);
      for(std::size_t k = 0; k < faces.size(); k += step) {
        const auto& t = tris[faces[k]];
        const Vec3 &a = points_[t[0]], &b = points_[t[1]], &c = points_[t[2]];
        const Vec3& n = sampler_->normal(faces[k]);
        if(dot(n, n) == 0) continue;  // degenerate
        const Vec3 centre{{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}};
        for(double depth : {delta_, delta_ / 4, 4 * tol_, tol_}) {
          const Vec3 p = add_scaled(centre, -depth, n);
          const double v = f.value(p);
          if(v < best) { best = v; best_point = p; }
        }
      }
      if(best < 0) out.push_back(best_point);
    }
    return out;
  }

  // The meshers' bounding sphere: the box's circumsphere with a 10% margin (normalized radius).
  static constexpr double sphere_radius = 0.55;

  const Oracle& oracle_;
  const Fitting_options& options_;
  Fitting_report& report_;
  Zero_set_mesher mesher_;
  std::vector<std::array<double, 3>> checked_points_;  // the last mesh check's mesh
  std::vector<std::array<std::size_t, 3>> checked_triangles_;
  std::vector<Vec3> checked_x_;  // its vertices, normalized, and their closest points of the input
  std::vector<typename Oracle::Point_and_triangle> checked_closest_;
  bool keep_topology_ = false;  // the input has a topology the checked meshes must keep (Fitting_topology::kept)
  bool thin_parts_found_ = false;
  std::vector<std::pair<Vec3, double>> thin_midpoints_;  // and their exact signed distances (find_thin_parts())
  bool grid_quiet_ = false;  // the last measurement of the grid and the zero set found nothing (measure())
  std::size_t iterations_without_grid_ = 0;
  Checked best_checked_;
  std::vector<Vec3> worst_trail_;  // where each iteration's largest error lay (stalled())
  Clock::time_point start_;
  std::mt19937_64 rng_;
  std::array<double, 3> origin_{{0, 0, 0}};
  double diagonal_ = 1;
  std::vector<Vec3> points_;
  double tol_ = 1e-3, delta_ = 1e-2;
  const Surface_sampler* sampler_ = nullptr;
  std::unique_ptr<Point_hash_grid> rim_;
  std::unique_ptr<Validation_grid> grid_;
  Point_hash_grid constraints_grid_{1e-3};
  Point_hash_grid topology_grid_{1e-3};  // the topology constraints (add_topology_constraints())
  Cubic_rbf_solver solver_;
  std::vector<Vec3> pending_points_;
  std::vector<double> pending_values_;
};

/// Runs the fitting loop; see make_variational_implicit().
template <class Oracle>
Cubic_rbf_model fit_cubic_rbf(const Oracle& oracle, const Fitting_options& options, Fitting_report& report,
                              Zero_set_mesher mesher = Zero_set_mesher())
{
  check_fitting_options(options, oracle.triangles().size());
  Fitting_loop<Oracle> loop(oracle, options, report, std::move(mesher));
  return loop.run();
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_LOOP_H
