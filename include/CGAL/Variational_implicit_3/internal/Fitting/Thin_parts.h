// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The input's parts thinner than the tolerance, for the topology check (Zero_set_check.h): where the
// input's other sheet lies, facing, within a tolerance along the normal (inward: a wall; outward: a
// gap). A fit that merges two parts across such a gap or opens such a wall is wrong at the midpoint
// between the sheets, and its mesh has no vertex there to probe from, so the midpoints themselves
// are probed.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_THIN_PARTS_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_THIN_PARTS_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

template <class Oracle>
class Thin_parts
{
  typedef Fitting_context<Oracle> Context;
  typedef typename Oracle::Point_3 Point_3;
  typedef typename Context::Clock Clock;

public:
  explicit Thin_parts(const Context& context) : c_(context) {}

  /// The midpoints of the input's thin parts where f's sign is not the oracle's: into
  /// `m.topology_errors` with their exact signed distances, and into `found` (user coordinates).
  /// The midpoints are found at the first call.
  void probe(const Current_function& f, Measurement& m, std::vector<Fitting_error_location>& found)
  {
    if(!found_) {
      const auto t_oracle = Clock::now();
      find();
      c_.report.seconds_oracle += Context::seconds_since(t_oracle);
    }
    std::vector<double> fv(midpoints_.size());
    parallel_for_ranges(fv.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t k = b; k < e; ++k) fv[k] = f.value(midpoints_[k].first);
    });
    for(std::size_t k = 0; k < fv.size(); ++k) {
      const auto& [p, d] = midpoints_[k];
      if((fv[k] < 0) == (d < 0)) continue;
      m.topology_errors.emplace_back(p, d);
      found.push_back(Fitting_error_location{Context::to_array(c_.user(p)), std::abs(d)});
    }
  }

private:
  // 100,000 random surface samples find the thin triangles; each is then sampled about every
  // tolerance (a merged patch can be a few tolerances wide), at most 200,000 in all, and the
  // midpoints found there are kept.
  void find()
  {
    found_ = true;
    std::mt19937_64 rng(c_.options.seed() + 1);  // the fit's own draws stay as they were
    std::vector<std::size_t> thin_triangles;
    midpoints_of(c_.sampler->random_samples(100000, rng), &thin_triangles);
    std::sort(thin_triangles.begin(), thin_triangles.end());
    thin_triangles.erase(std::unique(thin_triangles.begin(), thin_triangles.end()), thin_triangles.end());
    const std::vector<Surface_sample> dense = c_.sampler->samples_on(thin_triangles, c_.tol, 200000, rng);
    midpoints_of(dense, nullptr);
  }

  // The midpoints between `samples` and the input's facing sheet within tol into midpoints_ with
  // their exact signed distances; the triangles of the samples that have one into `triangles`, if
  // not null.
  void midpoints_of(const std::vector<Surface_sample>& samples, std::vector<std::size_t>* triangles)
  {
    static constexpr std::array<double, 4> steps{{-0.5, -1.0, 0.5, 1.0}};  // tolerances along the outward normal
    std::vector<Point_3> q;
    q.reserve(steps.size() * samples.size());
    for(const Surface_sample& x : samples)
      for(double s : steps) q.push_back(c_.user(add_scaled(x.p, s * c_.tol, x.n)));
    const auto inside = c_.oracle.are_inside(q);
    const auto other = c_.oracle.closest_points(q);
    std::vector<Vec3> mid;
    for(std::size_t i = 0; i < samples.size(); ++i)
      for(std::size_t side = 0; side < 2; ++side)
        for(std::size_t j = steps.size() * i + 2 * side; j < steps.size() * i + 2 * side + 2; ++j) {
          if((inside[j] != 0) == (side == 0)) continue;  // still on this side of the sheet
          if(dot(c_.sampler->normal(other[j].second), samples[i].n) < -0.5) {
            const Vec3 o = c_.normalize(other[j].first);
            mid.push_back({{(samples[i].p[0] + o[0]) / 2, (samples[i].p[1] + o[1]) / 2, (samples[i].p[2] + o[2]) / 2}});
            if(triangles) triangles->push_back(samples[i].triangle);
          }
          break;
        }
    const auto answers = c_.oracle.queries(c_.user(mid));
    for(std::size_t k = 0; k < mid.size(); ++k) {
      const auto& a = answers[k];
      if(Oracle::is_ambiguous(a.oriented_winding_number) || c_.near_rim(mid[k])) continue;
      const double d = CGAL::to_double(a.distance) / c_.diagonal;
      midpoints_.emplace_back(mid[k], a.inside ? -d : d);
    }
  }

  const Context& c_;
  bool found_ = false;
  std::vector<std::pair<Vec3, double>> midpoints_;  // and their exact signed distances
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_THIN_PARTS_H
