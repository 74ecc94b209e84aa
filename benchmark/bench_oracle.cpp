// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Mesh oracle benchmarks: tree build time and memory; queries per second for distance, winding number
// and signed distance on 1e6 random points of the (1.1x enlarged) bounding box, batched (TBB, all cores)
// and sequential; the fast winding number against the brute-force exact sum at equal sign answers.
// Meshes from VARIMP_BENCH_MESHES_DIR (stanford-bunny, nefertiti); a procedural torus otherwise.
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef VI::Mesh_oracle_3<> Oracle;

const char* const mesh_names[] = {"stanford-bunny.obj", "nefertiti.obj", "ogre.obj"};  // ogre: 44 parts, crossing

VI::Triangle_soup<K> torus_soup(std::size_t nu, std::size_t nv)
{
  std::vector<Point> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  const double pi = 3.14159265358979323846;
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      pts.emplace_back((1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u), 0.35 * std::sin(v));
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for(std::size_t i = 0; i < nu; ++i)
    for(std::size_t j = 0; j < nv; ++j) {
      tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return VI::clean_triangle_soup<K>(pts, tris);
}

const VI::Triangle_soup<K>& soup(int m)
{
  static std::map<int, VI::Triangle_soup<K>> cache;
  auto it = cache.find(m);
  if(it != cache.end()) return it->second;
  const std::string path = std::string(VARIMP_BENCH_MESHES_DIR) + "/" + mesh_names[m];
  if(std::ifstream(path).good()) return cache[m] = VI::read_triangle_soup<K>(path);
  return cache[m] = torus_soup(m == 0 ? 187 : 250, 186 + 14 * m); // ~70k / ~100k+ faces
}

const Oracle& oracle(int m)
{
  static std::map<int, std::unique_ptr<Oracle>> cache;
  auto& o = cache[m];
  if(!o) o = std::make_unique<Oracle>(soup(m));
  return *o;
}

const std::vector<Point>& points(int m)
{
  static std::map<int, std::vector<Point>> cache;
  auto& p = cache[m];
  if(p.empty()) {
    const CGAL::Bbox_3 b = oracle(m).bbox();
    std::mt19937_64 g(12345);
    std::uniform_real_distribution<double> u(-0.05, 1.05);
    p.reserve(1000000);
    for(int i = 0; i < 1000000; ++i)
      p.emplace_back(b.xmin() + u(g) * (b.xmax() - b.xmin()), b.ymin() + u(g) * (b.ymax() - b.ymin()),
                     b.zmin() + u(g) * (b.zmax() - b.zmin()));
  }
  return p;
}

void label(benchmark::State& state, int m)
{
  state.SetLabel(std::string(mesh_names[m]) + " " + std::to_string(oracle(m).number_of_triangles()) + " faces");
}

void BM_build(benchmark::State& state)
{
  const int m = static_cast<int>(state.range(0));
  const auto& s = soup(m);
  std::size_t bytes = 0;
  for(auto _ : state) {
    Oracle o(s);
    bytes = o.memory_bytes();
    benchmark::DoNotOptimize(o.diagonal());
  }
  state.counters["memory_MB"] = double(bytes) / 1e6;
  label(state, m);
}

// What orientation by nesting adds to a build: the parts, their nesting and crossings (the winding
// tests and exact triangle tests between parts whose boxes nest).
void BM_nesting(benchmark::State& state)
{
  const int m = static_cast<int>(state.range(0));
  const auto& s = soup(m);
  std::vector<std::array<double, 3>> xyz;
  for(const Point& p : s.points) xyz.push_back({p.x(), p.y(), p.z()});
  const auto T = VI::internal::analyze_soup(xyz.size(), [&](std::size_t i) { return xyz[i]; }, s.triangles);
  std::size_t parts = 0, crossings = 0;
  for(auto _ : state) {
    VI::internal::Soup_parts S = VI::internal::split_into_parts(xyz, s.triangles, T);
    VI::internal::measure_nesting<K>(s.points, xyz, s.triangles, T, S);
    parts = S.info.size();
    crossings = 0;
    for(const auto& p : S.info) crossings += p.crossings;
  }
  state.counters["parts"] = double(parts);
  state.counters["crossings"] = double(crossings);
  label(state, m);
}

template <int What>
void BM_batch(benchmark::State& state)
{
  const int m = static_cast<int>(state.range(0));
  const Oracle& o = oracle(m);
  const auto& p = points(m);
  double checksum = 0;
  const std::clock_t c0 = std::clock(); // process CPU time, all threads
  for(auto _ : state) {
    if(What == 0) { auto r = o.distances(p); checksum = r[0]; }
    if(What == 1) { auto r = o.winding_numbers(p); checksum = r[0]; }
    if(What == 2) { auto r = o.signed_distances(p); checksum = r[0]; }
    if(What == 3) { auto r = o.queries(p); checksum = r[0].winding_number; }
    benchmark::DoNotOptimize(checksum);
  }
  // on a shared machine wall time includes waiting; process CPU / cores is what an idle machine gives
  state.counters["process_cpu_s"] = double(std::clock() - c0) / CLOCKS_PER_SEC / double(state.iterations());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * p.size()));
  label(state, m);
}

