// SPDX-License-Identifier: GPL-3.0-or-later
// The fitting loop's stopping rules (internal/Fitting/Measurement.h) on measurements and iteration
// histories made by hand: when a function passes, how functions compare, where the worst error is,
// and when a fit that does not pass has stalled.
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>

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
