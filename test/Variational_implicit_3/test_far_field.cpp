// SPDX-License-Identifier: GPL-3.0-or-later
// Far-field evaluation (internal/Interpolant/Chebyshev_far_field.h) against direct summation: the error bound on
// random and fitted-like models, near and far from the centres and on them, degenerate layouts of
// the centres, bounds too tight to interpolate, and the functor's paths (the switch after a number
// of calls, forced, exact, concurrent first calls).
#include "interpolant_test_data.h"

#include <CGAL/Variational_implicit_function_3.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Chebyshev_far_field.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#  include <tbb/global_control.h>
#endif

#include <cmath>
#include <memory>
#include <random>
#include <thread>
#include <vector>

using namespace varimp_test;
typedef CGAL::Variational_implicit_function_3<K> Function;
namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Cubic_centers_view;
using VI::internal::Chebyshev_far_field;

namespace {

struct Centres
{
  std::vector<double> x, y, z, w;
  Cubic_centers_view view() const { return {x.data(), y.data(), z.data(), w.data(), w.size()}; }
  void add(double a, double b, double c, double weight) { x.push_back(a); y.push_back(b); z.push_back(c); w.push_back(weight); }
  double abs_weight_sum() const { double s = 0; for(double v : w) s += std::abs(v); return s; }
};

// Removes the component of w in span{1, x, y, z}: the side conditions sum w = 0, sum w c = 0.
void project_side_conditions(Centres& m)
{
  const std::size_t n = m.w.size();
  std::vector<std::vector<double>> B = {std::vector<double>(n, 1.0), m.x, m.y, m.z};
  std::vector<std::vector<double>> Q;
  for(auto& b : B) {
    for(const auto& q : Q) {
      double d = 0;
      for(std::size_t i = 0; i < n; ++i) d += b[i] * q[i];
      for(std::size_t i = 0; i < n; ++i) b[i] -= d * q[i];
    }
    double l = 0;
    for(double v : b) l += v * v;
    if(l < 1e-20) continue;  // degenerate layouts: the span has fewer dimensions
    for(double& v : b) v /= std::sqrt(l);
    Q.push_back(b);
  }
  for(const auto& q : Q) {
    double d = 0;
    for(std::size_t i = 0; i < n; ++i) d += m.w[i] * q[i];
    for(std::size_t i = 0; i < n; ++i) m.w[i] -= d * q[i];
  }
}

Centres random_cube(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::normal_distribution<double> g(0, 1);
  Centres c;
  for(std::size_t i = 0; i < n; ++i) c.add(u(rng), u(rng), u(rng), g(rng));
  project_side_conditions(c);
  return c;
}

// What fits produce: a surface point and two offsets along the normal, with large cancelling weights.
Centres fitted_like(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  Centres c;
  while(c.w.size() < n) {
    const double zc = 1 - 2 * u(rng), ph = 2 * M_PI * u(rng), r = std::sqrt(1 - zc * zc);
    const double nrm[3] = {r * std::cos(ph), r * std::sin(ph), zc};
    const double a = 1e3 * g(rng), b = 1e2 * g(rng);
    const double ws[3] = {a, -a / 2 + b, -a / 2 - b}, off[3] = {0, 0.005, -0.005};
    for(int k = 0; k < 3; ++k) {
      const double s = 0.3 + off[k];
      c.add(s * nrm[0], s * nrm[1], 0.8 * s * nrm[2], ws[k]);
    }
  }
  project_side_conditions(c);
  return c;
}

// Query points: on centres exactly, near them, in the box, and far away.
std::vector<std::array<double, 3>> queries(const Centres& c, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<double, 3>> q;
  for(std::size_t i = 0; i < c.w.size(); i += std::max<std::size_t>(1, c.w.size() / 50)) {
    q.push_back({{c.x[i], c.y[i], c.z[i]}});
    q.push_back({{c.x[i] + 0.01 * u(rng), c.y[i] + 0.01 * u(rng), c.z[i] + 0.01 * u(rng)}});
  }
  for(int i = 0; i < 150; ++i) q.push_back({{0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)}});
  for(int i = 0; i < 100; ++i) {
    const double d = 1.5 + 5 * (u(rng) + 1);
    double v[3] = {u(rng), u(rng), u(rng)};
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 1e-9;
    q.push_back({{d * v[0] / l, d * v[1] / l, d * v[2] / l}});
  }
  return q;
}

