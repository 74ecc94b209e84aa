// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The mesh check of a function that passed its measurements: the zero set meshed as the user will
// mesh it (the mesher comes from make_variational_implicit() as a callback), every vertex measured
// against the input, and, where the input has a topology to keep, the mesh's Euler characteristic
// and components against the input's, with probes that find where a wrong topology lies.

#ifndef CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_CHECK_H
#define CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_CHECK_H

#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_context.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Fitting_measure.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Measurement.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/Thin_parts.h>
#include <CGAL/Variational_implicit_3/internal/Fitting/topology_to_keep.h>
#include <CGAL/Variational_implicit_3/internal/Point_hash_grid.h>
#include <CGAL/Variational_implicit_3/internal/Soup_topology.h>
#include <CGAL/Variational_implicit_3/internal/parallel.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Variational_implicit_3 {
namespace internal {

template <class Oracle>
class Zero_set_check
{
  typedef Fitting_context<Oracle> Context;
  typedef typename Oracle::Point_3 Point_3;
  typedef typename Context::Clock Clock;

public:
  /// A checked mesh farther than this many tolerances from an input sample misses it: the mesh lies
  /// up to a quarter tolerance (its facet distance) from the zero set it approximates.
  static constexpr double missed_input_fraction = 1.25;

  /// `keep`: the topology the checked meshes must keep, if any (Fitting_topology::kept).
  Zero_set_check(const Context& context, const Fitting_measure<Oracle>& measure, Zero_set_mesher mesher, const Topology_to_keep& keep)
    : c_(context), measure_(measure), mesher_(std::move(mesher)), keep_(keep), thin_parts_(context)
  {}

  /// Whether there is a mesh check at all.
  bool enabled() const { return bool(mesher_) && c_.options.mesh_check(); }

  /// Meshes `model` (into points() and triangles()) and measures every vertex against the input into
  /// `m`: vertices beyond select_fraction * tol join the zero-set errors (they become constraints
  /// with their exact signed distance). False if the mesher found nothing to mesh.
  bool mesh_and_measure(const Cubic_rbf_model& model, Measurement& m)
  {
    Fitting_report& report = c_.report;
    ++report.mesh_checks;
    points_.clear();
    triangles_.clear();
    x_.clear();
    closest_.clear();
    mesher_error_.clear();
    const auto t_mesh = Clock::now();
    try {
      mesher_(model, points_, triangles_, c_.stop.flag(), max_facets(model));
    } catch(const Interrupted_error&) {
      report.seconds_mesh_check += Context::seconds_since(t_mesh);
      throw;
    } catch(const Resource_error& e) {  // beyond max_facets()
      record_mesher_failure(e.what());
    } catch(const Numerical_error& e) {  // the mesher failed: the fit keeps its best function
      record_mesher_failure(e.what());
    } catch(const Error&) {  // nothing the mesher could mesh
      points_.clear();
      triangles_.clear();
    }
    report.seconds_mesh_check += Context::seconds_since(t_mesh);
    if(points_.empty()) return false;
    std::vector<Point_3> q;
    q.reserve(points_.size());
    for(const auto& p : points_) {
      q.push_back(Point_3(p[0], p[1], p[2]));
      x_.push_back(c_.normalize(q.back()));
    }
    closest_ = measure_.zero_set_points(x_, q, m);
    return true;
  }

  /// Why the last mesh check had no mesh although f may enclose a volume (the mesher failed, or its
  /// mesh grew beyond the bound); empty if it had one, or if f had nothing to mesh.
  const std::string& mesher_error() const { return mesher_error_; }

  /// The last checked mesh: vertices (user coordinates) and triangles.
  std::vector<std::array<double, 3>>& points() { return points_; }
  std::vector<std::array<std::size_t, 3>>& triangles() { return triangles_; }

