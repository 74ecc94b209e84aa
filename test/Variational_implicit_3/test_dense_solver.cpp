// SPDX-License-Identifier: GPL-3.0-or-later
// The dense solver on its own: growing the factorization batch by batch gives the answer of a
// single solve; a raised cancel flag stops an extension, which the next solve finishes; coincident
// points fall back to LU; the side conditions hold; refinement stops at the caller's target.
#include "interpolant_test_data.h"

#include <CGAL/Variational_implicit_3/internal/Interpolant/Dense_cubic_rbf_solver.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

using CGAL::Variational_implicit_3::internal::Dense_cubic_rbf_solver;
namespace VI = CGAL::Variational_implicit_3;

namespace {

void add(Dense_cubic_rbf_solver& s, const varimp_test::Constraints& c, std::size_t begin, std::size_t end)
{
  std::vector<std::array<double, 3>> p;
  std::vector<double> h;
  for(std::size_t i = begin; i < end; ++i) {
    p.push_back({{c.points[i].x(), c.points[i].y(), c.points[i].z()}});
    h.push_back(c.values[i]);
  }
  s.add_constraints(p, h);
}

// One solve of all of `c`'s constraints: the answer a factor grown in steps must give.
Dense_cubic_rbf_solver solved_at_once(const varimp_test::Constraints& c)
{
  Dense_cubic_rbf_solver s;
  add(s, c, 0, c.points.size());
  s.solve();
  return s;
}

// `s` has `reference`'s weights, to 1e-7 of their largest.
void expect_same_weights(const Dense_cubic_rbf_solver& s, const Dense_cubic_rbf_solver& reference)
{
  const double wmax = varimp_test::max_abs(reference.weights());
  ASSERT_EQ(s.weights().size(), reference.weights().size());
  for(std::size_t i = 0; i < s.weights().size(); ++i) EXPECT_NEAR(s.weights()[i], reference.weights()[i], 1e-7 * wmax);
}

} // namespace

TEST(DenseSolver, IncrementalBatchesGiveTheSingleSolveAnswer)
{
  const varimp_test::Constraints c = varimp_test::smooth_function_samples(1500, 1.0, {{0, 0, 0}}, 9);
  const Dense_cubic_rbf_solver once = solved_at_once(c);

  Dense_cubic_rbf_solver grown;
  const std::size_t cuts[] = {0, 100, 130, 600, 601, 1500};
  for(int k = 0; k + 1 < 6; ++k) {
    add(grown, c, cuts[k], cuts[k + 1]);
    grown.solve();
    EXPECT_EQ(grown.weights().size(), cuts[k + 1]);
    EXPECT_LT(grown.statistics().max_residual, 1e-11);
    EXPECT_FALSE(grown.statistics().lu_fallback);
  }
  expect_same_weights(grown, once);
  for(int k = 0; k < 4; ++k) EXPECT_NEAR(grown.polynomial()[k], once.polynomial()[k], 1e-9);
}

// The factor's extension polls the cancel flag between its blocks (a stop would otherwise wait for
// the whole extension: seconds at 10,000 constraints); the factor stays as the last finished solve
// left it, so the next solve gives the uninterrupted answer.
TEST(DenseSolver, ACancelledExtensionStopsAndTheNextSolveFinishesIt)
{
  const varimp_test::Constraints c = varimp_test::smooth_function_samples(2000, 1.0, {{0, 0, 0}}, 5);

  Dense_cubic_rbf_solver stopped;
  std::atomic<bool> cancel(false);
  stopped.set_cancel_flag(&cancel);
  add(stopped, c, 0, 500);
  stopped.solve();
  add(stopped, c, 500, c.points.size());  // 1,500 new rows: several blocks
  cancel = true;
  EXPECT_THROW(stopped.solve(), VI::Interrupted_error);
  cancel = false;
  stopped.solve();
  EXPECT_LT(stopped.statistics().max_residual, 1e-11);
  expect_same_weights(stopped, solved_at_once(c));
}

