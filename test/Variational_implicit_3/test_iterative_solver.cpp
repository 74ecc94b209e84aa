// SPDX-License-Identifier: GPL-3.0-or-later
// The iterative solver against the dense one: the same function on random, fitted-like, clustered and
// unevenly spaced systems; warm starts give the cold answer; answers do not depend on the number of
// threads; the switch from dense to iterative in Cubic_rbf_solver; memory grows linearly.
#include "interpolant_test_data.h"

#include <CGAL/Variational_implicit_3/exceptions.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Packed_symmetric_matrix.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/symmetric_cubic_product.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#include <atomic>
#include <random>

namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Cubic_rbf_solver;
using VI::internal::Dense_cubic_rbf_solver;
using VI::internal::Iterative_cubic_rbf_solver;

namespace {

typedef std::vector<std::array<double, 3>> Points;

// Small subdomains, so that a few thousand points already make dozens of them and a coarse level
// that holds a fraction of the points: the regime of a large solve.
Iterative_cubic_rbf_solver::Parameters small_subdomains()
{
  Iterative_cubic_rbf_solver::Parameters p;
  p.core_size = 64;
  p.subdomain_size = 128;
  p.coarse_size = 300;
  return p;
}

void to_arrays(const varimp_test::Constraints& c, Points& p, std::vector<double>& h)
{
  for(std::size_t i = 0; i < c.points.size(); ++i) {
    p.push_back({{c.points[i].x(), c.points[i].y(), c.points[i].z()}});
    h.push_back(c.values[i]);
  }
}

template <class Solver>
double value(const Solver& s, const std::array<double, 3>& q)
{
  const VI::internal::Cubic_centers_view v{s.x().data(), s.y().data(), s.z().data(), s.weights().data(), s.size()};
  const auto& c = s.polynomial();
  return VI::internal::cubic_sum(v, q[0], q[1], q[2]) + c[0] + c[1] * q[0] + c[2] * q[1] + c[3] * q[2];
}

// max |f_a - f_b| over random points of the box [lo, hi]^3.
template <class A, class B>
double max_difference(const A& a, const B& b, double lo, double hi)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(lo, hi);
  double m = 0;
  for(int k = 0; k < 500; ++k) {
    const std::array<double, 3> q{{u(rng), u(rng), u(rng)}};
    m = (std::max)(m, std::abs(value(a, q) - value(b, q)));
  }
  return m;
}

// Solves p, h both ways and checks that the iterative solve reached its residual and gives the dense
// function.
void expect_same_as_dense(const Points& p, const std::vector<double>& h, double lo, double hi)
{
  Iterative_cubic_rbf_solver it(small_subdomains());
  it.add_constraints(p, h);
  it.solve();
  Dense_cubic_rbf_solver dense;
  dense.add_constraints(p, h);
  dense.solve();
  const double hmax = (std::max)(1.0, varimp_test::max_abs(h));
  EXPECT_TRUE(it.statistics().converged);
  EXPECT_LE(it.statistics().max_residual, it.parameters().tolerance * hmax);
  EXPECT_GT(it.statistics().subdomains, 10u);
  // The residual checked independently, by direct summation here.
  double worst = 0;
  for(std::size_t i = 0; i < p.size(); ++i) worst = (std::max)(worst, std::abs(h[i] - value(it, p[i])));
  EXPECT_LE(worst, 1.01 * it.parameters().tolerance * hmax) << it.statistics().max_residual << " its " << it.statistics().iterations;
  EXPECT_LT(max_difference(it, dense, lo, hi), 1e-6 * hmax);
}

} // namespace

TEST(IterativeSolver, RandomSmoothDataMatchesDense)
{
  Points p;
  std::vector<double> h;
  to_arrays(varimp_test::smooth_function_samples(2500, 1.0, {{0, 0, 0}}, 3), p, h);
  expect_same_as_dense(p, h, -0.5, 0.5);
}

// Surface points with off-surface pairs, the systems the fitting loop builds (close pairs make them
// ill-conditioned: the weights are ~1e4 times the values).
TEST(IterativeSolver, SignedDistanceConstraintsMatchDense)
{
  Points p;
  std::vector<double> h;
  to_arrays(varimp_test::sphere_signed_distance(900, 0.3, 0.004), p, h);
  expect_same_as_dense(p, h, -0.4, 0.4);
}