  /// The topology of the input and of a checked mesh, and whether they agree where the input has a
  /// topology to keep (see Fitting_topology).
  Fitting_topology topology_of(const std::vector<std::array<double, 3>>& points,
                               const std::vector<std::array<std::size_t, 3>>& triangles) const
  {
    Fitting_topology t;
    t.input_euler = c_.report.input.euler_characteristic();
    t.input_components = c_.report.input.components;
    t.input_holes = c_.report.input.boundary_loops;
    t.to_keep = keep_.keep;
    if(keep_.of_union) {
      t.union_euler = keep_.of_union->euler;
      t.union_components = keep_.of_union->components;
    }
    if(triangles.empty()) return t;
    const Soup_topology mesh = analyze_soup(points.size(), [&](std::size_t i) { return points[i]; }, triangles);
    t.result_meshed = true;
    t.result_euler = mesh.euler_characteristic(triangles.size());
    t.result_components = mesh.number_of_components;
    if(keep_.keep) t.kept = t.keeps(t.result_euler, t.result_components);
    return t;
  }

  /// The last checked mesh's topology against the input's (into `m`) and, where they differ, where:
  /// a handle through a wall thinner than the tolerance, or a bridge across such a gap, has every
  /// vertex within the tolerance of the input, so the distances pass it. The midpoints of the
  /// input's thin parts are probed (Thin_parts): where f's sign is not the oracle's, the probe
  /// becomes a topology error (a constraint with its exact signed distance), and the places
  /// reported are where they lie (else the vertices whose normal lies across the input's; else the
  /// places of the last check that found any: two spheres a hundredth of a tolerance apart kept a
  /// bridge that earlier checks' constraints had moved between the probes).
  void check_topology(const Current_function& f, Measurement& m)
  {
    const Fitting_topology t = topology_of(points_, triangles_);
    m.topology_kept = t.kept;
    if(t.kept != false) return;
    std::vector<Fitting_error_location> found;
    const std::vector<Fitting_error_location> across = probe_across(f, m, found);
    thin_parts_.probe(f, m, found);
    for(const auto& l : c_.spread_worst(found.empty() ? across : std::move(found))) m.topology_places.push_back(l.point);
    if(m.topology_places.empty()) m.topology_places = last_places_;
    else last_places_ = m.topology_places;
  }