struct Errors
{
  double value = 0;
  std::size_t interpolated = 0;  // queries answered by an interpolating cell
};

// Max error against direct summation; the rounding floor of direct summation (eps times the sum of
// |w_i| |x - c_i|^3) is subtracted, so what remains is the interpolation's error.
Errors measure(const Centres& c, const Chebyshev_far_field& t, const std::vector<std::array<double, 3>>& q)
{
  Errors e;
  for(const auto& p : q) {
    double floor = 0;
    for(std::size_t i = 0; i < c.w.size(); ++i) {
      const double dx = p[0] - c.x[i], dy = p[1] - c.y[i], dz = p[2] - c.z[i];
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      floor += std::abs(c.w[i]) * r * r * r;
    }
    floor *= 1e-15;
    const double exact = VI::internal::cubic_sum(c.view(), p[0], p[1], p[2]);
    const double v = t.value(p[0], p[1], p[2]);
    EXPECT_TRUE(std::isfinite(v));
    e.value = std::max(e.value, std::abs(v - exact) - floor);
    if(t.interpolates(p[0], p[1], p[2])) ++e.interpolated;
  }
  return e;
}

Chebyshev_far_field::Options options(double bound, int degree, std::size_t leaf = 64)
{
  Chebyshev_far_field::Options o;
  o.error_bound = bound;
  o.leaf_degree = degree;
  o.leaf_centres = leaf;
  return o;
}

// The octree over the centres and the box [-1, 1]^3 (queries farther out are summed directly).
Chebyshev_far_field far_field(const Centres& c, const Chebyshev_far_field::Options& o)
{
  return Chebyshev_far_field(c.view(), {{-1, -1, -1}}, {{1, 1, 1}}, o);
}

void expect_within_bound(const Centres& c, double bound, int degree)
{
  const Chebyshev_far_field t = far_field(c, options(bound, degree));
  const auto q = queries(c, 5);
  const Errors e = measure(c, t, q);
  EXPECT_LE(e.value, bound) << "degree " << degree << ", bound " << bound;
  EXPECT_LE(t.largest_estimate(), bound);
  // Most queries lie in the box, and there the cells interpolate: else the test would prove nothing.
  EXPECT_GT(e.interpolated, q.size() / 2) << "degree " << degree << ", bound " << bound;
}

} // namespace

TEST(FarField, RandomModelsStayWithinTheBound)
{
  const Centres c = random_cube(3000, 1);
  for(int degree : {4, 6, 10})
    for(double bound : {1e-3, 1e-5, 1e-7}) expect_within_bound(c, bound, degree);
}

TEST(FarField, FittedLikeModelsWithLargeCancellingWeightsStayWithinTheBound)
{
  // The case a treecode cannot serve: sum |w| ~ 1e6 for an O(1) sum.
  const Centres c = fitted_like(6000, 2);
  ASSERT_GT(c.abs_weight_sum(), 1e5);
  for(int degree : {4, 6})
    for(double bound : {1e-2, 1e-4, 1e-7}) expect_within_bound(c, bound, degree);
}

TEST(FarField, TheTreeIsTheSameWhateverTheNumberOfThreads)
{
  // Subtrees are built in parallel into parts of their own, then put together in a fixed order:
  // the cells, the degrees and so every value must be the same bits on one thread and on all.
  const Centres c = fitted_like(6000, 7);
  const Chebyshev_far_field::Options o = options(1e-7, 6, 32);
  std::unique_ptr<Chebyshev_far_field> one;
  {
#ifdef CGAL_LINKED_WITH_TBB
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
#endif
    one.reset(new Chebyshev_far_field(c.view(), {{-1, -1, -1}}, {{1, 1, 1}}, o));
  }
  const Chebyshev_far_field all = far_field(c, o);
  ASSERT_GT(all.number_of_leaves(), 1000u);  // deep enough that many subtrees are built apart
  EXPECT_EQ(one->number_of_cells(), all.number_of_cells());
  EXPECT_EQ(one->number_of_leaves(), all.number_of_leaves());
  EXPECT_EQ(one->memory(), all.memory());
  std::size_t interpolated = 0;
  for(const auto& p : queries(c, 8)) {
    ASSERT_EQ(one->value(p[0], p[1], p[2]), all.value(p[0], p[1], p[2])) << p[0] << " " << p[1] << " " << p[2];
    interpolated += all.interpolates(p[0], p[1], p[2]);
  }
  EXPECT_GT(interpolated, 0u);
  const Errors e = measure(c, all, queries(c, 9));
  EXPECT_LE(e.value, o.error_bound);
}

