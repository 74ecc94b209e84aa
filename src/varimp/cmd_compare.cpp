// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// varimp compare REF_MESH OTHER_MESH: how far apart two surfaces are, and their topology, as JSON.
//
// Both files are read as triangle soups (inputs may be broken: holes, non-manifold edges, unwelded
// vertices). Distances are measured from points sampled on one surface (every vertex plus
// area-uniform random points, a fixed seed) to the other through the oracle's exact point-triangle
// distance, which works on soups as well as on valid meshes; this is what
// PMP::approximate_Hausdorff_distance does (random sampling + AABB tree), without requiring a valid
// polygon mesh. Topology (Euler characteristic, components, closedness) is counted after welding
// exactly-coincident vertices.
#include "cli.h"
#include "command.h"
#include "json.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace {

namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef VI::Triangle_soup<K> Soup;
typedef VI::Mesh_oracle_3<Soup, K> Oracle;

// Every vertex plus about `n` area-uniform points (stratified by triangle: each triangle gets its
// share, the fractional part drawn at random), deterministic.
std::vector<K::Point_3> surface_samples(const Soup& s, std::size_t n)
{
  std::vector<double> areas(s.triangles.size());
  double total = 0;
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& tr = s.triangles[t];
    areas[t] = std::sqrt(CGAL::to_double(CGAL::squared_area(s.points[tr[0]], s.points[tr[1]], s.points[tr[2]])));
    total += areas[t];
  }
  std::vector<K::Point_3> out(s.points.begin(), s.points.end());
  CGAL::Random rng(20260);
  for(std::size_t t = 0; t < s.triangles.size() && total > 0; ++t) {
    const double share = areas[t] / total * double(n);
    std::size_t k = std::size_t(share);
    if(rng.get_double() < share - double(k)) ++k;
    const auto& a = s.points[s.triangles[t][0]];
    const auto& b = s.points[s.triangles[t][1]];
    const auto& c = s.points[s.triangles[t][2]];
    for(std::size_t i = 0; i < k; ++i) {
      double u = rng.get_double(), v = rng.get_double();
      if(u + v > 1) { u = 1 - u; v = 1 - v; }
      out.push_back(a + u * (b - a) + v * (c - a));
    }
  }
  return out;
}

struct Distances
{
  double max = 0, mean = 0;
};

Distances distances(const std::vector<K::Point_3>& samples, const Oracle& to)
{
  std::vector<double> d(samples.size());
  VI::internal::parallel_for_ranges(samples.size(), 256, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) d[i] = CGAL::to_double(to.distance(samples[i]));
  });
  Distances r;
  for(double x : d) { r.max = (std::max)(r.max, x); r.mean += x; }
  if(!d.empty()) r.mean /= double(d.size());
  return r;
}

long euler(const VI::Mesh_facts& f) { return long(f.vertices) - long(f.edges) + long(f.faces); }

int run(const std::vector<std::string>& args)
{
  const varimp::Arguments a(args, {{"--samples", 1}, {"--threads", 1}}, {});
  a.expect_positional(2, "REF_MESH and OTHER_MESH");
  const long n = a.integer("--samples", 200000);
  if(n <= 0) throw varimp::Usage_error("--samples must be positive");
  const long threads = a.integer("--threads", 0);
  if(threads < 0) throw varimp::Usage_error("--threads must not be negative");
  const VI::internal::Thread_limit limit{int(threads)};

  const Soup ref = VI::read_triangle_soup<K>(a.positional()[0]);
  const Soup other = VI::read_triangle_soup<K>(a.positional()[1]);
  const Oracle ref_oracle(ref), other_oracle(other);
  const double diag = CGAL::to_double(ref_oracle.diagonal());
  if(!(diag > 0)) throw VI::Invalid_input_error("the reference mesh has a zero bounding-box diagonal");

  const std::vector<K::Point_3> ref_samples = surface_samples(ref, std::size_t(n));
  const std::vector<K::Point_3> other_samples = surface_samples(other, std::size_t(n));
  const Distances r2o = distances(ref_samples, other_oracle);
  const Distances o2r = distances(other_samples, ref_oracle);

  using varimp::json_number;
  std::cout << "{\n  \"diag\": " << json_number(diag)
            << ",\n  \"hausdorff_ref_to_other\": " << json_number(r2o.max / diag)
            << ",\n  \"hausdorff_other_to_ref\": " << json_number(o2r.max / diag)
            << ",\n  \"mean_ref_to_other\": " << json_number(r2o.mean / diag)
            << ",\n  \"mean_other_to_ref\": " << json_number(o2r.mean / diag)
            << ",\n  \"euler_ref\": " << euler(ref.facts) << ",\n  \"euler_other\": " << euler(other.facts)
            << ",\n  \"components_ref\": " << ref.facts.components
            << ",\n  \"components_other\": " << other.facts.components
            << ",\n  \"closed_ref\": " << (ref.facts.closed ? "true" : "false")
            << ",\n  \"closed_other\": " << (other.facts.closed ? "true" : "false")
            << ",\n  \"faces_ref\": " << ref.facts.faces << ",\n  \"faces_other\": " << other.facts.faces
            << ",\n  \"samples_ref\": " << ref_samples.size() << ",\n  \"samples_other\": " << other_samples.size()
            << "\n}\n";
  return 0;
}

const varimp::Register_command reg("compare",
  {"  varimp compare REF_MESH OTHER_MESH [--samples N] [--threads T]\n"
   "      JSON: two-sided Hausdorff and mean distances (fractions of REF's diagonal, from every vertex plus\n"
   "      about N area-uniform points per surface, default 200000), Euler characteristic, components,\n"
   "      closedness (after welding coincident vertices); works on broken meshes (soups) too",
   run});

} // namespace