  /// The input against a checked mesh of f (user coordinates; into `m`): its samples' distances to
  /// the mesh (input_to_mesh()) give `m.max_input_to_mesh`. The measurement sees f = 0 where the zero set
  /// passes and bounds the samples' distance to it, but the mesh can still miss a part of the input.
  /// A sample farther than missed_input_fraction tolerances is probed a third and two thirds of a
  /// tolerance on both sides along the input's normal and along f's gradient. Where the input's
  /// normal has the inside behind and the outside in front (the input bounds a solid a third of a
  /// tolerance thick there), the mesh misses a part a solid can follow: the sample raises
  /// `m.max_error` and goes into `m.missed_input`, and the probes' exact signed distances become
  /// topology constraints. Elsewhere the input is a fold or a fin of no volume, or a wall or a slit
  /// narrower than a third of a tolerance, which the surface of a solid cannot follow there (horse:
  /// two fins at single vertices, 0.27% and 0.14% of the diagonal long, which every mesh missed, and
  /// whose constraints only moved the fit's errors elsewhere; beast: slits of its mouth, less than a
  /// quarter of a tolerance wide, 0.36% deep): the sample goes into
  /// `m.unfollowable_input`, which the report states but which does not fail the check.
  void measure_input(const Current_function& f, const std::vector<std::array<double, 3>>& points,
                     const std::vector<std::array<std::size_t, 3>>& triangles, Measurement& m) const
  {
    if(triangles.empty()) return;
    const Input_distances in = input_to_mesh(points, triangles);
    const double tol = c_.tol;
    std::vector<std::size_t> far;
    for(std::size_t i = 0; i < in.d.size(); ++i) {
      m.max_input_to_mesh = (std::max)(m.max_input_to_mesh, in.d[i]);
      if(in.d[i] > missed_input_fraction * tol) far.push_back(i);
    }
    if(far.empty()) return;
    std::stable_sort(far.begin(), far.end(), [&](std::size_t a, std::size_t b) { return in.d[a] > in.d[b]; });
    // Samples `spacing` apart are probed, farthest first: a tolerance, or as much more as keeps them
    // to max_missed_probes; the others take the verdict of the probed one within the spacing.
    double spacing = tol;
    std::vector<std::size_t> probed;  // indices in in.samples; their positions are their ids in `taken`
    Point_hash_grid taken = spread(in.samples, far, spacing, probed);
    while(probed.size() > max_missed_probes) taken = spread(in.samples, far, spacing *= 2, probed);
    static constexpr std::array<double, 4> steps{{-2.0 / 3, -1.0 / 3, 1.0 / 3, 2.0 / 3}};  // tolerances
    struct Probe
    {
      Vec3 p;
      std::size_t sample;  // the probed sample it belongs to, by position in `probed`
      int side;            // along the normal: -1 behind, +1 in front; 0 along f's gradient
    };
    std::vector<Probe> probes;
    for(std::size_t k = 0; k < probed.size(); ++k) {
      const Surface_sample& x = in.samples[probed[k]];
      const Value_and_gradient g = f(x.p);
      const double gn = g.gradient_norm();
      for(double s : steps) {
        probes.push_back(Probe{add_scaled(x.p, s * tol, x.n), k, s < 0 ? -1 : 1});
        if(gn > 0) probes.push_back(Probe{add_scaled(x.p, s * tol / gn, Vec3{{g.gx, g.gy, g.gz}}), k, 0});
      }
    }
    std::vector<Vec3> at(probes.size());
    for(std::size_t j = 0; j < probes.size(); ++j) at[j] = probes[j].p;
    const auto t_oracle = Clock::now();
    const auto answers = c_.oracle.queries(c_.user(at));
    c_.report.seconds_oracle += Context::seconds_since(t_oracle);
    std::vector<char> inside_behind(probed.size(), 0), outside_in_front(probed.size(), 0);
    std::vector<char> valid(probes.size(), 0);
    for(std::size_t j = 0; j < probes.size(); ++j) {
      const Probe& q = probes[j];
      const auto& a = answers[j];
      if(Oracle::is_ambiguous(a.oriented_winding_number) || c_.near_rim(q.p)) continue;
      valid[j] = 1;
      if(q.side < 0 && a.inside) inside_behind[q.sample] = 1;
      if(q.side > 0 && !a.inside) outside_in_front[q.sample] = 1;
    }
    auto followable = [&](std::size_t k) { return inside_behind[k] && outside_in_front[k]; };
    for(std::size_t j = 0; j < probes.size(); ++j)
      if(valid[j] && followable(probes[j].sample)) {
        const double d = CGAL::to_double(answers[j].distance) / c_.diagonal;
        m.topology_errors.emplace_back(probes[j].p, answers[j].inside ? -d : d);
      }
    for(const std::size_t i : far) {
      const Surface_sample& x = in.samples[i];
      const std::size_t k = taken.closest_within(x.p, spacing);
      if(followable(k)) {
        m.missed_input.emplace_back(x.p, in.d[i]);
        m.max_error = (std::max)(m.max_error, in.d[i]);
      } else m.unfollowable_input.emplace_back(x.p, in.d[i]);
    }
  }

  /// The input's samples and their distances to a mesh, as fractions of the diagonal.
  struct Input_distances
  {
    std::vector<Surface_sample> samples;
    std::vector<double> d;
  };

