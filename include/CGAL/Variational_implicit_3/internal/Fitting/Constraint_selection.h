// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which constraints the loop adds: the seed (well-spread surface points with offsets on both
// sides), then, after each measurement, the worst points it found — wrongly signed points and
// zero-set points with their exact signed distances, surface samples with value 0 (and an offset
// where |grad f| strays from 1), the topology check's probes — kept apart so that one bulge does
// not take a whole batch. Where a wall or gap is too thin for an offset, a surface point gets a
// pair of constraints close beside it instead, and a wall is made thicker by moving the point's
// sheet outward by up to a fraction of the tolerance (add_thin_pairs()). New constraints
// wait here until the solver takes them (take_pending()).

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
    : c_(context), constraints_grid_(context.tol / 2), topology_grid_(context.tol / 2), thin_grid_(context.tol / 4)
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
    std::vector<Surface_sample> both;
    std::vector<int> sides;
    std::vector<std::size_t> surface;
    for(const Surface_sample& s : seeds) {
      surface.insert(surface.end(), 2, pending_points_.size());
      add_constraint(s.p, 0.0);
      both.insert(both.end(), 2, s);
      sides.push_back(+1);
      sides.push_back(-1);
    }
    add_offsets(both, sides, surface, c_.options.max_centers());
  }

  /// Adds the worst points of `m` (a measurement of a function of `centers` centres) as constraints;
  /// false if none could be added.
  bool select(const Measurement& m, std::size_t centers)
  {
    if(select(m, centers, c_.tol / 2)) return true;
    // The interpolant can bulge beside the dense constraints of a thin part (the topology check's,
    // horse; thin pairs, two spheres half a tolerance apart), where the surface's constraints left
    // no room at tol/2: there, half of it.
    return (!topology_grid_.empty() || !thin_grid_.empty()) && select(m, centers, c_.tol / 4);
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
  // A constraint of value `value` (f's wanted value for the input as it is), moved with the sheets
  // of the thin part it lies in, if any (thickening_at()).
  void add_constraint(const Vec3& p, double value, bool topology = false)
  {
    pending_points_.push_back(p);
    pending_values_.push_back(value + thickening_at(p));
    (topology ? topology_grid_ : constraints_grid_).insert(p);
  }

  // No constraint within `spacing` of p (tol/2 unless the topology constraints crowd it, see
  // select()), nor a topology constraint or a thin pair's surface point within tol/16: they sit
  // closer together, in walls and gaps thinner than the tolerance, and must not keep the fit from
  // following the surface beside them (add_topology_constraints(), add_thin_pairs()).
  bool clear_of_constraints(const Vec3& p, double spacing) const
  {
    return !constraints_grid_.has_point_within(p, spacing) && !topology_grid_.has_point_within(p, c_.tol / 16) &&
           !thin_grid_.has_point_within(p, c_.tol / 16);
  }

  // What thickening adds to f's wanted value at p: that of the nearest thin pair's surface point
  // within half a tolerance (negative in a wall made thicker), else 0.
  double thickening_at(const Vec3& p) const
  {
    const std::size_t id = thin_grid_.closest_within(p, c_.tol / 2);
    return id == Point_hash_grid::none ? 0.0 : thin_values_[id];
  }

  // What thickening adds at a thin pair's surface point on `side` (-1: a wall behind it, +1: a gap
  // in front), where the part is about 3d thick (between 2d and 4d, add_thin_pairs()): a wall's
  // sheets move outward so that it would be twice the tolerance thick, each by at most half the
  // wall's thickness and `Fitting_options::thickening()` tolerances. Moving a sheet by s puts f's
  // zero s away from it, an error of s that the measurement counts as any other. Its distance is
  // first-order (|f| / |grad f|), and f flattens between two close zeros: with s up to half the
  // thickness it overstates s by about 1.5x at most (f a parabola across the wall). Gaps are not
  // widened: moved 0.4 tolerances apart across gaps a quarter tolerance wide (horse's hind legs),
  // their sheets measured 3.9 tolerances off, and the fit chased that error for 60 rounds.
  double thickening_value(double d, int side) const
  {
    if(side > 0) return 0;
    const double most = (std::min)(c_.options.thickening() * c_.tol, 1.5 * d);
    return -std::clamp((2 * c_.tol - 3 * d) / 2, 0.0, most);
  }

  // The offset point p + side * d * n of each sample in `todo`, its distance to the input, whether
  // it fits (on its side of the input, with its closest input point within d/2 of p: it comes near
  // no other sheet of the input) and whether it crossed to the input's other side.
  struct Offset
  {
    Vec3 u;
    double distance;
    bool fits;
    bool crossed;
  };
  std::vector<Offset> offsets_at(const std::vector<Surface_sample>& samples, const std::vector<int>& sides,
                                 const std::vector<std::size_t>& todo, double d) const
  {
    std::vector<Point_3> q;
    for(std::size_t i : todo) q.push_back(c_.user(add_scaled(samples[i].p, sides[i] * d, samples[i].n)));
    const auto closest = c_.oracle.closest_points(q);
    const auto inside = c_.oracle.are_inside(q);
    std::vector<Offset> out;
    for(std::size_t k = 0; k < todo.size(); ++k) {
      const std::size_t i = todo[k];
      const Vec3 u = c_.normalize(q[k]);
      const Vec3 p = c_.normalize(closest[k].first);
      const bool right_side = (inside[k] != 0) == (sides[i] < 0);
      out.push_back(Offset{u, std::sqrt(squared_distance(u, p)), right_side && squared_distance(p, samples[i].p) <= 0.25 * d * d,
                           !right_side});
    }
    return out;
  }

  // Off-surface constraints at p + side * delta * n (side = +1 outside, -1 inside) for every sample:
  // the value is the exact signed distance there; the offset is halved (up to three times) while the
  // offset point's closest surface point is not near p or its side is wrong. Where it never fits
  // and crossed the input's other sheet on the way, the input is thinner than that on this side: a
  // thin pair (add_thin_pairs()). Where it never fits without crossing, another sheet only comes
  // near: a crease's other face, or an inner wall of overlapping parts, which is no thin part (pairs
  // there pulled f towards 0 deep inside a union of two spheres). Those offsets, and those that fit
  // but lie too near other constraints, are dropped. `thin_only[i]` (if given) asks for the thin
  // pair alone: where an offset fits, sample i gets nothing. A pair takes two centres where an
  // offset took one, and a probe's none were counted: pairs stop where the constraints pending
  // would outgrow `room` (the centre cap less the centres solved).
  // `surface[i]`: where sample i's own constraint (value 0) waits in the pending list, for
  // thickening to move it.
  void add_offsets(const std::vector<Surface_sample>& samples, const std::vector<int>& sides,
                   const std::vector<std::size_t>& surface, std::size_t room, const std::vector<char>& thin_only = {})
  {
    std::vector<std::size_t> todo(samples.size());
    std::iota(todo.begin(), todo.end(), std::size_t(0));
    std::vector<char> fitted(samples.size(), 0), crossed(samples.size(), 0);
    double d = c_.delta;
    for(int round = 0; round < 4 && !todo.empty(); ++round, d /= 2) {
      const std::vector<Offset> offsets = offsets_at(samples, sides, todo, d);
      std::vector<std::size_t> retry;
      for(std::size_t k = 0; k < todo.size(); ++k) {
        const std::size_t i = todo[k];
        const Offset& o = offsets[k];
        if(o.fits) fitted[i] = 1;
        if(o.crossed) crossed[i] = 1;
        if(o.fits && !thin_only.empty() && thin_only[i]) continue;
        if(o.fits && clear_of_constraints(o.u, c_.tol / 2))
          add_constraint(o.u, sides[i] < 0 ? -o.distance : o.distance);
        else
          retry.push_back(i);
      }
      todo.swap(retry);
    }
    std::vector<std::size_t> thin, dropped;
    for(std::size_t i : todo) (!fitted[i] && crossed[i] ? thin : dropped).push_back(i);
    const std::vector<std::size_t> too_thin = add_thin_pairs(samples, sides, surface, std::move(thin), d, room);
    dropped.insert(dropped.end(), too_thin.begin(), too_thin.end());
    c_.report.dropped_offsets += std::count_if(dropped.begin(), dropped.end(), [&](std::size_t i) {
      return thin_only.empty() || !thin_only[i];  // a probe for a thin pair is no offset dropped
    });
  }

  // Samples whose offset on their side did not fit down to 2d (a wall or gap thinner than about
  // 4d there): the offset keeps halving until it fits, at d' (the part's half-thickness lies between
  // d' and 2d'), and the sample gets a pair of constraints on its normal at d' / 2 on both sides, valued
  // -d' / 2 and +d' / 2. A pair is a difference quotient of the gradient: in a model of a slab of
  // thickness t between columns of constraints s apart (benchmark/thin_wall_model.py --pairs), pairs
  // t/4 and t/8 from each sheet keep 51% and 66% of the wall's depth midway at t/s = 0.2, and 93%
  // and 96% at t/s = 1, where an offset outside each sheet and a midpoint keep 23% and 87%. Closer
  // pairs keep more (81% at t/32, near an exact normal constraint's 86%), but the system's
  // conditioning grows as a pair closes. So a pair stays at least tol/16 from its surface point:
  // on horse, pairs allowed down to tol/512 (at its needles' tips the wall's thickness goes to 0)
  // broke the dense solver's Cholesky factorization, whose LU fallback then took 14 s a round,
  // four times the fit. Pairs keep a quarter tolerance apart.
  // Thickening: a thin wall's sheets move apart (thickening_value(); the surface constraint and
  // the pair get the same added value, and so do later constraints near it, thickening_at()), so
  // that the wall the function must hold is thicker than the input's. Returns the samples too thin
  // for an offset of tol/8.
  std::vector<std::size_t> add_thin_pairs(const std::vector<Surface_sample>& samples, const std::vector<int>& sides,
                                          const std::vector<std::size_t>& surface, std::vector<std::size_t> todo,
                                          double d, std::size_t room)
  {
    for(; d >= c_.tol / 8 && !todo.empty(); d /= 2) {
      const std::vector<Offset> offsets = offsets_at(samples, sides, todo, d);
      std::vector<std::size_t> retry;
      for(std::size_t k = 0; k < todo.size(); ++k) {
        const std::size_t i = todo[k];
        if(!offsets[k].fits || pending_points_.size() + 2 > room) { retry.push_back(i); continue; }
        const Vec3& p = samples[i].p;
        const std::size_t near = thin_grid_.closest_within(p, c_.tol / 4);
        if(near != Point_hash_grid::none) {  // one pair a quarter tolerance: move with its sheet
          pending_values_[surface[i]] = thin_values_[near];
          continue;
        }
        // A sheet moves as one: a thin part's earlier pairs within half a tolerance decide.
        const std::size_t earlier = thin_grid_.closest_within(p, c_.tol / 2);
        const double moved = earlier != Point_hash_grid::none ? thin_values_[earlier] : thickening_value(d, sides[i]);
        const double e = d / 2;
        thin_grid_.insert(p, thin_values_.size());
        thin_values_.push_back(moved);
        pending_values_[surface[i]] = moved;
        pending_points_.push_back(add_scaled(p, e, samples[i].n));
        pending_values_.push_back(e + moved);
        pending_points_.push_back(add_scaled(p, -e, samples[i].n));
        pending_values_.push_back(-e + moved);
        ++c_.report.thin_pairs;
        record_thickening(p, moved);
      }
      todo.swap(retry);
    }
    return todo;
  }

  // The report's account of thickening: how many pairs moved their sheet, by how much at most, and
  // up to ten places at least 2% of the diagonal apart.
  void record_thickening(const Vec3& p, double value)
  {
    if(value == 0) return;
    Fitting_report& r = c_.report;
    ++r.thickened;
    r.max_thickening = (std::max)(r.max_thickening, std::abs(value));
    const std::array<double, 3> q = Context::to_array(c_.user(p));
    if(r.thickened_places.size() < 10 &&
       std::all_of(r.thickened_places.begin(), r.thickened_places.end(), [&](const std::array<double, 3>& o) { return c_.apart(o, q); }))
      r.thickened_places.push_back(q);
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
    std::vector<std::size_t> offset_surface;
    std::vector<char> offset_thin_only;
    auto ask_offset = [&](const Candidate& c, int side, bool thin_only) {  // c's surface constraint: the last pending
      offset_at.push_back(Surface_sample{c.p, c.n});
      offset_side.push_back(side);
      offset_surface.push_back(pending_points_.size() - 1);
      offset_thin_only.push_back(thin_only);
    };
    // Surface samples are ranked by their first-order distance, not by the bound that decides
    // whether the function passes (Fitting_measure): where f is flat the part is thin, and its
    // constraints there keep its walls whole while the fit goes on.
    std::vector<std::size_t> ranked(m.surface.size());
    std::iota(ranked.begin(), ranked.end(), std::size_t(0));
    std::stable_sort(ranked.begin(), ranked.end(), [&](std::size_t a, std::size_t b) { return m.surface[a].first_order > m.surface[b].first_order; });
    std::vector<char> taken(m.surface.size(), 0);
    for(double radius = (std::max)(tol, 0.5 * spacing);; radius /= 2) {
      radius = (std::max)(radius, tol);
      Point_hash_grid batch(radius);
      for(const Vec3& p : pending_points_) batch.insert(p);
      auto admissible = [&](const Vec3& p, double apart) {
        return clear_of_constraints(p, apart) && !batch.has_point_within(p, radius);
      };
      for(const auto& [p, d] : m.sign_errors) {  // wrongly signed volume points get their exact value
        if(added >= budget / 4) break;
        if(!admissible(p, min_spacing)) continue;
        batch.insert(p);
        add_constraint(p, d);
        ++added;
      }
      // Points whose exact signed distance is known become constraints with it, up to `cap` a list.
      auto add_exact = [&](const auto& points, std::size_t cap) {
        std::size_t taken_here = 0;
        for(const auto& e : points) {
          if(taken_here >= cap || added >= budget) break;
          if(!admissible(e.p, min_spacing)) continue;
          batch.insert(e.p);
          add_constraint(e.p, e.signed_distance);
          ++added;
          ++taken_here;
        }
      };
      add_exact(m.zero_set_errors, budget / 4);  // zero-set points far from the mesh
      add_exact(m.weak_nodes, budget / 8);       // plateaus of f near 0 away from the surface
      for(const std::size_t i : ranked) {
        const Candidate& c = m.surface[i];
        if(c.first_order <= Context::select_fraction * tol || added >= budget) break;
        // A sample beyond the tolerance, bound included, may come within half the spacing of a
        // constraint: a vertex of beast's, tol/4 to tol/2 from one, stayed at 1.12 tolerances for
        // 11 rounds, every round's worst, and kept the fit from converging.
        if(taken[i] || !admissible(c.p, c.error > tol ? min_spacing / 2 : min_spacing)) continue;
        taken[i] = 1;
        batch.insert(c.p);
        add_constraint(c.p, 0.0);
        ++added;
        const bool unit_gradient = c.gradient_norm >= 0.7 && c.gradient_norm <= 1.4;
        if(!unit_gradient && added < budget) {
          ask_offset(c, +1, false);
          ++added;
        }
        // A wall behind it or a gap in front of it too thin for an offset gets a thin pair.
        ask_offset(c, -1, true);
        if(unit_gradient) ask_offset(c, +1, true);  // else the offset above looks outward
      }
      if(added >= budget / 2 || radius <= tol) break;
    }
    const auto t_oracle = Clock::now();
    add_offsets(offset_at, offset_side, offset_surface, room, offset_thin_only);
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
  Point_hash_grid thin_grid_;      // the surface points given thin pairs (add_thin_pairs()), by index in thin_values_
  std::vector<double> thin_values_;  // what thickening adds at each of them
  std::vector<Vec3> pending_points_;
  std::vector<double> pending_values_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_CONSTRAINT_SELECTION_H