// Two tight clusters (spacing 1e-3) in a sparse cloud (spacing ~0.1): subdomains of very different
// sizes, and a coarse level that must span both scales.
TEST(IterativeSolver, ClusteredAndUnevenlySpacedPoints)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Points p;
  std::vector<double> h;
  auto f = [](const std::array<double, 3>& q) { return std::sin(4 * q[0]) * q[1] + 0.3 * q[2] * q[2]; };
  for(int i = 0; i < 400; ++i) p.push_back({{u(rng), u(rng), u(rng)}});
  for(const std::array<double, 3>& c : {std::array<double, 3>{{0.2, 0.1, -0.1}}, std::array<double, 3>{{-0.3, -0.2, 0.25}}})
    for(int i = 0; i < 800; ++i) p.push_back({{c[0] + 0.02 * u(rng), c[1] + 0.02 * u(rng), c[2] + 0.02 * u(rng)}});
  for(const auto& q : p) h.push_back(f(q));
  expect_same_as_dense(p, h, -0.5, 0.5);
}

// Points on the faces of a cube: many subdomains are coplanar, where the local polynomial has rank 3.
TEST(IterativeSolver, CoplanarSubdomains)
{
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Points p;
  std::vector<double> h;
  for(int i = 0; i < 2400; ++i) {
    std::array<double, 3> q{{u(rng), u(rng), u(rng)}};
    q[std::size_t(i % 3)] = (i / 3) % 2 ? 0.5 : -0.5;
    p.push_back(q);
    h.push_back(q[0] * q[1] + 0.2 * std::cos(3 * q[2]));
  }
  expect_same_as_dense(p, h, -0.5, 0.5);
}

// The subdomain maps' packed storage multiplies as the dense symmetric matrix whose lower triangle
// it keeps (the upper triangle of the input is ignored).
TEST(IterativeSolver, PackedSymmetricMatrixMultipliesAsDense)
{
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for(Eigen::Index n : {0, 1, 2, 7, 64, 131}) {
    Eigen::MatrixXd m(n, n);
    for(Eigen::Index i = 0; i < n; ++i)
      for(Eigen::Index j = 0; j < n; ++j) m(i, j) = u(rng);
    Eigen::VectorXd x(n), y;
    for(Eigen::Index i = 0; i < n; ++i) x[i] = u(rng);
    const VI::internal::Packed_symmetric_matrix packed(m);
    packed.multiply(x, y);
    ASSERT_EQ(y.size(), n);
    EXPECT_EQ(packed.bytes(), std::size_t(n * (n + 1) / 2) * sizeof(double));
    if(n == 0) continue;  // (Eigen's own selfadjoint product binds a null reference when empty)
    const Eigen::VectorXd expected = m.selfadjointView<Eigen::Lower>() * x;
    for(Eigen::Index i = 0; i < n; ++i) EXPECT_NEAR(y[i], expected[i], 1e-12 * double(n)) << n << " " << i;
  }
}

// The solver's product, each kernel value shared by its two symmetric entries, is the row-by-row
// sum up to rounding, for sizes below, at and across the tile size and with vector tails; and the
// same bits on any number of threads.
TEST(IterativeSolver, SymmetricProductIsTheRowSum)
{
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for(std::size_t n : {1u, 7u, 256u, 257u, 1000u, 3001u}) {
    std::vector<double> x(n), y(n), z(n), w(n), q(n);
    for(std::size_t i = 0; i < n; ++i) {
      x[i] = u(rng);
      y[i] = u(rng);
      z[i] = u(rng);
      w[i] = u(rng);
    }
    const VI::internal::Cubic_centers_view c{x.data(), y.data(), z.data(), w.data(), n};
    VI::internal::symmetric_cubic_product(c, q.data());
    double scale = 0;
    for(double wi : w) scale += std::abs(wi);  // times max |A_ij| = sqrt(3)^3 = 5.2 in the unit box
    for(std::size_t i = 0; i < n; ++i)
      ASSERT_NEAR(q[i], VI::internal::cubic_sum(c, x[i], y[i], z[i]), 1e-14 * 5.2 * scale) << n << " " << i;
#ifdef CGAL_LINKED_WITH_TBB
    std::vector<double> q1(n);
    {
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      VI::internal::symmetric_cubic_product(c, q1.data());
    }
    for(std::size_t i = 0; i < n; ++i) ASSERT_EQ(q[i], q1[i]) << n << " " << i;
#endif
  }
}

// Adding points and solving again starts from the old weights and keeps the old subdomains; the
// answer is the cold solve's to the residual.
TEST(IterativeSolver, WarmStartGivesTheColdAnswer)
{
  Points p;
  std::vector<double> h;
  to_arrays(varimp_test::smooth_function_samples(2400, 1.0, {{0, 0, 0}}, 8), p, h);
  const Points p1(p.begin(), p.begin() + 1700), p2(p.begin() + 1700, p.end());
  const std::vector<double> h1(h.begin(), h.begin() + 1700), h2(h.begin() + 1700, h.end());

  Iterative_cubic_rbf_solver warm(small_subdomains());
  warm.add_constraints(p1, h1);
  warm.solve();
  EXPECT_TRUE(warm.statistics().rebuilt);
  const std::size_t first_subdomains = warm.statistics().subdomains;
  warm.add_constraints(p2, h2);
  warm.solve();
  EXPECT_FALSE(warm.statistics().rebuilt);  // 2400 < 2 x 1700: the old subdomains were kept
  EXPECT_GT(warm.statistics().subdomains, first_subdomains);
  EXPECT_TRUE(warm.statistics().converged);

  Iterative_cubic_rbf_solver cold(small_subdomains());
  cold.add_constraints(p, h);
  cold.solve();
  EXPECT_TRUE(cold.statistics().converged);
  EXPECT_LT(max_difference(warm, cold, -0.5, 0.5), 1e-6);
}

