// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Far-field evaluation (issue 6): single-point evaluations per second of the far field
// (internal/Interpolant/Chebyshev_far_field.h) against direct summation (the SIMD kernels) in the same run, with
// the build's time and memory and the measured maximum error, at N = 2k ... 200k centres, and on
// models read from .vif files. See benchmark/README.md, section "Far-field evaluation".
//
//   bench_farfield [--sizes 2000 10000 50000 200000] [--degree P] [--leaf L] [--bound B] [--repeat R]
//                  [--vif MODEL.vif ...]
//
// Synthetic models mimic what the fitting produces: centres on a bumpy closed surface (unit-diagonal
// box) in triples (a surface point and two offsets at +-0.5% of the diagonal along the normal) with
// large, nearly cancelling weights (|w| ~ 1e3, as fitted models have), then projected onto the side
// conditions sum w = 0, sum w c = 0. Query points: half within 1% of the surface (what the meshers
// ask), half uniform in the bounding sphere.

#include <CGAL/Variational_implicit_3/IO.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/Chebyshev_far_field.h>
#include <CGAL/Variational_implicit_3/internal/Interpolant/cubic_kernel_sum.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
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
using VI::internal::Chebyshev_far_field;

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

// The same points along a Morton (Z-order) curve over the query box: consecutive calls land in
// neighbouring cells, as a mesher's do, so the cells' coefficients are reused from the cache.
std::vector<std::array<double, 3>> in_morton_order(std::vector<std::array<double, 3>> q)
{
  auto key = [](const std::array<double, 3>& p) {
    std::uint64_t k = 0;
    for(int a = 0; a < 3; ++a) {
      const double t = std::min(1.0, std::max(0.0, (p[a] + 0.6) / 1.2));
      const std::uint64_t c = std::uint64_t(t * 1023);
      for(int b = 0; b < 10; ++b) k |= ((c >> b) & 1u) << (3 * b + a);
    }
    return k;
  };
  std::sort(q.begin(), q.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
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

void run(const std::string& name, const Model& m, const Chebyshev_far_field::Options& o, int repeat)
{
  const Cubic_centers_view v = m.view();
  Chebyshev_far_field* tree = nullptr;
  // The query region of the functor: the bounding sphere, here the unit-diagonal box's.
  const double build = seconds_of([&] { tree = new Chebyshev_far_field(v, {{-0.6, -0.6, -0.6}}, {{0.6, 0.6, 0.6}}, o); });
  const auto q = queries(m, 4000, 11);
  const auto& k = VI::internal::cubic_kernels();
  double max_err = 0, wsum = 0;
  for(double w : m.w) wsum += std::abs(w);
  for(const auto& p : q) max_err = std::max(max_err, std::abs(tree->value(p[0], p[1], p[2]) - k.sum(v, p[0], p[1], p[2])));
  std::printf("#   %s: %zu cells, %zu leaves (%zu summing directly), %zu fresh starts, %.0f MB, largest estimate %.2g\n",
              name.c_str(), tree->number_of_cells(), tree->number_of_leaves(), tree->number_of_direct_leaves(),
              tree->number_of_fresh_starts(), tree->memory() / 1e6, tree->largest_estimate());
  // Throughput, single-point calls, one thread; direct and far field alternate per repetition.
  // Far field also in Morton order (direct summation's cost does not depend on the order).
  const auto qz = in_morton_order(q);
  std::vector<double> td, tt, tz;
  volatile double sink = 0;
  for(int r = 0; r < repeat; ++r) {
    td.push_back(seconds_of([&] { for(const auto& p : q) sink = sink + k.sum(v, p[0], p[1], p[2]); }) / q.size());
    tt.push_back(seconds_of([&] { for(const auto& p : q) sink = sink + tree->value(p[0], p[1], p[2]); }) / q.size());
    tz.push_back(seconds_of([&] { for(const auto& p : qz) sink = sink + tree->value(p[0], p[1], p[2]); }) / q.size());
  }
  const double d = median(td), t = median(tt), z = median(tz);
  std::printf("%-22s %8zu %7.2f %10.0f %10.0f %7.1fx %10.0f %7.1fx %9.0f %9.2e %9.2e\n", name.c_str(), m.w.size(),
              build, 1 / d, 1 / t, d / t, 1 / z, d / z, build / d, max_err, 2.2e-16 * wsum * 0.3);
  std::fflush(stdout);
  delete tree;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::size_t> sizes = {2000, 10000, 50000, 200000};
  std::vector<std::string> vifs;
  Chebyshev_far_field::Options o;
  int repeat = 5;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--sizes") { sizes.clear(); while(i + 1 < argc && argv[i + 1][0] != '-') sizes.push_back(std::stoul(argv[++i])); }
    else if(a == "--degree" && i + 1 < argc) o.leaf_degree = std::atoi(argv[++i]);
    else if(a == "--leaf" && i + 1 < argc) o.leaf_centres = std::stoul(argv[++i]);
    else if(a == "--bound" && i + 1 < argc) o.error_bound = std::atof(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else if(a == "--vif") { while(i + 1 < argc && argv[i + 1][0] != '-') vifs.push_back(argv[++i]); }
    else { std::fprintf(stderr, "unknown argument %s\n", a.c_str()); return 2; }
  }
  std::printf("# lowest degree %d, leaf %zu, bound %g (normalized units = fraction of the diagonal), kernel %s, "
              "median of %d; build on all cores, evaluations on one thread\n",
              o.leaf_degree, o.leaf_centres, o.error_bound, VI::internal::cubic_kernels().name, repeat);
  std::printf("%-22s %8s %7s %10s %10s %8s %10s %8s %9s %9s %9s\n", "model", "N", "build_s", "direct/s", "far/s",
              "speedup", "far_z/s", "speedup_z", "break_even", "max_err", "floor");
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
