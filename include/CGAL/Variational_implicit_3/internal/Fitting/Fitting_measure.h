// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The loop's measurement of a function against the input, both ways: fresh random samples of the
// input (its distance to the zero set, |f| / |grad f|, bounded by a zero found nearer where f is
// flat: zero_set_distance.h) and of the volume (f's sign against the oracle's), the validation
// grid's nodes (Validation_grid.h) and the zero set's own points (grid-edge crossings and points on
// rays from the meshers' seeds, measured against the input).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_MEASURE_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_MEASURE_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Validation_grid.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/zero_set_distance.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

template <class Oracle>
class Fitting_measure
{
  typedef Fitting_context<Oracle> Context;
  typedef typename Oracle::Point_3 Point_3;
  typedef typename Context::Clock Clock;

public:
  /// Builds the validation grid of exact signed distances: the input's box with a 3% margin, 64
  /// cells along its longest side (the context's sampler must be set).
  explicit Fitting_measure(Context& context) : c_(context)
  {
    Vec3 lo = c_.points.front(), hi = c_.points.front();
    for(const Vec3& p : c_.points)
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
      const auto answers = c_.oracle.queries(c_.user(nodes));
      sd.resize(nodes.size());
      trusted.resize(nodes.size());
      for(std::size_t i = 0; i < nodes.size(); ++i) {
        const double d = CGAL::to_double(answers[i].distance) / c_.diagonal;
        sd[i] = answers[i].inside ? -d : d;
        trusted[i] = d > c_.tol && !Oracle::is_ambiguous(answers[i].oriented_winding_number) && !c_.near_rim(nodes[i]);
      }
    });
  }

  /// Measures f (of `centers` centres): fresh random samples of the input and of the volume, and,
  /// unless `same_f` already holds them (a measurement of this very f), the validation grid's nodes
  /// and the zero set's points, which do not depend on the random draw.
  Measurement operator()(const Current_function& f, std::size_t centers, const Measurement* same_f = nullptr)
  {
    std::mt19937_64& rng = c_.rng;
    Fitting_report& report = c_.report;
    const Surface_sampler& sampler = *c_.sampler;
    // Fresh samples every iteration: the constraints were chosen on earlier ones, so the error
    // measured here is not biased low by them.
    const auto t_oracle = Clock::now();
    std::vector<Surface_sample> s = sampler.random_samples((std::min)(std::max<std::size_t>(20000, 4 * centers), std::size_t(80000)), rng);
    const auto v = sampler.vertex_samples(100000, rng);  // all of them, up to 100k: one stray vertex is an error too
    const auto cr = sampler.crease_samples(sampler.number_of_crease_edges() > 0 ? 5000 : 0, rng);
    s.insert(s.end(), v.begin(), v.end());
    s.insert(s.end(), cr.begin(), cr.end());
    std::vector<Candidate> surface;
    surface.reserve(s.size());
    for(const Surface_sample& x : s)
      if(c_.sample_counts(x.p)) surface.push_back(Candidate{x.p, x.n});

    // Volume samples: uniform in the meshers' bounding sphere, and in a band around the surface.
    std::vector<Vec3> volume;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = Context::sphere_radius;
    while(volume.size() < 10000) {
      const Vec3 p{{u(rng), u(rng), u(rng)}};
      if(dot(p, p) <= 1) volume.push_back({{p[0] * r, p[1] * r, p[2] * r}});
    }
    for(const Surface_sample& x : sampler.random_samples(10000, rng)) {
      const double t = u(rng) * 3 * c_.delta;
      volume.push_back(add_scaled(x.p, t, x.n));
    }
    const auto answers = c_.oracle.queries(c_.user(volume));
    report.seconds_oracle += Context::seconds_since(t_oracle);

    const auto t_eval = Clock::now();
    parallel_for_ranges(surface.size(), 64, [&](std::size_t b, std::size_t e) {
      c_.poll();  // evaluations take seconds at 50k centres: stop within a chunk
      for(std::size_t i = b; i < e; ++i) {
        const Value_and_gradient g = f(surface[i].p);
        const double gn = g.gradient_norm();
        surface[i].gradient_norm = gn;
        surface[i].first_order = surface[i].error = std::abs(g.value) / (std::max)(gn, 1e-12);
      }
    });
    // Where f is flat its first-order distance overstates: there a zero found nearer bounds it, and
    // the bound decides whether the function passes (the first-order distance still ranks the
    // samples for constraints: Constraint_selection). Beast's samples beyond the tolerance late in
    // its fit had |grad f| of 0.01-0.2; with the bound its fit converged for the first time
    // (benchmark/README.md, "Where f is flat").
    parallel_for_ranges(surface.size(), 1024, [&](std::size_t b, std::size_t e) {
      c_.poll();
      for(std::size_t i = b; i < e; ++i) {
        Candidate& x = surface[i];
        if(x.error > c_.tol && x.gradient_norm < flat_gradient)
          x.error = (std::min)(x.error, zero_set_distance_bound(f, x.p, x.n, x.error, 0.1 * c_.tol, crossing_gradient));
      }
    });
    std::vector<double> fv(volume.size());
    parallel_for_ranges(volume.size(), 64, [&](std::size_t b, std::size_t e) {
      c_.poll();
      for(std::size_t i = b; i < e; ++i) fv[i] = f.value(volume[i]);
    });
    report.seconds_evaluate += Context::seconds_since(t_eval);

    Measurement m;
    double sum = 0;
    for(const Candidate& x : surface) {
      m.max_surface_error = (std::max)(m.max_surface_error, x.error);
      sum += x.error;
    }
    std::vector<std::pair<Vec3, double>> volume_sign_errors;
    for(std::size_t i = 0; i < volume.size(); ++i) {
      const auto& a = answers[i];
      const double d = CGAL::to_double(a.distance) / c_.diagonal;
      if(d <= c_.tol || Oracle::is_ambiguous(a.oriented_winding_number) || c_.near_rim(volume[i])) continue;
      if((fv[i] < 0) != a.inside) volume_sign_errors.emplace_back(volume[i], a.inside ? -d : d);
    }
    drop_over_holes(volume_sign_errors);
    // The grid's nodes and the zero set's points cost three quarters of a measurement (spot at 6,500
    // centres: 0.32 s of 0.42 s). While the samples fail on their own and the grid has found nothing
    // in its last measurement, they are measured only every fourth iteration: no function passes
    // without them.
    const bool samples_pass = m.max_surface_error <= c_.tol && volume_sign_errors.empty();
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

  /// Points of the zero set, `x` normalized and `q` the same in user coordinates, measured against
  /// the input: the largest distance, and those beyond select_fraction * tol as zero-set errors
  /// (sorted, worst first). Points over a hole do not count (the zero set must close the hole): those
  /// whose closest input point is near its rim, and, where the input is followed up to its rims, those
  /// whose winding number is ambiguous. Returns the closest points.
  std::vector<typename Oracle::Point_and_triangle> zero_set_points(const std::vector<Vec3>& x, const std::vector<Point_3>& q,
                                                                   Measurement& m) const
  {
    const auto t_oracle = Clock::now();
    const auto closest = c_.oracle.closest_points(q);
    const auto w = c_.oracle.oriented_winding_numbers(q);
    c_.report.seconds_oracle += Context::seconds_since(t_oracle);
    // The middle of a wide hole's cap can lie nearer the input elsewhere than the rim (a cap that
    // sags into a cup's mouth is nearer the cup's wall), where the winding number, falling off like
    // a soap film across the hole, is ambiguous. Counted, such points stalled CGAL's holes.off at
    // 11% of the diagonal: their constraints, signed by a winding number near 1/2, pushed the cap about.
    for(std::size_t i = 0; i < q.size(); ++i) {
      const Vec3 p = c_.normalize(closest[i].first);
      if(c_.near_rim(p) || (c_.follow_rims && Oracle::is_ambiguous(w[i]))) continue;
      const double d = std::sqrt(squared_distance(x[i], p));
      m.max_zero_set_error = (std::max)(m.max_zero_set_error, d);
      if(d > Context::select_fraction * c_.tol) m.zero_set_errors.push_back({x[i], w[i] >= 0.5 ? -d : d, d});
    }
    std::stable_sort(m.zero_set_errors.begin(), m.zero_set_errors.end(),
                     [](const Validation_grid::Disagreement& a, const Validation_grid::Disagreement& b) { return a.error > b.error; });
    return closest;
  }

private:
  // What the validation grid's nodes and the zero set's own points say of f (into `m`).
  void measure_grid_and_zero_set(const Current_function& f, Measurement& m)
  {
    const auto t_eval = Clock::now();
    const auto& nodes = grid_->nodes();
    std::vector<double> at_nodes(nodes.size());
    parallel_for_ranges(nodes.size(), 64, [&](std::size_t b, std::size_t e) {
      c_.poll();
      for(std::size_t i = b; i < e; ++i) at_nodes[i] = f.value(nodes[i]);
    });
    for(const auto& e : grid_->sign_errors(at_nodes)) m.sign_errors.emplace_back(e.p, e.signed_distance);
    drop_over_holes(m.sign_errors);
    m.grid_sign_errors = m.sign_errors.size();
    m.weak_nodes = grid_->weak_nodes(at_nodes, c_.delta);
    drop_over_holes(m.weak_nodes);  // a cap comes closer than the input: f is small there by right
    for(const auto& e : m.weak_nodes)  // f below a quarter of the distance (capped at the offset)
      if(e.error > 0.25 * (std::min)(std::abs(e.signed_distance), c_.delta)) ++m.barely_signed;
    measure_zero_set(f, at_nodes, m);
    c_.report.seconds_evaluate += Context::seconds_since(t_eval);
  }

  // Where the input is followed up to its rims (follow_rims), drops the sign errors and weak nodes
  // over a hole, those whose closest input point lies near its rim: there the inside is the cap's to
  // choose (a point near the rim itself never counts, see near_rim()), and so is how far from the
  // zero set a point lies (CGAL's half-cylinder roof `cylinder.off`, whose first function was
  // within half the tolerance, stalled on nodes beyond its open ends where f was near 0). The
  // winding number over a hole falls off like a soap film spanning it; holding the function to it
  // would make the cap meet the input at an edge, which the input, followed up to its rim, cannot
  // turn smoothly (an open tube stalled at 1.04 tolerances).
  static const Vec3& point_of(const std::pair<Vec3, double>& e) { return e.first; }
  static const Vec3& point_of(const Validation_grid::Disagreement& e) { return e.p; }
  template <class Error>
  void drop_over_holes(std::vector<Error>& errors) const
  {
    if(!c_.follow_rims || errors.empty()) return;
    const auto t_oracle = Clock::now();
    std::vector<Vec3> p;
    p.reserve(errors.size());
    for(const auto& e : errors) p.push_back(point_of(e));
    const auto closest = c_.oracle.closest_points(c_.user(p));
    std::size_t kept = 0;
    for(std::size_t i = 0; i < errors.size(); ++i)
      if(!c_.near_rim(c_.normalize(closest[i].first))) errors[kept++] = errors[i];
    errors.resize(kept);
    c_.report.seconds_oracle += Context::seconds_since(t_oracle);
  }

  // Below this |grad f| a sample's first-order distance is bounded (zero_set_distance_bound()) by a
  // zero where |grad f| is at least crossing_gradient. Zeros that f barely crosses counted at first,
  // and horse (seed 0) then passed its samples with handles through its thin walls that nine mesh
  // checks did not remove; counted from 0.3 on, it converged with its genus (from 0.1, not).
  static constexpr double flat_gradient = 0.7, crossing_gradient = 0.3;

  // A zero-set point on the segment [a, b], whose ends f separates, to within tol/10.
  Vec3 bisect(const Current_function& f, const Vec3& a, const Vec3& b) const { return internal::bisect(f, a, b, 0.1 * c_.tol); }

  // Zero-set points far from the input: grid-edge crossings and crossings along rays from the
  // meshers' seeds, each found by bisection, then measured against the input (zero_set_points()).
  void measure_zero_set(const Current_function& f, const std::vector<double>& at_nodes, Measurement& m)
  {
    // Bisection along each crossed edge down to tol/10: a point of the zero set whatever the
    // function does along the edge (linear interpolation or Newton steps can land off it).
    const double h = grid_->spacing();
    const std::vector<Validation_grid::Crossing> edges = grid_->crossings(at_nodes, 40000);
    std::vector<Vec3> x(edges.size());
    parallel_for_ranges(edges.size(), 64, [&](std::size_t b, std::size_t e) {
      c_.poll();
      for(std::size_t i = b; i < e; ++i) x[i] = bisect(f, edges[i].a, edges[i].b);
    });
    // Rays from the meshers' seeds, marched in steps of a quarter grid cell: every zero crossing on
    // them. The meshers start from the first crossing of such rays, so a bubble or sheet smaller than
    // a grid cell that a seed ray meets would be meshed: it must be seen here.
    const std::vector<Vec3> seeds = c_.inner_points(f);
    // 256 rays from one seed, fewer from each of many, 2048 in all: at 256 each, ogre's 44 parts cost
    // about 3 million evaluations an iteration, more than all the rest of the measurement.
    const std::size_t rays = (std::max)(std::size_t(8), (std::min)(std::size_t(256), 2048 / (std::max)(std::size_t(1), seeds.size())));
    const double r = Context::sphere_radius;
    std::vector<std::vector<Vec3>> on_ray(seeds.size() * rays);
    parallel_for_ranges(on_ray.size(), 4, [&](std::size_t b, std::size_t e) {
      c_.poll();
      for(std::size_t k = b; k < e; ++k) {
        const Vec3& s0 = seeds[k / rays];
        const double phi = M_PI * (3 - std::sqrt(5.0)), z = 1 - 2 * (double(k % rays) + 0.5) / double(rays);
        const double rho = std::sqrt(1 - z * z);
        const Vec3 d{{rho * std::cos(phi * double(k % rays)), rho * std::sin(phi * double(k % rays)), z}};
        const double step = h / 4;
        Vec3 prev = s0;
        bool prev_negative = f.value(s0) < 0;
        for(double t = step; t < 2 * r; t += step) {
          const Vec3 p = add_scaled(s0, t, d);
          if(dot(p, p) > r * r) break;
          const bool negative = f.value(p) < 0;
          if(negative != prev_negative) on_ray[k].push_back(bisect(f, prev, p));
          prev = p;
          prev_negative = negative;
        }
      }
    });
    for(const auto& hits : on_ray) x.insert(x.end(), hits.begin(), hits.end());
    zero_set_points(x, c_.user(x), m);
  }

  Context& c_;
  std::unique_ptr<Validation_grid> grid_;
  bool grid_quiet_ = false;  // the last measurement of the grid and the zero set found nothing
  std::size_t iterations_without_grid_ = 0;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_FITTING_MEASURE_H
