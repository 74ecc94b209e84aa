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
// exactly-coincident vertices; where REF is closed but its sheets cross, the topology OTHER should have is the
// solid's they bound, as the fit judges it (internal/union_topology.h). With --away-from-holes R the Hausdorff distances are also given without
// what lies within R of REF's holes (its boundary edges): REF's points there, and OTHER's points whose
// closest point of REF is there or which lie nearer a cap over one of REF's holes (a fan over its rim)
// than to REF — the caps that close REF's holes.
#include "cli.h"
#include "command.h"
#include "json.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Variational_implicit_3/Fitting_options.h>
#include <CGAL/Variational_implicit_3/Mesh_oracle_3.h>
#include <CGAL/Variational_implicit_3/read_triangle_soup.h>
#include <CGAL/Variational_implicit_3/internal/Point_hash_grid.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Surface_sampler.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/hole_caps.h>
#include <CGAL/Variational_implicit_3/internal/Oracle/Closest_point_tree.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/separating_triangles.h>
#include <CGAL/Variational_implicit_3/internal/union_topology.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>
#include <CGAL/Variational_implicit_3/internal/thread_limit.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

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
  double max_away = 0;  // max over the points that count away from REF's holes
};

// A soup's holes: points within `radius` of a boundary edge (a hole's rim), and points nearer a
// cap over a hole (internal/Fitting/hole_caps.h) than a given distance.
class Rim
{
public:
  Rim(const Soup& s, double radius) : radius_(radius), grid_(radius)
  {
    std::vector<VI::internal::Vec3> points;
    points.reserve(s.points.size());
    for(const K::Point_3& p : s.points) points.push_back({{p.x(), p.y(), p.z()}});
    const VI::internal::Surface_sampler sampler(points, s.triangles, std::vector<signed char>(s.triangles.size(), 1));
    for(const auto& p : sampler.boundary_points(radius / 4)) grid_.insert(p);
    edges_ = sampler.number_of_boundary_edges();
    const VI::internal::Hole_caps caps = VI::internal::hole_caps(points, sampler);
    caps_.build(caps.points, caps.triangles);  // no triangle without a hole: then nothing is over one
  }
  bool near(const K::Point_3& p) const { return edges_ > 0 && grid_.has_point_within({{p.x(), p.y(), p.z()}}, radius_); }
  /// Whether `p` lies nearer a cap over a hole than `distance`.
  bool over_hole(const K::Point_3& p, double distance) const
  {
    const double q[3] = {p.x(), p.y(), p.z()};
    double on_cap[3];
    std::size_t triangle;
    return caps_.closest(q, on_cap, triangle) < distance * distance;
  }
  std::size_t edges() const { return edges_; }

private:
  double radius_;
  VI::internal::Point_hash_grid grid_;
  VI::internal::Closest_point_tree caps_;
  std::size_t edges_ = 0;
};

// Distances from `samples` to the surface of `to`. With a rim, a sample of REF counts away from the
// holes unless it lies near a rim; a sample of OTHER (`to` is REF) unless its closest point of REF
// lies near a rim or it lies nearer a cap over one of REF's holes than to REF: the middle of a wide
// hole's cap is nearer a wall than the rim (beetle's open bottom, 0.36 x 0.88 of its diagonal: a
// fan over it lies up to 17.7% of the diagonal from the input where its closest input point is
// not within 1% of a rim).
Distances distances(const std::vector<K::Point_3>& samples, const Oracle& to, const Rim* rim, bool to_is_ref)
{
  std::vector<double> d(samples.size());
  std::vector<char> counts(samples.size(), 1);
  VI::internal::parallel_for_ranges(samples.size(), 256, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i) {
      if(rim && to_is_ref) {
        const K::Point_3 c = to.closest_point(samples[i]).first;
        d[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(samples[i], c)));
        counts[i] = !rim->near(c) && !rim->over_hole(samples[i], d[i]);
      } else {
        d[i] = CGAL::to_double(to.distance(samples[i]));
        if(rim) counts[i] = !rim->near(samples[i]);
      }
    }
  });
  Distances r;
  for(std::size_t i = 0; i < d.size(); ++i) {
    r.max = (std::max)(r.max, d[i]);
    r.mean += d[i];
    if(counts[i]) r.max_away = (std::max)(r.max_away, d[i]);
  }
  if(!d.empty()) r.mean /= double(d.size());
  return r;
}

