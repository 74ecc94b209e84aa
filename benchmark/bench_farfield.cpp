// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Far-field evaluation (issue 6): single-point evaluations per second of the treecode against direct
// summation (the SIMD kernels) in the same run, with the measured maximum error, at N = 2k ... 200k
// centres, and on models read from .vif files. See benchmark/README.md, section "Far-field evaluation".
//
//   bench_farfield [--sizes 2000 10000 50000 200000] [--order P] [--leaf L] [--repeat R] [--vif MODEL.vif ...]
//
// Synthetic models mimic what the fitting produces: centres on a bumpy closed surface (unit-diagonal
// box) in triples (a surface point and two offsets at +-0.5% of the diagonal along the normal) with
// large, nearly cancelling weights (|w| ~ 1e3, as fitted models have), then projected onto the side
// conditions sum w = 0, sum w c = 0. Query points: half within 1% of the surface (what the meshers
// ask), half uniform in the bounding sphere.

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/internal/Cubic_treecode.h>
#include <CGAL/Variational_implicit_3/internal/cubic_kernel_sum.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

namespace VI = CGAL::Variational_implicit_3;
using VI::internal::Cubic_centers_view;
using VI::internal::Cubic_treecode;

struct Model
{
  std::vector<double> x, y, z, w;
  Cubic_centers_view view() const { return {x.data(), y.data(), z.data(), w.data(), w.size()}; }
};

void surface_point(double th, double ph, double p[3], double n[3])
{
  // r(th, ph) = 0.3 (1 + 0.15 sin(5 th) cos(3 ph)); normal by finite differences.
  auto pos = [](double t, double f, double q[3]) {
    const double r = 0.3 * (1 + 0.15 * std::sin(5 * t) * std::cos(3 * f));
    q[0] = r * std::sin(t) * std::cos(f);
    q[1] = r * std::sin(t) * std::sin(f);
    q[2] = 0.8 * r * std::cos(t);
  };
  pos(th, ph, p);
  double a[3], b[3];
  const double h = 1e-6;
  pos(th + h, ph, a);
  pos(th, ph + h, b);
  double u[3] = {a[0] - p[0], a[1] - p[1], a[2] - p[2]}, v[3] = {b[0] - p[0], b[1] - p[1], b[2] - p[2]};
  n[0] = u[1] * v[2] - u[2] * v[1];
  n[1] = u[2] * v[0] - u[0] * v[2];
  n[2] = u[0] * v[1] - u[1] * v[0];
  double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if(!(l > 0)) { n[0] = p[0]; n[1] = p[1]; n[2] = p[2]; l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }
  for(int k = 0; k < 3; ++k) n[k] /= l;
  if(n[0] * p[0] + n[1] * p[1] + n[2] * p[2] < 0) for(int k = 0; k < 3; ++k) n[k] = -n[k];
}

void project_side_conditions(Model& m)
{
  // Remove the component of w in span{1, x, y, z} (Gram-Schmidt): sum w = 0, sum w c = 0.
  const std::size_t n = m.w.size();
  std::vector<std::vector<double>> B = {std::vector<double>(n, 1.0), m.x, m.y, m.z};
  for(std::size_t a = 0; a < 4; ++a) {
    for(std::size_t b = 0; b < a; ++b) {
      double d = 0;
      for(std::size_t i = 0; i < n; ++i) d += B[a][i] * B[b][i];
      for(std::size_t i = 0; i < n; ++i) B[a][i] -= d * B[b][i];
    }
    double l = 0;
    for(double v : B[a]) l += v * v;
    l = std::sqrt(l);
    for(double& v : B[a]) v /= l;
  }
  for(std::size_t a = 0; a < 4; ++a) {
    double d = 0;
    for(std::size_t i = 0; i < n; ++i) d += m.w[i] * B[a][i];
    for(std::size_t i = 0; i < n; ++i) m.w[i] -= d * B[a][i];
  }
}

Model synthetic(std::size_t n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  Model m;
  const double delta = 0.005;
  while(m.w.size() < n) {
    const double th = std::acos(1 - 2 * u(rng)), ph = 2 * M_PI * u(rng);
    double p[3], nn[3];
    surface_point(th, ph, p, nn);
    const double a = 1e3 * g(rng), b = 1e2 * g(rng);
    const double ws[3] = {a, -a / 2 + b, -a / 2 - b};
    for(int k = 0; k < 3 && m.w.size() < n; ++k) {
      const double o = (k == 0 ? 0 : (k == 1 ? delta : -delta));
      m.x.push_back(p[0] + o * nn[0]);
      m.y.push_back(p[1] + o * nn[1]);
      m.z.push_back(p[2] + o * nn[2]);
      m.w.push_back(ws[k]);
    }
  }
  project_side_conditions(m);
  return m;
}

std::vector<std::array<double, 3>> queries(const Model& m, std::size_t count, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<std::size_t> pick(0, m.w.size() - 1);
  std::vector<std::array<double, 3>> q;
  while(q.size() < count) {
    if(q.size() % 2 == 0) {
      const std::size_t i = pick(rng);
      q.push_back({{m.x[i] + 0.01 * u(rng), m.y[i] + 0.01 * u(rng), m.z[i] + 0.01 * u(rng)}});
    } else {
      const double a = u(rng), b = u(rng), c = u(rng);
      if(a * a + b * b + c * c <= 1) q.push_back({{0.6 * a, 0.6 * b, 0.6 * c}});
    }
  }
  return q;
}

