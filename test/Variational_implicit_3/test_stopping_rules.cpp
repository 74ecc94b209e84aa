// SPDX-License-Identifier: GPL-3.0-or-later
// The fitting loop's stopping rules (internal/Fitting/Measurement.h) on measurements and iteration
// histories made by hand: when a function passes, how functions compare, where the worst error is,
// and when a fit that does not pass has stalled; and the bound on a sample's distance to the zero
// set where f is flat (internal/Fitting/zero_set_distance.h).
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/zero_set_distance.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Measurement;
using VI::internal::Vec3;

namespace {

const double tol = 1e-3;

Measurement within()
{
  Measurement m;
  m.max_error = m.max_surface_error = 0.9 * tol;
  return m;
}

// An iteration history: the largest errors, centres and the places of the worst errors given.
struct History
{
  std::vector<VI::Fitting_iteration> its;
  std::vector<Vec3> trail;
  void add(double max_error, std::size_t centers, Vec3 worst)
  {
    VI::Fitting_iteration it;
    it.iteration = its.size() + 1;
    it.max_error = max_error;
    it.centers = centers;
    its.push_back(it);
    trail.push_back(worst);
  }
};

} // namespace

TEST(StoppingRules, AFunctionPassesOnlyWithinTheToleranceConfirmedAndOfTheInputsTopology)
{
  EXPECT_TRUE(VI::internal::passes(within(), tol));
  Measurement far = within();
  far.max_error = 1.1 * tol;
  EXPECT_FALSE(VI::internal::passes(far, tol));
  Measurement signs = within();
  signs.sign_errors.emplace_back(Vec3{{0, 0, 0}}, 0.01);
  EXPECT_FALSE(VI::internal::passes(signs, tol));
  Measurement weak = within();
  weak.barely_signed = 1;
  EXPECT_FALSE(VI::internal::passes(weak, tol));
  Measurement unchecked = within();
  unchecked.unchecked = true;
  EXPECT_FALSE(VI::internal::passes(unchecked, tol));
  EXPECT_TRUE(VI::internal::within_tolerance(unchecked, tol));

  Measurement handle = within();
  handle.topology_kept = false;
  EXPECT_FALSE(VI::internal::passes(handle, tol));
  EXPECT_TRUE(VI::internal::only_topology_fails(handle, tol));
  Measurement kept = within();
  kept.topology_kept = true;
  EXPECT_TRUE(VI::internal::passes(kept, tol));
  EXPECT_FALSE(VI::internal::only_topology_fails(kept, tol));
  handle.max_error = 2 * tol;  // a wrong topology and a distance beyond the tolerance: not only topology
  EXPECT_FALSE(VI::internal::only_topology_fails(handle, tol));
}

TEST(StoppingRules, FunctionsCompareByTheirDistanceToTheInput)
{
  Measurement near, far;
  near.max_error = far.max_error = 2 * tol;
  EXPECT_EQ(VI::internal::score_of(near), 2 * tol);
  // Wrongly signed points count by how far from the input they lie, not by their number.
  for(int i = 0; i < 19; ++i) near.sign_errors.push_back({{{0, 0, 0}}, i % 2 ? 1.5 * tol : -1.5 * tol});
  far.sign_errors.push_back({{{0, 0, 0}}, -40 * tol});
  EXPECT_EQ(VI::internal::score_of(near), 2 * tol);
  EXPECT_EQ(VI::internal::score_of(far), 40 * tol);
  EXPECT_LT(VI::internal::score_of(near), VI::internal::score_of(far));
  near.max_error = tol;  // the sign errors are now the farther error
  EXPECT_EQ(VI::internal::score_of(near), 1.5 * tol);
  EXPECT_LT(VI::internal::score_of(0.4, 0), VI::internal::score_of(0.5, 0));
}

TEST(StoppingRules, TheWorstPointIsWhereTheLargerErrorOfBothDirectionsLies)
{
  Measurement m;
  EXPECT_EQ(VI::internal::worst_point(m), (Vec3{{0, 0, 0}}));
  m.surface.push_back(VI::internal::Candidate{{{0.1, 0, 0}}, {{0, 0, 1}}, 2 * tol, 1});
  m.max_surface_error = 2 * tol;
  EXPECT_EQ(VI::internal::worst_point(m), (Vec3{{0.1, 0, 0}}));
  m.zero_set_errors.push_back({{{0, 0.2, 0}}, 3 * tol, 3 * tol});
  m.max_zero_set_error = 3 * tol;
  EXPECT_EQ(VI::internal::worst_point(m), (Vec3{{0, 0.2, 0}}));
  m.max_zero_set_error = tol;  // the surface's error is the larger again
  EXPECT_EQ(VI::internal::worst_point(m), (Vec3{{0.1, 0, 0}}));
}

