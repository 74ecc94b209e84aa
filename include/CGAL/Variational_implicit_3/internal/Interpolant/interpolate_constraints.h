// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// From scattered constraints (points with values, user coordinates) to the data of the interpolating
// cubic RBF function: validation, merging of duplicates and near-duplicates, normalization, the
// solve, and the bounding sphere and inner point the meshers need.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_INTERPOLATE_CONSTRAINTS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_INTERPOLATE_CONSTRAINTS_H

#include <CGAL/Variational_implicit_3/Cubic_rbf_model.h>
#include <CGAL/Variational_implicit_3/Interpolation_report.h>
#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/Point_hash_grid.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

/// Throws Invalid_input_error unless `m` is a usable model.
inline void check_model(const Cubic_rbf_model& m)
{
  const std::size_t n = m.weights.size();
  if(m.cx.size() != n || m.cy.size() != n || m.cz.size() != n)
    throw Invalid_input_error("model: the centre and weight arrays differ in size");
  auto finite = [](const auto& range) {
    return std::all_of(std::begin(range), std::end(range), [](double v) { return std::isfinite(v); });
  };
  if(!finite(m.cx) || !finite(m.cy) || !finite(m.cz) || !finite(m.weights) || !finite(m.polynomial) ||
     !finite(m.origin) || !finite(m.bounding_sphere) || !std::isfinite(m.tolerance))
    throw Invalid_input_error("model: a number is not finite");
  for(const auto& p : m.inner_points)
    if(!finite(p)) throw Invalid_input_error("model: an inner point is not finite");
  if(!(m.scale > 0)) throw Invalid_input_error("model: the scale must be positive");
  if(!(m.bounding_sphere[3] > 0)) throw Invalid_input_error("model: the bounding sphere radius must be positive");
}

/// The normalized value g(u) of a model (no scaling back to user units).
inline double normalized_value(const Cubic_rbf_model& m, double ux, double uy, double uz)
{
  const Cubic_centers_view view{m.cx.data(), m.cy.data(), m.cz.data(), m.weights.data(), m.size()};
  const auto& c = m.polynomial;
  return cubic_sum(view, ux, uy, uz) + c[0] + c[1] * ux + c[2] * uy + c[3] * uz;
}