// A raised cancel flag stops a solve at its next iteration, the weights left as they were; lowered
// again, the next solve converges as if nothing had happened.
TEST(IterativeSolver, CancelFlagStopsTheIterations)
{
  Points p;
  std::vector<double> h;
  to_arrays(varimp_test::smooth_function_samples(2000, 1.0, {{0, 0, 0}}, 4), p, h);
  std::atomic<bool> stop{true};
  Iterative_cubic_rbf_solver s(small_subdomains());
  s.set_cancel_flag(&stop);
  s.add_constraints(p, h);
  EXPECT_THROW(s.solve(), VI::Interrupted_error);
  EXPECT_TRUE(s.weights().empty());
  stop = false;
  s.solve();
  EXPECT_TRUE(s.statistics().converged);
  EXPECT_GT(s.statistics().iterations, 0u);
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(IterativeSolver, SameWeightsForAnyNumberOfThreads)
{
  Points p;
  std::vector<double> h;
  to_arrays(varimp_test::sphere_signed_distance(500, 0.3, 0.01), p, h);
  auto solve_with = [&](std::size_t threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Iterative_cubic_rbf_solver s(small_subdomains());
    s.add_constraints(p, h);
    s.solve();
    return s.weights();
  };
  const std::vector<double> one = solve_with(1), two = solve_with(2);
  ASSERT_EQ(one.size(), two.size());
  for(std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << "weight " << i;
}
#endif

// Cubic_rbf_solver solves densely up to its limit, then iteratively from the dense weights.
TEST(IterativeSolver, SolverSwitchesPastTheDenseLimit)
{
  Points p;
  std::vector<double> h;
  to_arrays(varimp_test::sphere_signed_distance(600, 0.3, 0.01), p, h);
  Cubic_rbf_solver s(1000);
  s.add_constraints(Points(p.begin(), p.begin() + 900), std::vector<double>(h.begin(), h.begin() + 900));
  s.solve();
  EXPECT_FALSE(s.iterative());
  EXPECT_EQ(s.iterations(), 0u);
  s.add_constraints(Points(p.begin() + 900, p.end()), std::vector<double>(h.begin() + 900, h.end()));
  s.solve();
  EXPECT_TRUE(s.iterative());
  EXPECT_GT(s.iterations(), 0u);
  EXPECT_EQ(s.size(), p.size());
  EXPECT_LE(s.max_residual(), Iterative_cubic_rbf_solver::Parameters().tolerance);

  Dense_cubic_rbf_solver dense;
  dense.add_constraints(p, h);
  dense.solve();
  EXPECT_LT(max_difference(s, dense, -0.4, 0.4), 1e-6);
}

TEST(IterativeSolver, MemoryGrowsLinearly)
{
  const double a = Iterative_cubic_rbf_solver::bytes_for(50000), b = Iterative_cubic_rbf_solver::bytes_for(200000);
  EXPECT_LT(b, 4.2 * a);
  EXPECT_LT(b, 2e9);  // the goal: 200k centres in at most 2 GB
  // The combined solver: the dense factor bounds small fits, the iterative one large fits.
  EXPECT_DOUBLE_EQ(Cubic_rbf_solver::bytes_for(4000, 8000), Dense_cubic_rbf_solver::bytes_for(4000) * 1.6);
  EXPECT_LT(Cubic_rbf_solver::bytes_for(200000, 8000), 2e9);
}

TEST(IterativeSolver, BadInputIsRefused)
{
  Iterative_cubic_rbf_solver s;
  s.add_constraints({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, {0, 1, 2});
  EXPECT_THROW(s.solve(), VI::Invalid_input_error);
  Iterative_cubic_rbf_solver flat;
  Points p;
  std::vector<double> h;
  for(int i = 0; i < 50; ++i) {
    p.push_back({{std::cos(i * 0.7), std::sin(i * 1.3), 0.25}});
    h.push_back(0.1 * i);
  }
  flat.add_constraints(p, h);
  EXPECT_THROW(flat.solve(), VI::Invalid_input_error);
}