  /// The input against a mesh (given in user coordinates): 20,000 random samples and every vertex
  /// (up to 100,000), each to its closest point of the mesh (an AABB tree of its triangles). The
  /// samples' |f| / |grad f| gives the distance to first order only, which means nothing where the
  /// zero set has gone: a plate half a tolerance thick ended with a mesh of a small part of it (its
  /// input up to 90% of the diagonal away) while its samples said 12%. Samples near a hole's rim
  /// count as in the measurement (0 where they do not). The mesh has at least one triangle.
  Input_distances input_to_mesh(const std::vector<std::array<double, 3>>& points,
                                const std::vector<std::array<std::size_t, 3>>& triangles) const
  {
    typedef typename Oracle::Geom_traits Gt;
    typedef typename Gt::Triangle_3 Triangle_3;
    typedef CGAL::AABB_triangle_primitive<Gt, typename std::vector<Triangle_3>::const_iterator> Primitive;
    typedef CGAL::AABB_tree<CGAL::AABB_traits<Gt, Primitive>> Tree;
    const auto t_oracle = Clock::now();
    std::vector<Triangle_3> faces;
    faces.reserve(triangles.size());
    for(const auto& t : triangles) {
      auto p = [&](std::size_t k) { return Point_3(points[t[k]][0], points[t[k]][1], points[t[k]][2]); };
      faces.emplace_back(p(0), p(1), p(2));
    }
    Tree tree(faces.begin(), faces.end());
    tree.accelerate_distance_queries();
    std::mt19937_64 rng(c_.options.seed());
    Input_distances in;
    in.samples = c_.sampler->random_samples(20000, rng);
    const std::vector<Surface_sample> v = c_.sampler->vertex_samples(100000, rng);
    in.samples.insert(in.samples.end(), v.begin(), v.end());
    in.d.assign(in.samples.size(), 0.0);
    parallel_for_ranges(in.samples.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i)
        if(c_.sample_counts(in.samples[i].p))
          in.d[i] = std::sqrt(CGAL::to_double(tree.squared_distance(c_.user(in.samples[i].p)))) / c_.diagonal;
    });
    c_.report.seconds_mesh_check += Context::seconds_since(t_oracle);
    return in;
  }