TEST(FarField, BoundsTooTightToInterpolateFallBackToDirectSums)
{
  // Below what the interpolants reach, cells start afresh from their far centres, and leaves that
  // still miss sum every centre directly: values stay within the bound (up to rounding).
  const Centres c = fitted_like(900, 3);
  const double bound = 1e-13;
  const Chebyshev_far_field t = far_field(c, options(bound, 4));
  EXPECT_GT(t.number_of_fresh_starts() + t.number_of_direct_leaves(), 0u);
  const Errors e = measure(c, t, queries(c, 4));
  EXPECT_LE(e.value, bound);
}

TEST(FarField, DegenerateLayouts)
{
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::normal_distribution<double> g(0, 1);
  Centres plane, line, duplicates, cluster;
  for(int i = 0; i < 2000; ++i) {
    plane.add(u(rng), u(rng), 0.1, g(rng));
    const double s = u(rng);
    line.add(s, 2 * s, -s, g(rng));
    duplicates.add(0.1 * (i % 3), 0.05, -0.1, g(rng));  // three points, each repeated
    cluster.add(1e-4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng), g(rng));
  }
  cluster.add(0.4, 0.4, 0.4, 1.0);  // one huge cluster and one far point
  for(Centres* c : {&plane, &line, &duplicates, &cluster}) {
    project_side_conditions(*c);
    for(double bound : {1e-3, 1e-7}) {
      const Chebyshev_far_field t = far_field(*c, options(bound, 6));
      const Errors e = measure(*c, t, queries(*c, 6));
      EXPECT_LE(e.value, bound);
      EXPECT_GT(e.interpolated, 0u);
    }
  }
}

TEST(FarField, EmptyAndTinySetsAndPointsOutside)
{
  Centres none;
  const Chebyshev_far_field t0 = far_field(none, options(1e-7, 6));
  EXPECT_EQ(t0.value(0.1, 0.2, 0.3), 0.0);
  Centres one;
  one.add(0.1, 0.2, 0.3, 2.0);
  const Chebyshev_far_field t1 = far_field(one, options(1e-7, 6));
  EXPECT_NEAR(t1.value(0.1, 0.2, 1.3), 2.0, 1e-15);
  EXPECT_EQ(t1.value(0.1, 0.2, 0.3), 0.0);
  // Outside the octree and not finite: direct summation's answer.
  const Centres c = random_cube(500, 9);
  const Chebyshev_far_field t = far_field(c, options(1e-7, 6));
  EXPECT_FALSE(t.interpolates(5, 0, 0));
  EXPECT_EQ(t.value(5, 0, 0), VI::internal::cubic_sum(c.view(), 5, 0, 0));
  EXPECT_FALSE(t.interpolates(std::nan(""), 0, 0));
  EXPECT_TRUE(std::isnan(t.value(std::nan(""), 0, 0)));
}

namespace {

Function fitted_sphere(const VI::Evaluation_options& o)
{
  const Constraints c = sphere_signed_distance(800, 1.0, 0.02, {{3, -1, 2}});
  const Function exact(c.points, c.values);
  return Function(exact.model(), o);
}

std::vector<K::Point_3> functor_queries(const Function& f, unsigned seed)
{
  const double diag = f.model().scale;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  std::vector<K::Point_3> pts;
  for(int i = 0; i < 300; ++i) pts.emplace_back(3 + u(rng), -1 + u(rng), 2 + u(rng));
  for(std::size_t i = 0; i < f.model().size(); i += 97)  // on the centres
    pts.emplace_back(f.model().origin[0] + diag * f.model().cx[i], f.model().origin[1] + diag * f.model().cy[i],
                     f.model().origin[2] + diag * f.model().cz[i]);
  return pts;
}

} // namespace

