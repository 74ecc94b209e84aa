// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The iterative solver (issue 7) against the dense one, in the same run: seconds, conjugate-gradient
// iterations, the interpolation residual (checked by direct summation), the largest difference of
// the two functions, and the preconditioner's memory. See benchmark/README.md, section "Solver".
//
//   bench_solver MESH [--sizes 12000 50000 200000] [--dense-up-to N] [--warm] [--subdomain M] [--core K]
//
// Constraints as the fitting loop builds them, normalized to a unit diagonal: N points sampled
// uniformly by area on the mesh, 80% on the surface (value 0) and 20% at +-0.4% of the diagonal
// along the face normal (value +-0.004). The dense solver runs for sizes up to --dense-up-to
// (default 16000: its factor is 8 N^2 bytes). --warm also times a warm start: 70% of the points
// solved first, then the rest added (the fitting loop's pattern). --subdomain and --core set the
// preconditioner's subdomain size (at every N) and core size.

#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Dense_cubic_rbf_solver.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Iterative_cubic_rbf_solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Cubic_centers_view;
typedef std::array<double, 3> Vec3;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Constraints
{
  std::vector<Vec3> points;
  std::vector<double> values;
};

Constraints sample(const VI::Triangle_soup<>& soup, std::size_t n)
{
  Vec3 lo{{HUGE_VAL, HUGE_VAL, HUGE_VAL}}, hi{{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  for(const auto& p : soup.points)
    for(int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  const double diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                (hi[2] - lo[2]) * (hi[2] - lo[2]));
  auto normalized = [&](std::size_t i) {
    Vec3 q;
    for(int d = 0; d < 3; ++d) q[d] = (soup.points[i][d] - 0.5 * (lo[d] + hi[d])) / diag;
    return q;
  };
  std::vector<double> cumulative;
  std::vector<Vec3> normal;
  double total = 0;
  for(const auto& t : soup.triangles) {
    const Vec3 a = normalized(t[0]), b = normalized(t[1]), c = normalized(t[2]);
    const Vec3 u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, v{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
    const Vec3 m{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
    const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    total += 0.5 * len;
    cumulative.push_back(total);
    normal.push_back({{m[0] / len, m[1] / len, m[2] / len}});
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0, 1);
  Constraints c;
  const double delta = 0.004;
  while(c.points.size() < n) {
    const std::size_t k = std::size_t(std::lower_bound(cumulative.begin(), cumulative.end(), U(rng) * total) - cumulative.begin());
    const auto& t = soup.triangles[k];
    const Vec3 a = normalized(t[0]), b = normalized(t[1]), cc = normalized(t[2]);
    const double r1 = std::sqrt(U(rng)), r2 = U(rng);
    Vec3 q;
    for(int d = 0; d < 3; ++d) q[d] = (1 - r1) * a[d] + r1 * (1 - r2) * b[d] + r1 * r2 * cc[d];
    if(U(rng) < 0.8) {
      c.points.push_back(q);
      c.values.push_back(0);
    } else {
      const double s = c.points.size() % 2 ? delta : -delta;
      c.points.push_back({{q[0] + s * normal[k][0], q[1] + s * normal[k][1], q[2] + s * normal[k][2]}});
      c.values.push_back(s);
    }
  }
  return c;
}

template <class Solver>
double value(const Solver& s, const Vec3& q)
{
  const Cubic_centers_view v{s.x().data(), s.y().data(), s.z().data(), s.weights().data(), s.size()};
  const auto& c = s.polynomial();
  return VI::internal::cubic_sum(v, q[0], q[1], q[2]) + c[0] + c[1] * q[0] + c[2] * q[1] + c[3] * q[2];
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::fprintf(stderr, "usage: bench_solver MESH [--sizes N ...] [--dense-up-to N] [--warm] [--subdomain M] [--core K]\n");
    return 1;
  }
  std::vector<std::size_t> sizes;
  std::size_t dense_up_to = 16000;
  bool warm = false;
  VI::internal::Iterative_solver_parameters param;
  for(int i = 2; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--sizes"))
      while(i + 1 < argc && argv[i + 1][0] != '-') sizes.push_back(std::size_t(std::atol(argv[++i])));
    else if(!std::strcmp(argv[i], "--dense-up-to") && i + 1 < argc) dense_up_to = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--warm")) warm = true;
    else if(!std::strcmp(argv[i], "--subdomain") && i + 1 < argc)
      param.subdomain_size = param.large_problem_subdomain_size = std::size_t(std::atol(argv[++i]));
    else if(!std::strcmp(argv[i], "--core") && i + 1 < argc) param.core_size = std::size_t(std::atol(argv[++i]));
    else { std::fprintf(stderr, "bench_solver: unknown argument %s\n", argv[i]); return 1; }
  }
  if(sizes.empty()) sizes = {12000, 50000, 200000};
  const VI::Triangle_soup<> soup = VI::read_triangle_soup<>(argv[1]);

  std::printf("%8s %10s %6s %10s %9s %10s %10s %7s %11s %8s\n", "N", "iter_s", "its", "residual", "precond_GB",
              "dense_s", "dense_res", "ratio", "max|df|", "warm_s");
  std::printf("%8s %10s\n", "", "(setup_s + cg_s, refinement rounds, rounding floor at the worst constraint)");
  for(std::size_t n : sizes) {
    const Constraints c = sample(soup, n);
    auto t = std::chrono::steady_clock::now();
    VI::internal::Iterative_cubic_rbf_solver it(param);
    it.add_constraints(c.points, c.values);
    it.solve();
    const double t_it = seconds_since(t);
    // The residual by an independent direct summation.
    double residual = 0;
    for(std::size_t i = 0; i < n; ++i) residual = std::max(residual, std::abs(c.values[i] - value(it, c.points[i])));

    double t_dense = NAN, dense_res = NAN, df = NAN, t_warm = NAN;
    if(n <= dense_up_to) {
      t = std::chrono::steady_clock::now();
      VI::internal::Dense_cubic_rbf_solver dense;
      dense.add_constraints(c.points, c.values);
      dense.solve();
      t_dense = seconds_since(t);
      dense_res = dense.statistics().max_residual;
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> u(-0.5, 0.5);
      df = 0;
      for(int k = 0; k < 2000; ++k) {
        const Vec3 q{{u(rng), u(rng), u(rng)}};
        df = std::max(df, std::abs(value(it, q) - value(dense, q)));
      }
    }
    if(warm) {
      const std::size_t first = n * 7 / 10;
      VI::internal::Iterative_cubic_rbf_solver w(param);
      w.add_constraints(std::vector<Vec3>(c.points.begin(), c.points.begin() + std::ptrdiff_t(first)),
                        std::vector<double>(c.values.begin(), c.values.begin() + std::ptrdiff_t(first)));
      w.solve();
      w.add_constraints(std::vector<Vec3>(c.points.begin() + std::ptrdiff_t(first), c.points.end()),
                        std::vector<double>(c.values.begin() + std::ptrdiff_t(first), c.values.end()));
      t = std::chrono::steady_clock::now();
      w.solve();
      t_warm = seconds_since(t);
    }
    std::printf("%8zu %10.2f %6zu %10.2e %9.2f %10.2f %10.2e %7.2f %11.2e %8.2f\n", n, t_it, it.statistics().iterations,
                residual, VI::internal::Iterative_cubic_rbf_solver::bytes_for(n, param) / 1e9, t_dense, dense_res,
                t_dense / t_it, df, t_warm);
    std::printf("%8s %5.1f + %.1f, %zu, %.2e\n", "", it.statistics().seconds_preconditioner,
                it.statistics().seconds_iterations, it.statistics().rounds, it.statistics().rounding_floor);
    std::fflush(stdout);
  }
  return 0;
}