private:
  // `samples[i]`, i in `indices` in that order, each kept unless within `spacing` of one kept before
  // (into `kept`, stopping once it holds more than max_missed_probes), and a grid of the kept ones
  // whose ids are their positions in `kept`.
  static Point_hash_grid spread(const std::vector<Surface_sample>& samples, const std::vector<std::size_t>& indices, double spacing,
                                std::vector<std::size_t>& kept)
  {
    Point_hash_grid taken(spacing);
    kept.clear();
    for(const std::size_t i : indices) {
      if(taken.has_point_within(samples[i].p, spacing)) continue;
      taken.insert(samples[i].p, kept.size());
      kept.push_back(i);
      if(kept.size() > max_missed_probes) break;
    }
    return taken;
  }

  // The mesher stopped without a mesh: the check fails (the fit ends as "mesh_check_failed" with its
  // best function) and the report says why, on one line.
  void record_mesher_failure(const std::string& why)
  {
    points_.clear();
    triangles_.clear();
    mesher_error_ = why;
    const std::string warning = "a mesh check failed: " + why;
    std::vector<std::string>& w = c_.report.warnings;
    if(std::find(w.begin(), w.end(), warning) == w.end()) w.push_back(warning);
  }

  // A bound on a checked mesh's size, so that a zero set Surface_mesher cannot finish (the bowl of
  // benchmark/README.md ran for 927 s) ends the fit as "mesh_check_failed" instead of running on.
  // At facet distance d, Surface_mesher makes about area / (3.2 r d) facets where the surface's
  // radius of curvature is r: the shared meshes' checks took 13-26 facets per area / d, a surface of
  // nothing but needles a tolerance thick about 300: 1,000 leaves room for both, and stops a runaway
  // at a few million facets (Surface_mesher holds about 1.4 KB a facet: `varimp mesh` of a fitted
  // cheburashka peaked at 175 MB for 79,000 facets and 254 MB for 137,000). The facet size (1/50 of
  // the sphere's diameter) keeps the count from falling further as d grows (about 5,000 facets per
  // unit area), so the bound stops falling at d = 0.01 (100,000 per unit area): an unconverged
  // fit's checks mesh at a quarter of its error.
  double max_facets(const Cubic_rbf_model& model) const
  {
    const double d = 0.25 * model.tolerance;  // the check's facet distance (default_facet_distance()), normalized
    return 1000 * c_.sampler->total_area() / (std::max)(1e-9, (std::min)(d, 0.01));
  }

  // A handle's or a bridge's normals lie across the input's, and a bubble along a sheet has them
  // reversed. The vertices whose normal (f's gradient) is more than 60 degrees from the input's
  // normal at their closest point (returned) are probed an eighth, a quarter and half a tolerance
  // from the zero set on both sides, and a probe becomes a topology error where f's sign is not the
  // oracle's inside a thin part of the input: the sign changes again within a tolerance beyond it,
  // away from its closest point. Without that condition the probes also catch the zero set lying
  // within the tolerance but off the input, and their dense constraints gave cheburashka handles.
  std::vector<Fitting_error_location> probe_across(const Current_function& f, Measurement& m, std::vector<Fitting_error_location>& found)
  {
    const double tol = c_.tol;
    static constexpr std::array<double, 6> steps{{0.125, 0.25, 0.5, -0.125, -0.25, -0.5}};  // tolerances
    std::vector<Vec3> direction(x_.size());  // f's gradient, unit
    std::vector<double> cosine(x_.size());  // its cosine with the input's normal
    parallel_for_ranges(x_.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = b; i < e; ++i) {
        const Value_and_gradient g = f(x_[i]);
        const double gn = g.gradient_norm();
        direction[i] = gn > 0 ? Vec3{{g.gx / gn, g.gy / gn, g.gz / gn}} : Vec3{{0, 0, 0}};
        cosine[i] = gn > 0 ? dot(direction[i], c_.sampler->normal(closest_[i].second)) : 1.0;
      }
    });
    std::vector<Fitting_error_location> across;
    std::vector<Vec3> probes;
    for(std::size_t i = 0; i < x_.size(); ++i) {
      if(!(cosine[i] < 0.5)) continue;
      across.push_back(Fitting_error_location{points_[i], 1 - cosine[i]});
      for(double s : steps) probes.push_back(add_scaled(x_[i], s * tol, direction[i]));
    }
    // Wrongly signed probes, then the point a tolerance beyond each, away from its closest point.
    const std::vector<Point_3> q = c_.user(probes);
    const auto t_oracle = Clock::now();
    const auto answers = c_.oracle.queries(q);
    const auto nearest = c_.oracle.closest_points(q);
    c_.report.seconds_oracle += Context::seconds_since(t_oracle);
    std::vector<double> fv(probes.size());
    parallel_for_ranges(probes.size(), 256, [&](std::size_t b, std::size_t e) {
      for(std::size_t j = b; j < e; ++j) fv[j] = f.value(probes[j]);
    });
    std::vector<std::size_t> wrong;
    std::vector<Point_3> beyond;
    for(std::size_t j = 0; j < probes.size(); ++j) {
      const auto& a = answers[j];
      if(Oracle::is_ambiguous(a.oriented_winding_number) || c_.near_rim(probes[j]) || (fv[j] < 0) == a.inside) continue;
      const Vec3 away = sub(probes[j], c_.normalize(nearest[j].first));
      const double len = norm(away);
      if(!(len > 0)) continue;
      wrong.push_back(j);
      beyond.push_back(c_.user(add_scaled(probes[j], tol / len, away)));
    }
    const auto beyond_inside = c_.oracle.are_inside(beyond);
    std::vector<char> vertex_found(across.size(), 0);
    for(std::size_t k = 0; k < wrong.size(); ++k) {
      const std::size_t j = wrong[k];
      if((beyond_inside[k] != 0) == answers[j].inside) continue;  // no other sheet within a tolerance
      const double d = CGAL::to_double(answers[j].distance) / c_.diagonal;
      m.topology_errors.emplace_back(probes[j], answers[j].inside ? -d : d);
      vertex_found[j / steps.size()] = 1;
    }
    for(std::size_t k = 0; k < across.size(); ++k)
      if(vertex_found[k]) found.push_back(across[k]);
    return across;
  }

  static constexpr std::size_t max_missed_probes = 512;  // the topology constraints' budget is smaller

  const Context& c_;
  const Fitting_measure<Oracle>& measure_;
  Zero_set_mesher mesher_;
  Topology_to_keep keep_;
  Thin_parts<Oracle> thin_parts_;
  std::string mesher_error_;  // mesher_error()
  std::vector<std::array<double, 3>> last_places_;  // the last topology places found (check_topology())
  std::vector<std::array<double, 3>> points_;  // the last check's mesh
  std::vector<std::array<std::size_t, 3>> triangles_;
  std::vector<Vec3> x_;  // its vertices, normalized, and their closest points of the input
  std::vector<typename Oracle::Point_and_triangle> closest_;
};

} // namespace internal
} // namespace Variational_implicit_3
} // namespace CGAL

#endif // CGAL_VARIATIONAL_IMPLICIT_3_INTERNAL_ZERO_SET_CHECK_H