TEST(FarFieldFunctor, FastAndExactPathsAgreeToTheBound)
{
  for(double bound : {1e-4, 1e-7}) {
    const Function f = fitted_sphere(VI::Evaluation_options().error_bound(bound).far_field_min_centers(0).force_far_field(true));
    ASSERT_TRUE(f.uses_far_field());
    const double diag = f.model().scale;
    const auto pts = functor_queries(f, 7);
    double ev = 0;
    for(const auto& p : pts) {
      ev = std::max(ev, std::abs(f(p) - f.exact_value(p)));
      const auto a = f.value_and_gradient(p), b = f.exact_value_and_gradient(p);  // gradients sum directly
      EXPECT_EQ(a.first, b.first);
      EXPECT_EQ(a.second, b.second);
      EXPECT_NEAR(a.first, f(p), bound * diag * 1.0001 + 1e-12 * diag);
    }
    EXPECT_LE(ev, bound * diag * 1.0001 + 1e-12 * diag);
    // Batch evaluation gives operator()'s values.
    const std::vector<double> batch = f.evaluate(pts);
    for(std::size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(batch[i], f(pts[i]));
  }
}

// Meshing evaluates as finely as its facet distance needs: a 25th of it, never finer than the default,
// the far field from the first call; the values then stay within that bound of the exact sum.
TEST(FarFieldFunctor, MeshingOptionsFollowTheFacetDistance)
{
  const VI::Evaluation_options fit = VI::meshing_evaluation_options(0.25 * 1e-3);
  EXPECT_TRUE(fit.force_far_field());
  EXPECT_DOUBLE_EQ(fit.error_bound(), 1e-5);
  EXPECT_DOUBLE_EQ(VI::meshing_evaluation_options(1e-6).error_bound(), 1e-7);  // never below the default
  EXPECT_DOUBLE_EQ(VI::meshing_evaluation_options(0).error_bound(), 1e-7);     // not from a fit
  const Function f = fitted_sphere(VI::Evaluation_options(fit).far_field_min_centers(0));
  ASSERT_TRUE(f.uses_far_field());
  const double diag = f.model().scale;
  for(const auto& p : functor_queries(f, 11)) EXPECT_NEAR(f(p), f.exact_value(p), 1e-5 * diag * 1.0001 + 1e-12 * diag);
}

TEST(FarFieldFunctor, SwitchesAfterTheGivenNumberOfCalls)
{
  const std::size_t after = 50;
  const Function f = fitted_sphere(VI::Evaluation_options().far_field_min_centers(0).far_field_after(after));
  const auto pts = functor_queries(f, 3);
  ASSERT_GT(pts.size(), after);
  for(std::size_t i = 0; i + 1 < after; ++i) {
    EXPECT_FALSE(f.uses_far_field());
    EXPECT_EQ(f(pts[i]), f.exact_value(pts[i]));  // direct until then, and exact_value() never counts
  }
  (void)f(pts[after]);
  EXPECT_TRUE(f.uses_far_field());
  const Function copy = f;  // copies share the far field
  EXPECT_TRUE(copy.uses_far_field());
  for(const auto& p : pts) EXPECT_NEAR(copy(p), f.exact_value(p), 1e-7 * f.model().scale * 1.0001 + 1e-12 * f.model().scale);
}

TEST(FarFieldFunctor, SmallModelsAndZeroBoundSumDirectly)
{
  const Function d = fitted_sphere(VI::Evaluation_options().far_field_after(1));  // 800 centres: below the size
  const Function z = fitted_sphere(VI::Evaluation_options().error_bound(0).far_field_min_centers(0).force_far_field(true));
  const K::Point_3 p(3.2, -0.9, 2.5);
  for(int i = 0; i < 3; ++i) {
    EXPECT_EQ(d(p), d.exact_value(p));
    EXPECT_EQ(z(p), z.exact_value(p));
  }
  EXPECT_FALSE(d.uses_far_field());
  EXPECT_FALSE(z.uses_far_field());
  // Above 500,000 centres the far field's memory (1.5 GB or more) is not risked.
  VI::Cubic_rbf_model huge = d.model();
  while(huge.size() <= 500000) {
    const std::size_t n = huge.size();
    for(std::size_t i = 0; i < n && huge.size() <= 500000; ++i) {
      huge.cx.push_back(huge.cx[i] + 1e-3 * double(huge.size() / n));
      huge.cy.push_back(huge.cy[i]);
      huge.cz.push_back(huge.cz[i]);
      huge.weights.push_back(0.0);
    }
  }
  const Function h(huge, VI::Evaluation_options().far_field_min_centers(0).force_far_field(true));
  EXPECT_FALSE(h.uses_far_field());
  EXPECT_EQ(h(p), h.exact_value(p));
  EXPECT_THROW(fitted_sphere(VI::Evaluation_options().error_bound(-1)), VI::Invalid_input_error);
}

TEST(FarFieldFunctor, ConcurrentFirstCallsBuildOneFarFieldAndAgree)
{
  const Function f = fitted_sphere(VI::Evaluation_options().error_bound(1e-5).far_field_min_centers(0).force_far_field(true));
  std::vector<K::Point_3> pts;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for(int i = 0; i < 400; ++i) pts.emplace_back(3 + u(rng), -1 + u(rng), 2 + u(rng));
  std::vector<std::vector<double>> out(4, std::vector<double>(pts.size()));
  std::vector<std::thread> threads;
  for(int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      const Function copy = f;  // copies share the far field
      for(std::size_t i = 0; i < pts.size(); ++i) out[t][i] = copy(pts[i]);
    });
  for(auto& th : threads) th.join();
  for(std::size_t i = 0; i < pts.size(); ++i)
    for(int t = 0; t < 4; ++t) EXPECT_EQ(out[t][i], f(pts[i]));
}