template <int What>
void BM_sequential(benchmark::State& state)
{
  const int m = static_cast<int>(state.range(0));
  const Oracle& o = oracle(m);
  const auto& p = points(m);
  const std::size_t n = 100000;
  double s = 0;
  for(auto _ : state) {
    for(std::size_t i = 0; i < n; ++i) {
      if(What == 0) s += o.distance(p[i]);
      if(What == 1) s += o.winding_number(p[i]);
      if(What == 2) s += o.signed_distance(p[i]);
    }
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  label(state, m);
}

// Baseline: CGAL's AABB tree (accelerate_distance_queries) on the same points, one thread.
void BM_distance_cgal_aabb_1thread(benchmark::State& state)
{
  const int m = static_cast<int>(state.range(0));
  const Oracle& o = oracle(m);
  const auto& tree = o.aabb_tree();
  const auto& p = points(m);
  const std::size_t n = 20000;
  double s = 0, max_diff = 0;
  for(auto _ : state) {
    for(std::size_t i = 0; i < n; ++i) s += CGAL::to_double(tree.squared_distance(p[i]));
    benchmark::DoNotOptimize(s);
  }
  for(std::size_t i = 0; i < 2000; ++i)
    max_diff = std::max(max_diff, std::abs(std::sqrt(CGAL::to_double(tree.squared_distance(p[i]))) -
                                           CGAL::to_double(o.distance(p[i]))));
  state.counters["max_diff_vs_oracle"] = max_diff;
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  label(state, m);
}

// Fast vs brute-force winding number on the same points, sequentially: speed-up and sign agreement.
void BM_winding_vs_brute_force(benchmark::State& state)
{
  const int m = static_cast<int>(state.range(0));
  const Oracle& o = oracle(m);
  const auto& p = points(m);
  const std::size_t n = 1000;
  double speedup = 0, max_error = 0;
  std::size_t agree = 0;
  for(auto _ : state) {
    std::vector<double> fast(n), exact(n);
    auto t0 = std::chrono::steady_clock::now();
    for(std::size_t i = 0; i < n; ++i) fast[i] = o.winding_number(p[i]);
    auto t1 = std::chrono::steady_clock::now();
    for(std::size_t i = 0; i < n; ++i) exact[i] = o.exact_winding_numbers(p[i]).first;
    auto t2 = std::chrono::steady_clock::now();
    speedup = std::chrono::duration<double>(t2 - t1).count() / std::chrono::duration<double>(t1 - t0).count();
    agree = 0; max_error = 0;
    for(std::size_t i = 0; i < n; ++i) {
      agree += (fast[i] >= 0.5) == (exact[i] >= 0.5) ? 1 : 0;
      max_error = std::max(max_error, std::abs(fast[i] - exact[i]));
    }
  }
  state.counters["speedup"] = speedup;
  state.counters["sign_agreement"] = double(agree) / double(n);
  state.counters["max_abs_error"] = max_error;
  label(state, m);
}

} // namespace

BENCHMARK(BM_build)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_nesting)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_TEMPLATE(BM_batch, 0)->Name("BM_distance_1e6_batch")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_TEMPLATE(BM_batch, 1)->Name("BM_winding_number_1e6_batch")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_TEMPLATE(BM_batch, 2)->Name("BM_signed_distance_1e6_batch")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_TEMPLATE(BM_batch, 3)->Name("BM_sign_query_1e6_batch")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK_TEMPLATE(BM_sequential, 0)->Name("BM_distance_1thread")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_TEMPLATE(BM_sequential, 1)->Name("BM_winding_number_1thread")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_TEMPLATE(BM_sequential, 2)->Name("BM_signed_distance_1thread")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_distance_cgal_aabb_1thread)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_winding_vs_brute_force)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