// The weights are orthogonal to linear polynomials: sum w = 0 and sum w x = 0 (what makes the
// function grow only linearly far away).
TEST(DenseSolver, SideConditionsHold)
{
  const varimp_test::Constraints c = varimp_test::smooth_function_samples(800, 1.0, {{0, 0, 0}}, 4);
  Dense_cubic_rbf_solver s;
  add(s, c, 0, c.points.size());
  s.solve();
  double sw = 0, sx = 0, sy = 0, sz = 0, wabs = 0;
  for(std::size_t i = 0; i < s.size(); ++i) {
    sw += s.weights()[i];
    sx += s.weights()[i] * s.x()[i];
    sy += s.weights()[i] * s.y()[i];
    sz += s.weights()[i] * s.z()[i];
    wabs += std::abs(s.weights()[i]);
  }
  EXPECT_LT(std::abs(sw), 1e-12 * wabs);
  EXPECT_LT(std::abs(sx), 1e-12 * wabs);
  EXPECT_LT(std::abs(sy), 1e-12 * wabs);
  EXPECT_LT(std::abs(sz), 1e-12 * wabs);
}

// Refinement stops once the residual reaches the target: not at all for a target the first solve
// meets, part of the way for one between the first and the fully refined residual. Offsets a
// thousandth of the radius from the surface points make the factor lose digits, so that
// refinement has something to do.
TEST(DenseSolver, RefinementStopsAtTheResidualTarget)
{
  const varimp_test::Constraints c = varimp_test::sphere_signed_distance(600, 0.4, 4e-4);
  auto solved = [&](double target) {
    Dense_cubic_rbf_solver s;
    s.set_residual_target(target);
    add(s, c, 0, c.points.size());
    s.solve();
    return s.statistics();
  };
  const Dense_cubic_rbf_solver::Statistics full = solved(0), none = solved(1.0);
  ASSERT_GE(full.refinement_steps, 1u) << "this system needs no refinement: the test says nothing";
  EXPECT_EQ(none.refinement_steps, 0u);
  EXPECT_GT(none.max_residual, full.max_residual);
  const double between = std::sqrt(none.max_residual * full.max_residual);
  const Dense_cubic_rbf_solver::Statistics part = solved(between);
  EXPECT_GE(part.refinement_steps, 1u);
  EXPECT_LE(part.refinement_steps, full.refinement_steps);
  EXPECT_LE(part.max_residual, between);
}

// Two points a rounding error apart make the reduced matrix numerically singular for Cholesky; the
// solver must still interpolate (through LU) rather than return garbage.
TEST(DenseSolver, NearlyCoincidentPointsStillInterpolate)
{
  varimp_test::Constraints c = varimp_test::smooth_function_samples(300, 1.0, {{0, 0, 0}}, 2);
  for(int i = 0; i < 3; ++i) {
    const auto& p = c.points[10 + i];
    c.points.emplace_back(p.x() + 1e-15, p.y(), p.z());
    c.values.push_back(c.values[10 + i]);
  }
  Dense_cubic_rbf_solver s;
  add(s, c, 0, c.points.size());
  s.solve();
  EXPECT_LT(s.statistics().max_residual, 1e-9 * varimp_test::max_abs(c.values));
}

TEST(DenseSolver, RefusesDegenerateSets)
{
  Dense_cubic_rbf_solver few;
  few.add_constraints({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, {0, 0, 0});
  EXPECT_THROW(few.solve(), VI::Invalid_input_error);
  Dense_cubic_rbf_solver flat;
  std::vector<std::array<double, 3>> p;
  for(int i = 0; i < 10; ++i) p.push_back({{double(i % 3), double(i / 3), 2.0}});
  flat.add_constraints(p, std::vector<double>(10, 1.0));
  EXPECT_THROW(flat.solve(), VI::Invalid_input_error);
}
