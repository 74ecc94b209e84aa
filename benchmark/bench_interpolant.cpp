// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmarks of the interpolant (issue 2): the dense solve against the machine's DGEMM rate measured
// in the same run, single-point and batch evaluation, and the fitting loop's incremental extension.
// See benchmark/README.md, section "Interpolant", for how to run it and what was measured.

#include <CGAL/Variational_implicit_function_3.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Dense_cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
#  include <lapacke.h>
#endif

#include <array>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Dense_cubic_rbf_solver;
using VI::internal::Thread_limit;

constexpr int solve_threads = 2;

struct Constraints
{
  std::vector<K::Point_3> points;
  std::vector<double> values;
};

// Points in a shell around a sphere of radius 1 (radius 1 +- 5%) with their signed distance as the
// value: what the fitting loop produces (surface points and offsets), smooth and deterministic.
Constraints sphere_shell(std::size_t n, unsigned seed = 7)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  Constraints c;
  c.points.reserve(n);
  c.values.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    double x = g(rng), y = g(rng), z = g(rng);
    const double len = std::sqrt(x * x + y * y + z * z);
    const double r = 1.0 + u(rng);
    x *= r / len;
    y *= r / len;
    z *= r / len;
    c.points.emplace_back(x, y, z);
    c.values.push_back(r - 1.0);
  }
  return c;
}

void to_arrays(const Constraints& c, std::size_t begin, std::size_t end, std::vector<std::array<double, 3>>& p,
               std::vector<double>& h)
{
  p.clear();
  h.clear();
  for(std::size_t i = begin; i < end; ++i) {
    p.push_back({{c.points[i].x(), c.points[i].y(), c.points[i].z()}});
    h.push_back(c.values[i]);
  }
}

double cholesky_gflop(double n) { return n * n * n / 3.0 * 1e-9; }