TEST(StoppingRules, AFitStallsFarFromTheToleranceWhileItsCentresDouble)
{
  History h;
  for(std::size_t i = 0; i < 7; ++i) h.add(0.01, 1000 * (i + 1), Vec3{{0.1 * double(i), 0, 0}});
  EXPECT_FALSE(VI::internal::stalled(h.its, h.trail, tol));  // too few iterations to judge
  h.add(0.01, 8000, Vec3{{0.8, 0, 0}});
  EXPECT_TRUE(VI::internal::stalled(h.its, h.trail, tol));  // 10x the tolerance, no gain, centres 1,000 -> 8,000

  History improving;
  for(std::size_t i = 0; i < 8; ++i) improving.add(0.01 * std::pow(0.8, double(i)), 1000 * (i + 1), Vec3{{0.1 * double(i), 0, 0}});
  EXPECT_FALSE(VI::internal::stalled(improving.its, improving.trail, tol));  // still gaining more than 10%

  History few_centres;  // no gain, but the centres did not double and the worst errors move about
  for(std::size_t i = 0; i < 8; ++i) few_centres.add(0.01, 1000 + 10 * i, Vec3{{0.1 * double(i), 0, 0}});
  EXPECT_FALSE(VI::internal::stalled(few_centres.its, few_centres.trail, tol));
}

TEST(StoppingRules, AFitStallsWhenItsWorstErrorSitsAtOneSpot)
{
  History spot, moving;
  for(std::size_t i = 0; i < 8; ++i) {
    spot.add(2 * tol, 1000 + 10 * i, Vec3{{0.3 + 1e-4 * double(i), 0, 0}});  // within 4 tolerances of the last
    moving.add(2 * tol, 1000 + 10 * i, Vec3{{0.3 + 0.01 * double(i), 0, 0}});
  }
  EXPECT_TRUE(VI::internal::stalled(spot.its, spot.trail, tol));
  EXPECT_FALSE(VI::internal::stalled(moving.its, moving.trail, tol));
  spot.add(0.9 * tol, 1080, Vec3{{0.3, 0, 0}});  // within the tolerance: never stalled
  EXPECT_FALSE(VI::internal::stalled(spot.its, spot.trail, tol));
}

namespace {

// f = k (rho - r1)(rho - r2), rho = |x|: a shell between two close spheres, flat between them; its
// gradient at the zeros is k (r2 - r1).
struct Shell
{
  double r1, r2, k;
  double value(const Vec3& x) const
  {
    const double rho = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return k * (rho - r1) * (rho - r2);
  }
  VI::internal::Value_and_gradient operator()(const Vec3& x) const
  {
    const double rho = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), d = k * (2 * rho - r1 - r2) / rho;
    return {value(x), d * x[0], d * x[1], d * x[2]};
  }
};

} // namespace

// On the unit sphere, with f's zeros at 0.98 and 1.01, the first-order distance |f| / |grad f| is
// 0.02, twice the true 0.01: the bound finds the zero at 1.01, along the gradient and the normal
// alike, and is never below the true distance; beyond its reach it bounds nothing, nor where f
// barely crosses zero (a shell whose gradient there is below the crossing gradient asked).
TEST(ZeroSetDistance, BoundsTheDistanceWhereTheFirstOrderOverstates)
{
  const Shell f{0.98, 1.01, 20};  // |grad f| = 0.6 at the zeros, 0.2 at p
  const Vec3 p{{0.6, 0.8, 0}}, n{{0.6, 0.8, 0}};
  const VI::internal::Value_and_gradient g = f(p);
  const double first_order = std::abs(g.value) / g.gradient_norm();
  EXPECT_NEAR(first_order, 0.02, 1e-9);
  const double precision = 1e-4;
  const double bound = VI::internal::zero_set_distance_bound(f, p, n, first_order, precision, 0.3);
  EXPECT_GE(bound, 0.01);
  EXPECT_LE(bound, 0.01 + precision);
  // A point inside the shell, 0.005 below its outer zero.
  const Vec3 q{{0, 0, 1.005}};
  EXPECT_LT(f.value(q), 0);
  EXPECT_LE(VI::internal::zero_set_distance_bound(f, q, Vec3{{0, 0, 1}}, 0.02, precision, 0.3), 0.005 + precision);
  EXPECT_TRUE(std::isinf(VI::internal::zero_set_distance_bound(f, p, n, 0.005, precision, 0.3)));
  // The same shell with f 20 times flatter: |grad f| = 0.03 at its zeros.
  const Shell flatter{0.98, 1.01, 1};
  EXPECT_TRUE(std::isinf(VI::internal::zero_set_distance_bound(flatter, p, n, first_order, precision, 0.3)));
  EXPECT_LE(VI::internal::zero_set_distance_bound(flatter, p, n, first_order, precision, 0.01), 0.01 + precision);
  // A point of the zero set's segment, to the precision asked.
  const Vec3 z = VI::internal::bisect(f, Vec3{{0, 0, 1}}, Vec3{{0, 0, 1.02}}, precision);
  EXPECT_NEAR(z[2], 1.01, precision);
}
