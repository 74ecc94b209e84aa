// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What one measurement of a function says (Fitting_measure.h fills it, the zero-set check adds to
// it), and the stopping rules that read it: when a function passes, how functions compare, and when
// a fit that does not pass has stalled.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MEASUREMENT_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MEASUREMENT_H

#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Validation_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// A surface sample of a measurement: where, the input's normal, and f's distance to the zero set
/// there. `error` is what the fit is judged by: the first-order distance |f| / |grad f|, or, where
/// f is flat, a smaller bound found from a zero of f (zero_set_distance_bound()); `first_order`
/// ranks the samples for new constraints.
struct Candidate
{
  Vec3 p, n;
  double error = 0, gradient_norm = 0, first_order = 0;
};

struct Measurement
{
  std::vector<Candidate> surface;  // sorted by decreasing error
  std::vector<std::pair<Vec3, double>> sign_errors;  // point and its exact signed distance
  std::vector<std::pair<Vec3, double>> topology_errors;  // the same, beside a checked mesh of the wrong topology or input it misses
  std::vector<std::pair<Vec3, double>> missed_input;  // input samples a checked mesh misses, and their distance to it (decreasing)
  std::vector<std::pair<Vec3, double>> unfollowable_input;  // the same where the input has no solid to follow (Zero_set_check::measure_input())
  std::vector<std::array<double, 3>> topology_places;   // where that mesh's topology differs (user coordinates)
  std::optional<bool> topology_kept;  // the checked mesh's topology is the input's (where it has one)
  std::size_t grid_sign_errors = 0;  // the first of them, at the validation grid's nodes
  std::vector<Validation_grid::Disagreement> zero_set_errors;  // sorted by decreasing error
  std::vector<Validation_grid::Disagreement> weak_nodes;       // right sign, but barely (sorted)
  std::size_t barely_signed = 0;  // weak nodes that block convergence (see Fitting_measure)
  bool zero_set_measured = true;  // the validation grid and the zero set's points were (see Fitting_measure)
  bool mesh_checked = false;      // the zero set's mesh was measured (Zero_set_check)
  bool unchecked = false;         // it passed the samples, but no mesh check was left to confirm it
  bool mesher_failed = false;     // ... or the check's mesher found no surface
  double max_surface_error = 0, max_zero_set_error = 0;
  double max_input_to_mesh = 0;   // the input samples' largest distance to the checked mesh (Zero_set_check::measure_input())
  double max_error = 0, mean_error = 0;  // max_error: the larger of both directions
};

/// Within the tolerance both ways, with no sign errors and no barely signed node.
inline bool within_tolerance(const Measurement& m, double tol)
{
  return m.max_error <= tol && m.sign_errors.empty() && m.barely_signed == 0;
}
/// ... and confirmed, and of the input's topology where it has one.
inline bool passes(const Measurement& m, double tol)
{
  return within_tolerance(m, tol) && !m.unchecked && m.topology_kept != false;
}
/// Within the tolerance everywhere, but not of the input's topology.
inline bool only_topology_fails(const Measurement& m, double tol) { return m.topology_kept == false && within_tolerance(m, tol); }

/// The distance to the input of a measurement's farthest wrongly signed point (a fraction of the
/// diagonal; 0 if none): the function's solid differs from the input's that far from the input.
inline double farthest_sign_error(const Measurement& m)
{
  double d = 0;
  for(const auto& e : m.sign_errors) d = (std::max)(d, std::abs(e.second));
  return d;
}

/// Functions compare by how far they are from the input, in fractions of the diagonal: the larger
/// of their largest error and their farthest sign error. Counting sign errors above every distance,
/// as before, made a plate half a tolerance thick return a function whose samples lay 4.7% away
/// (16 sign errors) over one at 1.1% (19 sign errors): by distance the second is the nearer.
inline double score_of(double max_error, double farthest_sign_error)
{
  return (std::max)(max_error, farthest_sign_error);
}
inline double score_of(const Measurement& m) { return score_of(m.max_error, farthest_sign_error(m)); }

/// Where a measurement's largest error lies.
inline Vec3 worst_point(const Measurement& m)
{
  if(!m.zero_set_errors.empty() && m.max_zero_set_error > m.max_surface_error) return m.zero_set_errors.front().p;
  return m.surface.empty() ? Vec3{{0, 0, 0}} : m.surface.front().p;
}

/// Far from the tolerance and no longer getting closer while the centres keep growing: an input
/// this fit cannot follow (walls or gaps far thinner than the tolerance, a huge opening the zero set
/// must span). Going on to the caps would cost minutes of ever larger solves for nothing.
/// Or stuck at one spot: the worst error of the last iterations sat at the same place without
/// falling (a wall or gap thinner than the tolerance there: ogre's 0.05% walls held one spot at
/// 0.4% for forty iterations while the centres crept up). `worst_trail[i]`: where iteration i's
/// largest error lay.
inline bool stalled(const std::vector<Fitting_iteration>& its, const std::vector<Vec3>& worst_trail, double tol)
{
  const std::size_t window = 6;
  if(its.size() < window + 2 || its.back().max_error <= tol) return false;
  const std::size_t split = its.size() - window;
  double before = std::numeric_limits<double>::infinity(), recent = before;
  for(std::size_t i = 0; i < split; ++i) before = (std::min)(before, its[i].max_error);
  for(std::size_t i = split; i < its.size(); ++i) recent = (std::min)(recent, its[i].max_error);
  if(!(recent > 0.9 * before)) return false;
  if(its.back().max_error > 3 * tol && its.back().centers >= 2 * its[split - 1].centers) return true;
  bool one_spot = true;
  for(std::size_t i = split; i < its.size(); ++i)
    one_spot = one_spot && squared_distance(worst_trail[i], worst_trail.back()) <= 16 * tol * tol;
  return one_spot;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_MEASUREMENT_H
