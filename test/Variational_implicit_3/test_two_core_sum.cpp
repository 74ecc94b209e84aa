// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Single-point sums on two cores (internal/Interpolant/cubic_sum_in_halves.h, internal/Interpolant/Pair_worker.h): the same
// bits whichever thread sums which half, under any thread limit and with concurrent callers, and
// the functor's batch evaluation equal to its single-point calls.

#include <CGAL/Variational_implicit_function_3.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_sum_in_halves.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#include <cmath>
#include <random>
#include <thread>
#include <vector>

namespace {

namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Cubic_centers_view;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

// Centres in the unit cube with large weights of both signs (fitted models cancel 1e5-sized terms).
VI::Cubic_rbf_model random_model(std::size_t n, unsigned seed)
{
  VI::Cubic_rbf_model m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5), w(-1e5, 1e5);
  for(std::size_t i = 0; i < n; ++i) {
    m.cx.push_back(u(rng));
    m.cy.push_back(u(rng));
    m.cz.push_back(u(rng));
    m.weights.push_back(w(rng));
  }
  m.origin = {{1, -2, 3}};
  m.scale = 2;
  m.polynomial = {{0.1, 1, 0, 0}};
  return m;
}

Cubic_centers_view view(const VI::Cubic_rbf_model& m)
{
  return {m.cx.data(), m.cy.data(), m.cz.data(), m.weights.data(), m.size()};
}

// Runs `f` with TBB's parallelism limited to one thread, which keeps the worker out: the one-core
// baseline (without TBB every call is serial anyway).
template <class F>
auto on_one_core(const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
#endif
  return f();
}

std::vector<std::array<double, 3>> query_points(int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  std::vector<std::array<double, 3>> q;
  for(int i = 0; i < count; ++i) q.push_back({{u(rng), u(rng), u(rng)}});
  return q;
}

} // namespace

TEST(TwoCoreSum, HalvesGiveTheSameBitsOnOneOrTwoCoresAndMatchTheWholeSum)
{
  // Below the split size, at it, and with tails that are not whole vectors.
  for(std::size_t n : {std::size_t(100), VI::internal::cubic_split_min - 1, VI::internal::cubic_split_min,
                       std::size_t(12007), std::size_t(20000)}) {
    const VI::Cubic_rbf_model m = random_model(n, unsigned(n));
    const Cubic_centers_view c = view(m);
    double scale = 0;  // direct summation's own rounding scale: sum |w_i| |p - c_i|^3 <= sum |w_i| * 2.2
    for(double w : m.weights) scale += std::abs(w) * 2.2;
    for(const auto& p : query_points(300, 5)) {
      const double two = VI::internal::cubic_sum_in_halves(c, p[0], p[1], p[2]);
      const double one = on_one_core([&] { return VI::internal::cubic_sum_in_halves(c, p[0], p[1], p[2]); });
      EXPECT_EQ(two, one) << n;
      EXPECT_NEAR(two, VI::internal::cubic_sum(c, p[0], p[1], p[2]), 1e-14 * scale) << n;
      const auto g2 = VI::internal::cubic_sum_and_gradient_in_halves(c, p[0], p[1], p[2]);
      const auto g1 = on_one_core([&] { return VI::internal::cubic_sum_and_gradient_in_halves(c, p[0], p[1], p[2]); });
      const auto g = VI::internal::cubic_sum_and_gradient(c, p[0], p[1], p[2]);
      EXPECT_EQ(g2.value, g1.value);
      EXPECT_EQ(g2.gx, g1.gx);
      EXPECT_EQ(g2.gy, g1.gy);
      EXPECT_EQ(g2.gz, g1.gz);
      EXPECT_NEAR(g2.value, g.value, 1e-14 * scale);
      EXPECT_NEAR(g2.gx, g.gx, 1e-14 * 3 * scale);
      if(n < VI::internal::cubic_split_min) EXPECT_EQ(two, VI::internal::cubic_sum(c, p[0], p[1], p[2]));
    }
  }
}

TEST(TwoCoreSum, ConcurrentCallersAndThreadLimitsGetTheSameBits)
{
  const VI::Cubic_rbf_model m = random_model(16000, 3);
  const Cubic_centers_view c = view(m);
  const auto q = query_points(2000, 9);
  const std::vector<double> serial = on_one_core([&] {
    std::vector<double> s(q.size());
    for(std::size_t i = 0; i < q.size(); ++i) s[i] = VI::internal::cubic_sum_in_halves(c, q[i][0], q[i][1], q[i][2]);
    return s;
  });
  // Four callers at once: at most one holds the worker, the others sum both halves themselves.
  std::vector<std::vector<double>> out(4, std::vector<double>(q.size()));
  std::vector<std::thread> callers;
  for(std::size_t t = 0; t < out.size(); ++t)
    callers.emplace_back([&, t] {
      for(std::size_t i = 0; i < q.size(); ++i) out[t][i] = VI::internal::cubic_sum_in_halves(c, q[i][0], q[i][1], q[i][2]);
    });
  for(std::thread& t : callers) t.join();
  for(const auto& o : out) EXPECT_EQ(o, serial);
#ifdef CGAL_LINKED_WITH_TBB
  for(int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    for(std::size_t i = 0; i < q.size(); ++i)
      EXPECT_EQ(VI::internal::cubic_sum_in_halves(c, q[i][0], q[i][1], q[i][2]), serial[i]) << threads;
  }
#endif
}

TEST(TwoCoreSum, ParallelLoopsMarkTheirThreadsSoCallsInsideKeepToOneCore)
{
  EXPECT_FALSE(VI::internal::in_parallel_loop());
  const VI::Cubic_rbf_model m = random_model(16000, 4);
  const Cubic_centers_view c = view(m);
  const auto q = query_points(4000, 21);
  std::vector<double> inside(q.size());
  std::vector<char> marked(q.size(), 0);
  VI::internal::parallel_for_ranges(q.size(), 16, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) {
      marked[i] = VI::internal::in_parallel_loop();
      inside[i] = VI::internal::cubic_sum_in_halves(c, q[i][0], q[i][1], q[i][2]);
    }
  });
  EXPECT_FALSE(VI::internal::in_parallel_loop());
  for(std::size_t i = 0; i < q.size(); ++i) {
#ifdef CGAL_LINKED_WITH_TBB
    EXPECT_TRUE(marked[i]);
#endif
    EXPECT_EQ(inside[i], VI::internal::cubic_sum_in_halves(c, q[i][0], q[i][1], q[i][2]));
  }
}

TEST(TwoCoreSum, FunctorBatchEqualsSinglePointCallsAndExactValue)
{
  const CGAL::Variational_implicit_function_3<K> f(random_model(13000, 11));
  ASSERT_FALSE(f.uses_far_field());  // below the far field's size: every path sums directly
  std::vector<K::Point_3> pts;
  for(const auto& p : query_points(500, 13)) pts.emplace_back(1 + 2 * p[0], -2 + 2 * p[1], 3 + 2 * p[2]);
  const std::vector<double> batch = f.evaluate(pts);
  for(std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(batch[i], f(pts[i]));
    EXPECT_EQ(f(pts[i]), f.exact_value(pts[i]));
  }
}
