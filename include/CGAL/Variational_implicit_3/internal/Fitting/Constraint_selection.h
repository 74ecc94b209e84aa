// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which constraints the loop adds: the seed (well-spread surface points with offsets on both
// sides), then, after each measurement, the worst points it found — wrongly signed points and
// zero-set points with their exact signed distances, surface samples with value 0 (and an offset
// where |grad f| strays from 1), the topology check's probes — kept apart so that one bulge does
// not take a whole batch. New constraints wait here until the solver takes them (take_pending()).

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CONSTRAINT_SELECTION_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CONSTRAINT_SELECTION_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>
#include <CGAL/Variational_implicit_3/internal/Point_hash_grid.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

template <class Oracle>
class Constraint_selection
{
  typedef Fitting_context<Oracle> Context;
  typedef typename Oracle::Point_3 Point_3;
  typedef typename Context::Clock Clock;

public:
  explicit Constraint_selection(Context& context)
    : c_(context), constraints_grid_(context.tol / 2), topology_grid_(context.tol / 2)
  {}

  /// Well-spread surface points (farthest-point sampling of random ones, creases included) with
  /// offsets on both sides.
  void seed()
  {
    const std::size_t budget = (std::min)(c_.options.max_centers(), std::size_t(900));
    const std::size_t k = (std::max)(std::size_t(10), budget / 3);
    std::vector<Surface_sample> pool = c_.sampler->random_samples(30 * k, c_.rng);
    const std::vector<Surface_sample> creases = c_.sampler->crease_samples(3 * k, c_.rng);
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

  /// Adds the worst points of `m` (a measurement of a function of `centers` centres) as constraints;
  /// false if none could be added.
  bool select(const Measurement& m, std::size_t centers)
  {
    if(select(m, centers, c_.tol / 2)) return true;
    // The interpolant can bulge beside the dense topology constraints of a thin wall, where the
    // surface's constraints left no room at tol/2 (horse): there, half of it.
    return !topology_grid_.empty() && select(m, centers, c_.tol / 4);
  }

  /// Hands the constraints added since the last call to `solver` (its add_constraints()).
  template <class Solver>
  void take_pending(Solver& solver)
  {
    solver.add_constraints(pending_points_, pending_values_);
    pending_points_.clear();
    pending_values_.clear();
  }

private:
  void add_constraint(const Vec3& p, double value, bool topology = false)
  {
    pending_points_.push_back(p);
    pending_values_.push_back(value);
    (topology ? topology_grid_ : constraints_grid_).insert(p);
  }

  // No constraint within `spacing` of p (tol/2 unless the topology constraints crowd it, see
  // select()), nor a topology constraint within tol/16: they sit closer together, in walls and gaps
  // thinner than the tolerance, and must not keep the fit from following the surface beside them
  // (add_topology_constraints()).
  bool clear_of_constraints(const Vec3& p, double spacing) const
  {
    return !constraints_grid_.has_point_within(p, spacing) && !topology_grid_.has_point_within(p, c_.tol / 16);
  }

  // Off-surface constraints at p + side * delta * n (side = +1 outside, -1 inside) for every sample:
  // the value is the exact signed distance there; the offset is halved (up to three times) while the
  // offset point's closest surface point is not near p or its side is wrong, then dropped.
  void add_offsets(const std::vector<Surface_sample>& samples, const std::vector<int>& sides)
  {
    std::vector<std::size_t> todo(samples.size());
    std::iota(todo.begin(), todo.end(), std::size_t(0));
    double d = c_.delta;
    for(int round = 0; round < 4 && !todo.empty(); ++round, d /= 2) {
      std::vector<Point_3> q;
      for(std::size_t i : todo) q.push_back(c_.user(add_scaled(samples[i].p, sides[i] * d, samples[i].n)));
      const auto closest = c_.oracle.closest_points(q);
      const auto inside = c_.oracle.are_inside(q);
      std::vector<std::size_t> retry;
      for(std::size_t k = 0; k < todo.size(); ++k) {
        const std::size_t i = todo[k];
        const Vec3 u = c_.normalize(q[k]);
        const Vec3 p = c_.normalize(closest[k].first);
        const double dist = std::sqrt(squared_distance(u, p));
        const bool right_side = (inside[k] != 0) == (sides[i] < 0);
        if(right_side && squared_distance(p, samples[i].p) <= 0.25 * d * d && clear_of_constraints(u, c_.tol / 2))
          add_constraint(u, sides[i] < 0 ? -dist : dist);
        else
          retry.push_back(i);
      }
      todo.swap(retry);
    }
    c_.report.dropped_offsets += todo.size();
  }

  bool select(const Measurement& m, std::size_t centers, double min_spacing)
  {
    const double tol = c_.tol;
    const std::size_t N = centers;
    const std::size_t room = c_.options.max_centers() - N;
    const std::size_t budget = (std::min)(room, (std::max)(std::size_t(64), std::size_t(0.4 * double(N))));
    // New points of one batch are kept apart, so that one bulge does not take the whole batch: first
    // by half the current surface spacing, then (where errors cluster in few places) by half of that,
    // and so on down to the tolerance. Every constraint keeps min_spacing from the others but the
    // topology constraints (clear_of_constraints()).
    const double spacing = std::sqrt(c_.sampler->area() / double((std::max)(std::size_t(1), N / 2)));
    std::size_t added = add_topology_constraints(m, budget);
    std::vector<Surface_sample> offset_at;
    std::vector<int> offset_side;
    std::vector<char> taken(m.surface.size(), 0);
    for(double radius = (std::max)(tol, 0.5 * spacing);; radius /= 2) {
      radius = (std::max)(radius, tol);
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
        if(c.error <= Context::select_fraction * tol || added >= budget) break;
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
      if(added >= budget / 2 || radius <= tol) break;
    }
    const auto t_oracle = Clock::now();
    add_offsets(offset_at, offset_side);
    c_.report.seconds_oracle += Context::seconds_since(t_oracle);
    return !pending_points_.empty();
  }

  // The topology errors of a checked mesh as constraints, up to `budget`. They lie within the
  // tolerance of the input, in walls and gaps thinner than it, where other constraints may be nearer
  // than the tol/2 kept elsewhere: each keeps half its distance to the input (at least tol/16) from
  // every constraint, and a quarter tolerance from the others of its batch.
  std::size_t add_topology_constraints(const Measurement& m, std::size_t budget)
  {
    const double tol = c_.tol;
    std::size_t added = 0;
    Point_hash_grid batch(tol / 4);
    for(const auto& [p, d] : m.topology_errors) {
      if(added >= budget) break;
      const double apart = (std::min)(tol / 2, (std::max)(tol / 16, std::abs(d) / 2));
      if(constraints_grid_.has_point_within(p, apart) || topology_grid_.has_point_within(p, apart) || batch.has_point_within(p, tol / 4))
        continue;
      batch.insert(p);
      add_constraint(p, d, true);
      ++added;
    }
    return added;
  }

  Context& c_;
  Point_hash_grid constraints_grid_;
  Point_hash_grid topology_grid_;  // the topology constraints (add_topology_constraints())
  std::vector<Vec3> pending_points_;
  std::vector<double> pending_values_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CONSTRAINT_SELECTION_H