TEST(FarFieldFunctor, SinglePointCallsInAParallelLoopThatCrossTheSwitchBuildOnceAndAgree)
{
  // The build starts inside a parallel loop over points (a caller's own), with other points waiting for it.
  const Function f = fitted_sphere(VI::Evaluation_options().far_field_min_centers(0).far_field_after(300));
  std::vector<K::Point_3> pts;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for(int i = 0; i < 5000; ++i) pts.emplace_back(3 + u(rng), -1 + u(rng), 2 + u(rng));
  std::vector<double> values(pts.size());
  VI::internal::parallel_for_ranges(pts.size(), 16, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) values[i] = f(pts[i]);
  });
  EXPECT_TRUE(f.uses_far_field());
  const double tol = 1e-7 * f.model().scale * 1.0001 + 1e-12 * f.model().scale;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(values[i], f.exact_value(pts[i]), tol);
    EXPECT_EQ(f.evaluate(std::vector<K::Point_3>{pts[i]})[0], f(pts[i]));  // after the switch: one path
  }
}

// A batch knows its size: one too small to earn the far field back sums directly (and counts toward
// the single calls' switch); one of twice far_field_after() points or more builds it first.
TEST(FarFieldFunctor, BatchDecidesFromItsSize)
{
  const std::size_t after = 1000;
  const auto o = VI::Evaluation_options().far_field_min_centers(0).far_field_after(after);
  std::vector<K::Point_3> pts;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for(std::size_t i = 0; i < 2 * after; ++i) pts.emplace_back(3 + u(rng), -1 + u(rng), 2 + u(rng));
  const std::vector<K::Point_3> small(pts.begin(), pts.begin() + std::ptrdiff_t(2 * after - 1));

  const Function f = fitted_sphere(o);
  const std::vector<double> direct = f.evaluate(small);
  EXPECT_FALSE(f.uses_far_field());  // 1,999 points: direct, even past the 1,000th evaluation
  for(std::size_t i = 0; i < small.size(); ++i) EXPECT_EQ(direct[i], f.exact_value(small[i]));
  (void)f(pts.back());               // its points counted: the next single call switches
  EXPECT_TRUE(f.uses_far_field());

  const Function g = fitted_sphere(o);
  const std::vector<double> far = g.evaluate(pts);
  EXPECT_TRUE(g.uses_far_field());
  const double tol = 1e-7 * g.model().scale * 1.0001 + 1e-12 * g.model().scale;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(far[i], g.exact_value(pts[i]), tol);
    EXPECT_EQ(far[i], g(pts[i]));  // the batch's Morton order changes no value
  }
}