double seconds_of(const std::function<void()>& f)
{
  const auto t = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void run(const std::string& name, const Model& m, const Cubic_treecode::Options& o, int repeat)
{
  const Cubic_centers_view v = m.view();
  Cubic_treecode* tree = nullptr;
  const double build = seconds_of([&] { tree = new Cubic_treecode(v, o); });
  const auto q = queries(m, 4000, 11);
  const auto& k = VI::internal::cubic_kernels();
  // Errors: value and gradient against direct summation, on all query points.
  double max_err = 0, max_gerr = 0, wsum = 0;
  for(double w : m.w) wsum += std::abs(w);
  std::vector<double> exact(q.size());
  for(std::size_t i = 0; i < q.size(); ++i) {
    const auto& p = q[i];
    const auto e = VI::internal::cubic_sum_and_gradient(v, p[0], p[1], p[2]);
    exact[i] = e.value;
    const double f = tree->value(p[0], p[1], p[2]);
    const auto g = tree->value_and_gradient(p[0], p[1], p[2]);
    max_err = std::max({max_err, std::abs(f - e.value), std::abs(g.value - e.value)});
    max_gerr = std::max(max_gerr, std::sqrt((g.gx - e.gx) * (g.gx - e.gx) + (g.gy - e.gy) * (g.gy - e.gy) +
                                            (g.gz - e.gz) * (g.gz - e.gz)));
  }
  double nf = 0, nn = 0;
  for(const auto& p : q) { const auto c = tree->traversal_counts(p[0], p[1], p[2]); nf += c.first; nn += c.second; }
  std::printf("#   %s: %zu nodes; per evaluation %.1f far nodes, %.0f centres summed directly; predicted work %.2f\n",
              name.c_str(), tree->number_of_nodes(), nf / q.size(), nn / q.size(), tree->predicted_work());
  for(std::size_t i = 0; i < 3 && i < tree->number_of_nodes(); ++i) {
    const auto f = tree->node_facts(i);
    std::printf("#   node %zu: rho %.3g accept r %.3g phi1 %.3g phimax %.3g\n", i, f[0], std::sqrt(f[1]), f[2], f[3]);
  }
  // Throughput, single-point calls, one thread; direct and treecode alternate per repetition.
  std::vector<double> td, tt, tdg, ttg;
  volatile double sink = 0;
  for(int r = 0; r < repeat; ++r) {
    td.push_back(seconds_of([&] { for(const auto& p : q) sink = sink + k.sum(v, p[0], p[1], p[2]); }) / q.size());
    tt.push_back(seconds_of([&] { for(const auto& p : q) sink = sink + tree->value(p[0], p[1], p[2]); }) / q.size());
    tdg.push_back(seconds_of([&] { for(const auto& p : q) sink = sink + VI::internal::cubic_sum_and_gradient(v, p[0], p[1], p[2]).gx; }) / q.size());
    ttg.push_back(seconds_of([&] { for(const auto& p : q) sink = sink + tree->value_and_gradient(p[0], p[1], p[2]).gx; }) / q.size());
  }
  const double d = median(td), t = median(tt), dg = median(tdg), tg = median(ttg);
  std::printf("%-22s %8zu %6.3f %10.0f %10.0f %7.1fx %10.0f %10.0f %7.1fx %9.2e %9.2e %9.2e\n", name.c_str(),
              m.w.size(), build, 1 / d, 1 / t, d / t, 1 / dg, 1 / tg, dg / tg, max_err, max_gerr,
              2.2e-16 * wsum * 0.3);
  std::fflush(stdout);
  delete tree;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::size_t> sizes = {2000, 10000, 50000, 200000};
  std::vector<std::string> vifs;
  Cubic_treecode::Options o;
  int repeat = 5;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--sizes") { sizes.clear(); while(i + 1 < argc && argv[i + 1][0] != '-') sizes.push_back(std::stoul(argv[++i])); }
    else if(a == "--order" && i + 1 < argc) o.order = std::atoi(argv[++i]);
    else if(a == "--leaf" && i + 1 < argc) o.leaf_size = std::stoul(argv[++i]);
    else if(a == "--bound" && i + 1 < argc) o.error_bound = std::atof(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else if(a == "--vif") { while(i + 1 < argc && argv[i + 1][0] != '-') vifs.push_back(argv[++i]); }
    else { std::fprintf(stderr, "unknown argument %s\n", a.c_str()); return 2; }
  }
  std::printf("# order %d, leaf %zu, bound %g (normalized units = fraction of the diagonal), kernel %s, "
              "median of %d, one thread\n",
              o.order, o.leaf_size, o.error_bound, VI::internal::cubic_kernels().name, repeat);
  std::printf("%-22s %8s %6s %10s %10s %8s %10s %10s %8s %9s %9s %9s\n", "model", "N", "build", "direct/s",
              "tree/s", "speedup", "d+grad/s", "t+grad/s", "speedup", "max_err", "max_gerr", "floor");
  for(std::size_t n : sizes) run("synthetic", synthetic(n, unsigned(n)), o, repeat);
  for(const std::string& f : vifs) {
    std::ifstream is(f);
    const VI::Cubic_rbf_model cm = VI::read_VIF(is, f);
    Model m{cm.cx, cm.cy, cm.cz, cm.weights};
    const std::size_t slash = f.find_last_of('/');
    run(slash == std::string::npos ? f : f.substr(slash + 1), m, o, repeat);
  }
  return 0;
}