// Where REF is a closed manifold whose sheets cross (faces with the inside on both sides take more
// than the fit allows), the topology of the solid they bound, as the fit judges it
// (internal/union_topology.h); empty elsewhere, or where the autorefinement cannot resolve them.
std::optional<VI::internal::Union_topology> solid_topology(const Oracle& ref, const VI::Mesh_facts& facts, double diag)
{
  if(!facts.closed_manifold()) return std::nullopt;
  std::vector<VI::internal::Vec3> points;  // scaled to a unit diagonal, as the fit's
  for(const K::Point_3& p : ref.points()) points.push_back({{p.x() / diag, p.y() / diag, p.z() / diag}});
  const auto user = [diag](const VI::internal::Vec3& u) { return K::Point_3(u[0] * diag, u[1] * diag, u[2] * diag); };
  // The fit's test at its default tolerance, and its areas (of the separating faces, of all).
  const double offset = VI::internal::separating_test_offset(VI::Fitting_options().tolerance());
  const VI::internal::Surface_sampler s(points, ref.triangles(), ref.triangle_signs(),
                                        VI::internal::separating_triangles(ref, points, user, offset));
  if(s.total_area() - s.area() <= VI::internal::inner_sheets_area * s.total_area()) return std::nullopt;
  return VI::internal::union_topology(ref.points(), VI::internal::oriented_triangles(ref.triangles(), ref.triangle_signs()),
                                      s.area() * diag * diag, s.total_area() * diag * diag);
}

// Whether OTHER has REF's Euler characteristic and components (or those of the solid REF's crossing
// sheets bound, `solid`), as JSON: null where REF is open or non-manifold (its topology is then not
// a surface's to keep).
varimp::Json topology_kept(const VI::Mesh_facts& ref, const std::optional<VI::internal::Union_topology>& solid,
                           const VI::Mesh_facts& other)
{
  if(!ref.closed_manifold()) return nullptr;
  const long euler = solid ? solid->euler : ref.euler_characteristic();
  const std::size_t components = solid ? solid->components : ref.components;
  return euler == other.euler_characteristic() && components == other.components;
}

int run(const std::vector<std::string>& args)
{
  const varimp::Arguments a(args, {{"--samples", 1}, {"--threads", 1}, {"--away-from-holes", 1}}, {});
  a.expect_positional(2, "REF_MESH and OTHER_MESH");
  const long n = a.integer("--samples", 200000);
  if(n <= 0) throw varimp::Usage_error("--samples must be positive");
  const double away = a.real("--away-from-holes", 0.0);
  if(!(away >= 0 && away < 1)) throw varimp::Usage_error("--away-from-holes must lie in [0, 1) (a fraction of REF's diagonal)");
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
  const std::unique_ptr<Rim> rim = away > 0 ? std::make_unique<Rim>(ref, away * diag) : nullptr;
  const std::optional<VI::internal::Union_topology> solid = solid_topology(ref_oracle, ref.facts, diag);
  const Distances r2o = distances(ref_samples, other_oracle, rim.get(), false);
  const Distances o2r = distances(other_samples, ref_oracle, rim.get(), true);

  varimp::Json j{{"diag", diag},
                 {"hausdorff_ref_to_other", r2o.max / diag},
                 {"hausdorff_other_to_ref", o2r.max / diag},
                 {"mean_ref_to_other", r2o.mean / diag},
                 {"mean_other_to_ref", o2r.mean / diag},
                 {"euler_ref", ref.facts.euler_characteristic()},
                 {"euler_other", other.facts.euler_characteristic()},
                 {"components_ref", ref.facts.components},
                 {"components_other", other.facts.components},
                 {"union_euler_ref", solid ? varimp::Json(solid->euler) : varimp::Json(nullptr)},
                 {"union_components_ref", solid ? varimp::Json(solid->components) : varimp::Json(nullptr)},
                 {"topology_kept", topology_kept(ref.facts, solid, other.facts)},
                 {"closed_ref", ref.facts.closed},
                 {"closed_other", other.facts.closed},
                 {"faces_ref", ref.facts.faces},
                 {"faces_other", other.facts.faces},
                 {"samples_ref", ref_samples.size()},
                 {"samples_other", other_samples.size()}};
  if(rim) {
    j["away_from_holes"] = away;
    j["boundary_edges_ref"] = rim->edges();
    j["hausdorff_ref_to_other_away_from_holes"] = r2o.max_away / diag;
    j["hausdorff_other_to_ref_away_from_holes"] = o2r.max_away / diag;
  }
  std::cout << varimp::json_text(j) << "\n";
  return 0;
}

const varimp::Register_command reg("compare",
  {"  varimp compare REF_MESH OTHER_MESH [--samples N] [--threads T] [--away-from-holes R]\n"
   "      JSON: two-sided Hausdorff and mean distances (fractions of REF's diagonal, from every vertex plus\n"
   "      about N area-uniform points per surface, default 200000), Euler characteristic, components,\n"
   "      closedness (after welding coincident vertices), and topology_kept (both agree; null where REF\n"
   "      is open or non-manifold); where REF is closed but its sheets cross, union_euler_ref and\n"
   "      union_components_ref give the topology of the solid they bound (CGAL's autorefinement, null\n"
   "      where it cannot resolve them), which topology_kept then asks of OTHER; works on broken meshes\n"
   "      (soups) too.\n"
   "      --away-from-holes R adds both Hausdorff distances without what lies within R (a fraction of\n"
   "      REF's diagonal) of REF's boundary edges: REF's points there, and OTHER's points whose closest\n"
   "      point of REF is there or which lie nearer a fan over one of REF's holes than to REF (the caps\n"
   "      over REF's holes)",
   run});

} // namespace
