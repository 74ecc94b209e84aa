// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The floor of a fit (issue 18): what the fitted function costs at the very least, one fresh solve of
// its final constraints and one measurement of it. Prints one JSON line per model. See
// benchmark/README.md, "Fitting real meshes", and benchmark/peers/fit_meshes.py --floor.
//
//   bench_floor MODEL.vif [MODEL.vif ...] [--gradients 100000] [--values 200000] [--threads T]
//               [--subdomain M] [--core K] [--coarse C] [--solver-tolerance T] [--tail K]
//
// - The constraints are the model's centres with the values the model takes there (an interpolant
//   takes its constraints' values at its centres, to the solve's residual); the solve is the
//   iterative solver's, from scratch, default parameters: at a fit's sizes it is the fastest fresh
//   solve (7x the dense Cholesky at 12,000 centres, benchmark/README.md, "Solver beyond the dense
//   limit").
// - The measurement is direct evaluation on both cores of values and gradients at `--gradients`
//   points (the input's samples and vertices) and of values at `--values` points (the validation
//   grid's nodes, the volume samples and the zero set's points): about the evaluations of one full
//   measurement of the fitting loop at 6,000 to 10,000 centres. The points are uniform in the box of
//   the centres; the cost of a direct sum does not depend on where it is taken.
// - The solver's settings (`--subdomain` sets both subdomain sizes, `--coarse` the coarse level's
//   size) study its preconditioner on fitted constraints; `--tail K` first prints one more line:
//   the model's last K centres added to a solve of the others, timed as a fit's round beyond the
//   dense limit (benchmark/README.md, "Where failed mesh checks fail").

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_loop.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Iterative_cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace VI = CGAL::Variational_implicit_3;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void floor_of(const std::string& path, std::size_t gradients, std::size_t values,
              const VI::internal::Iterative_solver_parameters& param, std::size_t tail)
{
  std::ifstream is(path);
  if(!is) throw std::runtime_error("cannot open " + path);
  const VI::Cubic_rbf_model m = VI::read_VIF(is, path);
  const std::size_t n = m.size();
  if(n == 0) throw std::runtime_error(path + " has no centres");
  // The model in normalized units, as the fitting loop evaluates it.
  const VI::internal::Current_function f = VI::internal::Current_function::of(m);

  std::vector<std::array<double, 3>> centres(n);
  for(std::size_t i = 0; i < n; ++i) centres[i] = {{m.cx[i], m.cy[i], m.cz[i]}};
  std::vector<double> h(n);
  VI::internal::parallel_for_ranges(n, 64, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) h[i] = f.value(centres[i]);
  });

  if(tail > 0 && tail < n) {
    // A tail round past the dense limit: the first n - tail constraints solved, the rest added.
    VI::internal::Iterative_cubic_rbf_solver warm(param);
    warm.add_constraints({centres.begin(), centres.end() - std::ptrdiff_t(tail)}, {h.begin(), h.end() - std::ptrdiff_t(tail)});
    warm.solve();
    const std::size_t first_iterations = warm.statistics().iterations;
    const auto t_tail = std::chrono::steady_clock::now();
    warm.add_constraints({centres.end() - std::ptrdiff_t(tail), centres.end()}, {h.end() - std::ptrdiff_t(tail), h.end()});
    warm.solve();
    std::printf("{\"model\": \"%s\", \"first\": %zu, \"first_cg_iterations\": %zu, \"tail\": %zu, "
                "\"tail_seconds\": %.3f, \"tail_setup_seconds\": %.3f, \"tail_cg_iterations\": %zu, \"tail_residual\": %.2e}\n",
                path.c_str(), n - tail, first_iterations, tail, seconds_since(t_tail), warm.statistics().seconds_preconditioner,
                warm.statistics().iterations, warm.statistics().max_residual);
  }

  auto t = std::chrono::steady_clock::now();
  VI::internal::Iterative_cubic_rbf_solver solver(param);
  solver.add_constraints(centres, h);
  solver.solve();
  const double solve_s = seconds_since(t);

  auto spread = [](const std::vector<double>& v) {  // uniform over the centres' extent along one axis
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return std::uniform_real_distribution<double>(*lo, *hi);
  };
  std::array<std::uniform_real_distribution<double>, 3> axis{{spread(m.cx), spread(m.cy), spread(m.cz)}};
  std::mt19937_64 rng(1);
  std::vector<std::array<double, 3>> points(gradients + values);
  for(auto& p : points) p = {{axis[0](rng), axis[1](rng), axis[2](rng)}};
  std::vector<double> out(points.size());
  t = std::chrono::steady_clock::now();
  VI::internal::parallel_for_ranges(points.size(), 64, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) out[i] = i < gradients ? f(points[i]).gx : f.value(points[i]);
  });
  const double measure_s = seconds_since(t);
  double checksum = 0;  // keeps the evaluations from being optimized away
  for(double v : out) checksum += v;

  std::printf("{\"model\": \"%s\", \"centers\": %zu, \"solve_seconds\": %.3f, \"cg_iterations\": %zu, "
              "\"setup_seconds\": %.3f, \"cg_seconds\": %.3f, \"residual\": %.2e, \"measure_seconds\": %.3f, "
              "\"floor_seconds\": %.3f, \"checksum\": %.6g}\n",
              path.c_str(), n, solve_s, solver.statistics().iterations, solver.statistics().seconds_preconditioner,
              solver.statistics().seconds_iterations, solver.statistics().max_residual, measure_s, solve_s + measure_s,
              checksum);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> models;
  std::size_t gradients = 100000, values = 200000;
  int threads = 0;
  std::size_t tail = 0;
  VI::internal::Iterative_solver_parameters param;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--gradients") && i + 1 < argc) gradients = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--values") && i + 1 < argc) values = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--subdomain") && i + 1 < argc)
      param.subdomain_size = param.large_problem_subdomain_size = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--core") && i + 1 < argc) param.core_size = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--coarse") && i + 1 < argc)
      param.coarse_size = param.max_coarse_size = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--tail") && i + 1 < argc) tail = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--solver-tolerance") && i + 1 < argc) param.tolerance = std::atof(argv[++i]);
    else if(argv[i][0] == '-') { std::fprintf(stderr, "bench_floor: unknown argument %s\n", argv[i]); return 2; }
    else models.push_back(argv[i]);
  }
  if(models.empty()) {
    std::fprintf(stderr, "usage: bench_floor MODEL.vif [MODEL.vif ...] [--gradients N] [--values N] [--threads T]\n"
                         "       [--subdomain M] [--core K] [--coarse C] [--solver-tolerance T] [--tail K]\n");
    return 2;
  }
  const VI::internal::Thread_limit limit(threads);
  try {
    for(const std::string& m : models) floor_of(m, gradients, values, param, tail);
  } catch(const std::exception& e) {
    std::fprintf(stderr, "bench_floor: %s\n", e.what());
    return 1;
  }
  return 0;
}