// The interpolant's construction from constraints, as a user calls it (validation, duplicate merging,
// normalization, reduced-system assembly, Cholesky, refinement, inner point).
void BM_Solve(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0));
  const Constraints c = sphere_shell(n);
  const Thread_limit limit(solve_threads);
  VI::Interpolation_report report;
  for(auto _ : state) {
    CGAL::Variational_implicit_function_3<K> f(c.points, c.values, &report);
    benchmark::DoNotOptimize(f.number_of_centers());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(cholesky_gflop(double(n)), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["max_residual"] = report.max_residual;
  state.counters["refine_steps"] = double(report.refinement_steps);
  state.counters["lu_fallback"] = report.lu_fallback ? 1 : 0;
}
BENCHMARK(BM_Solve)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The dense solver alone (normalized constraints), with the split of its time: assembly of the
// reduced matrix, factorization, and triangular solves + refinement.
void BM_SolverSplit(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0));
  const Constraints c = sphere_shell(n);
  std::vector<std::array<double, 3>> p;
  std::vector<double> h;
  to_arrays(c, 0, n, p, h);
  for(auto& q : p)
    for(double& v : q) v /= 2 * std::sqrt(3.0) * 1.05;  // about a unit bounding-box diagonal
  const Thread_limit limit(solve_threads);
  double assembly = 0, factor = 0, refine = 0, residual = 0;
  for(auto _ : state) {
    Dense_cubic_rbf_solver s;
    s.add_constraints(p, h);
    s.solve();
    assembly += s.statistics().seconds_assembly;
    factor += s.statistics().seconds_factorization;
    refine += s.statistics().seconds_refinement;
    residual = s.statistics().max_residual;
  }
  const double it = double(state.iterations());
  state.counters["assembly_ms"] = 1e3 * assembly / it;
  state.counters["factor_ms"] = 1e3 * factor / it;
  state.counters["refine_ms"] = 1e3 * refine / it;
  state.counters["factor_GFLOP/s"] = cholesky_gflop(double(n)) / (factor / it);
  state.counters["GFLOP/s"] = benchmark::Counter(cholesky_gflop(double(n)), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["max_residual"] = residual;
}
BENCHMARK(BM_SolverSplit)->Arg(1000)->Arg(2000)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The machine's DGEMM rate (Eigen's product, which goes to OpenBLAS dgemm in this build).
void BM_DGEMM(benchmark::State& state)
{
  const Eigen::Index n = Eigen::Index(state.range(0));
  const Thread_limit limit(solve_threads);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n);
  Eigen::MatrixXd c(n, n);
  for(auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
  const double nn = double(n);
  state.counters["GFLOP/s"] = benchmark::Counter(2 * nn * nn * nn * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DGEMM)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef CGAL_VARIATIONAL_IMPLICIT_3_HAS_OPENBLAS
// A symmetric positive definite matrix of size n (not timed).
Eigen::MatrixXd spd(Eigen::Index n)
{
  const Eigen::MatrixXd m = Eigen::MatrixXd::Random(n, n);
  Eigen::MatrixXd a = m * m.transpose();
  a.diagonal().array() += double(n);
  return a;
}

// Direct LAPACKE_dpotrf (OpenBLAS): what the solver's Eigen LLT should reach.
void BM_LapackePotrf(benchmark::State& state)
{
  const Eigen::Index n = Eigen::Index(state.range(0));
  const Thread_limit limit(solve_threads);
  const Eigen::MatrixXd a = spd(n);
  Eigen::MatrixXd w;
  for(auto _ : state) {
    state.PauseTiming();
    w = a;
    state.ResumeTiming();
    const lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', lapack_int(n), w.data(), lapack_int(n));
    if(info != 0) state.SkipWithError("dpotrf failed");
  }
  state.counters["GFLOP/s"] = benchmark::Counter(cholesky_gflop(double(n)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LapackePotrf)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Eigen's LLT on the same matrix (LAPACKE-dispatched when EIGEN_USE_LAPACKE is on).
void BM_EigenLLT(benchmark::State& state)
{
  const Eigen::Index n = Eigen::Index(state.range(0));
  const Thread_limit limit(solve_threads);
  const Eigen::MatrixXd a = spd(n);
  Eigen::MatrixXd w;
  for(auto _ : state) {
    state.PauseTiming();
    w = a;
    state.ResumeTiming();
    Eigen::Ref<Eigen::MatrixXd> r(w);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(r);
    if(llt.info() != Eigen::Success) state.SkipWithError("LLT failed");
  }
  state.counters["GFLOP/s"] = benchmark::Counter(cholesky_gflop(double(n)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EigenLLT)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();

// Direct LAPACKE_dgetrf of the same size: the LU route scipy takes (counted as 2n^3/3).
void BM_LapackeGetrf(benchmark::State& state)
{
  const Eigen::Index n = Eigen::Index(state.range(0));
  const Thread_limit limit(solve_threads);
  const Eigen::MatrixXd a = spd(n);
  Eigen::MatrixXd w;
  std::vector<lapack_int> piv(static_cast<std::size_t>(n));
  for(auto _ : state) {
    state.PauseTiming();
    w = a;
    state.ResumeTiming();
    const lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, lapack_int(n), lapack_int(n), w.data(), lapack_int(n), piv.data());
    if(info != 0) state.SkipWithError("dgetrf failed");
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2 * cholesky_gflop(double(n)), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LapackeGetrf)->Arg(4000)->Arg(8000)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

// A function with n random centres in the unit box, built from its data (no solve).
CGAL::Variational_implicit_function_3<K> random_function(std::size_t n)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  VI::Cubic_rbf_model m;
  for(std::size_t i = 0; i < n; ++i) {
    m.cx.push_back(u(rng));
    m.cy.push_back(u(rng));
    m.cz.push_back(u(rng));
    m.weights.push_back(u(rng));
  }
  m.polynomial = {{0.1, 0.2, -0.3, 0.4}};
  return CGAL::Variational_implicit_function_3<K>(std::move(m));
}

std::vector<K::Point_3> random_points(std::size_t n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<K::Point_3> p;
  p.reserve(n);
  for(std::size_t i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), u(rng));
  return p;
}

// One point at a time, as the meshers call the functor; threads 1 sums on one core, 2 lets a call
// of 12,000 centres or more sum half of them on the Pair_worker (cubic_sum_in_halves.h).
void BM_EvalSingle(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0));
  const Thread_limit limit(int(state.range(1)));
  const auto f = random_function(n);
  const auto q = random_points(1024, 3);
  std::size_t k = 0;
  for(auto _ : state) {
    benchmark::DoNotOptimize(f(q[k]));
    k = (k + 1) & 1023;
  }
  state.counters["center_terms/s"] = benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EvalSingle)->ArgsProduct({{4000, 8192, 16000, 50000}, {1, 2}})->ArgNames({"n", "threads"})->UseRealTime();

// The functor's parallel batch evaluation of 1e5 points (2 threads).
void BM_EvalBatch(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0));
  const auto f = random_function(n);
  const auto q = random_points(100000, 5);
  const Thread_limit limit(solve_threads);
  for(auto _ : state) {
    const std::vector<double> v = f.evaluate(q);
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["points/s"] = benchmark::Counter(double(q.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["center_terms/s"] =
      benchmark::Counter(double(q.size()) * double(n), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_EvalBatch)->Arg(4000)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The fitting loop's pattern: solve at n, add 30% more constraints, solve again. Timed: the second
// solve only (extension of the factorization: TRSM + SYRK + a small POTRF, then refinement).
void BM_IncrementalExtend(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0)), m = n + (3 * n) / 10;
  const Constraints c = sphere_shell(m);
  std::vector<std::array<double, 3>> p0, p1;
  std::vector<double> h0, h1;
  to_arrays(c, 0, n, p0, h0);
  to_arrays(c, n, m, p1, h1);
  const Thread_limit limit(solve_threads);
  double residual = 0;
  for(auto _ : state) {
    Dense_cubic_rbf_solver s;
    s.add_constraints(p0, h0);
    s.solve();
    s.add_constraints(p1, h1);
    const auto t = std::chrono::steady_clock::now();
    s.solve();
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
    residual = s.statistics().max_residual;
  }
  state.counters["max_residual"] = residual;
  state.counters["size_after"] = double(m);
}
BENCHMARK(BM_IncrementalExtend)->Arg(2000)->Arg(4000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseManualTime();

// The alternative: a fresh solve of the larger set (same constraints as BM_IncrementalExtend's).
void BM_FreshSolveLarger(benchmark::State& state)
{
  const std::size_t n = std::size_t(state.range(0)), m = n + (3 * n) / 10;
  const Constraints c = sphere_shell(m);
  std::vector<std::array<double, 3>> p;
  std::vector<double> h;
  to_arrays(c, 0, m, p, h);
  const Thread_limit limit(solve_threads);
  double residual = 0;
  for(auto _ : state) {
    Dense_cubic_rbf_solver s;
    s.add_constraints(p, h);
    s.solve();
    residual = s.statistics().max_residual;
  }
  state.counters["max_residual"] = residual;
  state.counters["size_after"] = double(m);
}
BENCHMARK(BM_FreshSolveLarger)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