/// Bounding box centre and diagonal of points.
inline std::pair<std::array<double, 3>, double> box_centre_and_diagonal(const std::vector<std::array<double, 3>>& p)
{
  std::array<double, 3> lo = p.front(), hi = p.front();
  for(const auto& q : p)
    for(int k = 0; k < 3; ++k) {
      lo[k] = (std::min)(lo[k], q[k]);
      hi[k] = (std::max)(hi[k], q[k]);
    }
  const double d = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                             (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return {{{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}}, d};
}

/// Stores in `m.inner_points` one point where the function is negative, if one is found: the
/// constraint with the lowest value, else the lowest of a grid over the box [-1/2, 1/2]^3.
inline void find_inner_point(Cubic_rbf_model& m, const std::vector<std::array<double, 3>>& normalized_points,
                             const std::vector<double>& normalized_values)
{
  m.inner_points.clear();
  std::array<double, 3> best{{0, 0, 0}};
  double best_value = std::numeric_limits<double>::infinity();
  for(std::size_t i = 0; i < normalized_points.size(); ++i)
    if(normalized_values[i] < best_value) {
      best_value = normalized_values[i];
      best = normalized_points[i];
    }
  if(!(best_value < 0) || !(normalized_value(m, best[0], best[1], best[2]) < 0)) {
    best_value = std::numeric_limits<double>::infinity();
    const int g = 16;
    for(int i = 0; i < g; ++i)
      for(int j = 0; j < g; ++j)
        for(int k = 0; k < g; ++k) {
          const std::array<double, 3> u{{(i + 0.5) / g - 0.5, (j + 0.5) / g - 0.5, (k + 0.5) / g - 0.5}};
          const double v = normalized_value(m, u[0], u[1], u[2]);
          if(v < best_value) { best_value = v; best = u; }
        }
  }
  if(best_value < 0)
    m.inner_points.push_back({{m.origin[0] + m.scale * best[0], m.origin[1] + m.scale * best[1],
                               m.origin[2] + m.scale * best[2]}});
}

/// Constraints closer than this (a fraction of the bounding box's diagonal) are merged. Two points
/// at distance d make the system's condition number grow as 1/d^2: measured on 1,500 smooth samples
/// with 215 copies moved by d (both solvers, residual goal 5e-8 of the diagonal), d = 5e-6 still
/// reached 6e-8, d = 1e-6 stopped at 4e-7 (iterative) and 8e-7 (dense), and below 5e-7 the iterative
/// solver made no progress at all while the dense one needed LU. No mesher resolves 1e-5 of the
/// diagonal, and the fitting loop keeps its constraints half its tolerance apart.
constexpr double near_duplicate_distance = 1e-5;

/// Constraints with near-duplicates merged: each point within near_duplicate_distance of an earlier
/// kept one joins the closest such (greedily, in order: kept points end up at least that far apart),
/// and a kept point takes the mean of its group's values.
struct Merged_constraints
{
  std::vector<std::array<double, 3>> points;  ///< the kept points
  std::vector<double> values;                 ///< their groups' mean values
  std::vector<std::size_t> count;             ///< their groups' sizes
  std::vector<std::size_t> group;             ///< for each given point, the kept point it joined
};

inline Merged_constraints merge_near_duplicates(const std::vector<std::array<double, 3>>& p, const std::vector<double>& h)
{
  Merged_constraints out;
  Point_hash_grid grid(near_duplicate_distance);
  out.group.resize(p.size());
  for(std::size_t i = 0; i < p.size(); ++i) {
    std::size_t k = grid.closest_within(p[i], near_duplicate_distance);
    if(k == Point_hash_grid::none) {
      k = out.points.size();
      grid.insert(p[i], k);
      out.points.push_back(p[i]);
      out.values.push_back(0.0);
      out.count.push_back(0);
    }
    out.values[k] += h[i];
    ++out.count[k];
    out.group[i] = k;
  }
  for(std::size_t k = 0; k < out.values.size(); ++k) out.values[k] /= double(out.count[k]);
  return out;
}

/// Interpolates `values` at `points` (user coordinates).
inline Cubic_rbf_model interpolate_constraints(const std::vector<std::array<double, 3>>& points,
                                               const std::vector<double>& values, Interpolation_report* report)
{
  if(points.size() != values.size())
    throw Invalid_input_error(std::to_string(points.size()) + " points but " + std::to_string(values.size()) + " values");
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!std::isfinite(points[i][0]) || !std::isfinite(points[i][1]) || !std::isfinite(points[i][2]) ||
       !std::isfinite(values[i]))
      throw Invalid_input_error("constraint " + std::to_string(i + 1) + " has a non-finite number");

  // Exact duplicates: merged when their values agree, refused when they contradict.
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return points[a] < points[b]; });
  std::vector<std::size_t> keep;
  for(std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    if(!keep.empty() && points[keep.back()] == points[i]) {
      if(values[keep.back()] != values[i]) {
        std::ostringstream os;
        os.precision(17);
        os << "point (" << points[i][0] << ", " << points[i][1] << ", " << points[i][2]
           << ") is given twice with different values (" << values[keep.back()] << " and " << values[i] << ")";
        throw Invalid_input_error(os.str());
      }
      continue;
    }
    keep.push_back(i);
  }
  std::sort(keep.begin(), keep.end());  // the input's order, for reproducible output
  if(keep.size() < 4)
    throw Invalid_input_error("at least 4 distinct points are needed, got " + std::to_string(keep.size()));

  std::vector<std::array<double, 3>> p;
  p.reserve(keep.size());
  for(std::size_t i : keep) p.push_back(points[i]);
  Cubic_rbf_model m;
  const auto [origin, diagonal] = box_centre_and_diagonal(p);
  m.origin = origin;
  m.scale = diagonal;
  std::vector<double> h;
  h.reserve(keep.size());
  for(auto& q : p)
    for(int k = 0; k < 3; ++k) q[k] = (q[k] - origin[k]) / diagonal;
  for(std::size_t i : keep) h.push_back(values[i] / diagonal);
  const Merged_constraints kept = merge_near_duplicates(p, h);
  if(kept.points.size() < 4) {
    std::ostringstream os;
    os << "at least 4 points farther apart than " << near_duplicate_distance
       << " of their bounding box's diagonal are needed, got " << kept.points.size();
    throw Invalid_input_error(os.str());
  }

  Cubic_rbf_solver solver;
  solver.add_constraints(kept.points, kept.values);
  solver.solve();
  m.cx = solver.x();
  m.cy = solver.y();
  m.cz = solver.z();
  m.weights = solver.weights();
  m.polynomial = solver.polynomial();
  // The meshers' sphere: the box's circumsphere with a margin, so the zero set near the box fits.
  m.bounding_sphere = {{origin[0], origin[1], origin[2], 0.55 * diagonal}};
  find_inner_point(m, kept.points, kept.values);

  if(report) {
    report->input_points = points.size();
    report->merged_duplicates = points.size() - keep.size();
    report->merged_near_duplicates = keep.size() - kept.points.size();
    report->centers = m.size();
    // The solver's residual is against the groups' mean values: the members of merged groups are
    // checked directly against their own (such groups are rare; each check is one sum over the centres).
    double residual = solver.max_residual();
    for(std::size_t i = 0; i < p.size(); ++i)
      if(kept.count[kept.group[i]] > 1)
        residual = (std::max)(residual, std::abs(h[i] - normalized_value(m, p[i][0], p[i][1], p[i][2])));
    report->max_residual = residual * diagonal;
    report->refinement_steps = solver.refinement_steps();
    report->solver_iterations = solver.iterations();
    report->lu_fallback = solver.lu_fallback();
  }
  return m;
}

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_INTERPOLATE_CONSTRAINTS_H
