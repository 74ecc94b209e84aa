// SPDX-License-Identifier: GPL-3.0-or-later
// make_variational_implicit: convergence within the tolerance on procedural and real meshes, genus
// and components preserved through meshing, inside-out and open inputs, determinism, caps, bad options.
#include "shapes.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Variational_implicit_3/mesh_implicit_surface.h>
#include <CGAL/make_variational_implicit.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <thread>

using namespace varimp_test;
namespace VI = CGAL::Variational_implicit_3;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef VI::Mesh_oracle_3<Soup, Kernel> Oracle;
typedef CGAL::Variational_implicit_function_3<Kernel> Function;

namespace {

Function fit(const Soup& s, const VI::Fitting_options& o, VI::Fitting_report& r)
{
  const Oracle oracle(s);
  return CGAL::make_variational_implicit(oracle, o, &r);
}

std::size_t components(const Mesh& m)
{
  auto fcc = const_cast<Mesh&>(m).add_property_map<Mesh::Face_index, std::size_t>("f:cc").first;
  const std::size_t n = CGAL::Polygon_mesh_processing::connected_components(m, fcc);
  const_cast<Mesh&>(m).remove_property_map(fcc);
  return n;
}

long euler(const Mesh& m) { return long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces()); }

// A shared real mesh, and why a test on it cannot run here ("" if it can): the shared meshes may be
// absent (the suite must still run without them), and VARIMP_TEST_QUICK leaves out the fits that
// take `length` (null: a test that stays short when quick).
std::string shared_mesh(const char* name) { return std::string(VARIMP_TEST_MESHES_DIR) + "/" + name; }
std::string skip_reason(const std::string& path, const char* length)
{
  if(!std::ifstream(path)) return std::string("shared test meshes not found at ") + VARIMP_TEST_MESHES_DIR;
  if(length && std::getenv("VARIMP_TEST_QUICK")) return std::string(length) + "; run without VARIMP_TEST_QUICK";
  return "";
}

// The loop leaves the grid and the zero set's points out of a measurement (max_zero_set_error NaN)
// only while the samples fail on their own, three iterations in a row at most, never at the end of
// a converged fit.
void expect_zero_set_measured_when_it_counts(const VI::Fitting_report& r, double tolerance)
{
  std::size_t left_out = 0;
  for(const VI::Fitting_iteration& it : r.iterations) {
    if(!std::isnan(it.max_zero_set_error)) {
      left_out = 0;
      continue;
    }
    ++left_out;
    EXPECT_LE(left_out, 3u) << "iteration " << it.iteration;
    EXPECT_TRUE(it.max_surface_error > tolerance || it.sign_errors > 0) << "iteration " << it.iteration << " could pass unmeasured";
    EXPECT_FALSE(it.mesh_checked) << "iteration " << it.iteration;
  }
  if(r.converged) EXPECT_FALSE(std::isnan(r.iterations.back().max_zero_set_error));
}

// Meshes f at the default criteria and checks that it is one closed sphere-like surface.
Mesh expect_one_closed_sphere(const Function& f)
{
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(components(m), 1u);
  EXPECT_EQ(euler(m), 2);
  return m;
}

} // namespace

TEST(Fitting, TorusConvergesAndKeepsItsGenus)
{
  const Soup t = torus(1.0, 0.35, 64, 32);
  VI::Fitting_report r;
  const Function f = fit(t, VI::Fitting_options().tolerance(2e-3), r);
  EXPECT_TRUE(r.converged) << r.stop_reason << " max error " << r.max_error;
  EXPECT_EQ(r.stop_reason, "converged");
  EXPECT_LE(r.max_error, 2e-3);
  EXPECT_EQ(r.sign_errors, 0u);
  ASSERT_FALSE(r.iterations.empty());
  EXPECT_EQ(r.iterations.back().centers, f.number_of_centers());
  EXPECT_EQ(r.centers, f.number_of_centers());
  // The zero set passes near the mesh vertices, f < 0 in the tube and > 0 in the hole and outside.
  const double d = r.diagonal;
  for(const auto& p : t.points) EXPECT_LT(std::abs(f(p)), 3e-3 * d);
  EXPECT_LT(f(Kernel::Point_3(1, 0, 0)), -0.2);
  EXPECT_GT(f(Kernel::Point_3(0, 0, 0)), 0.2);
  EXPECT_GT(f(Kernel::Point_3(2, 2, 0)), 0.5);
  // Near the surface f approximates the signed distance.
  EXPECT_NEAR(f(Kernel::Point_3(1.35 + 0.02, 0, 0)), 0.02, 3e-3 * d);

  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(components(m), 1u);
  EXPECT_EQ(euler(m), 0) << "genus 1 expected";
  const Oracle truth(t);
  for(auto v : m.vertices()) ASSERT_LT(truth.distance(m.point(v)), 3e-3 * d);
}

// Past the dense limit the fit goes on with the iterative solver (warm-started): same convergence,
// same topology, interpolation residuals far below the tolerance.
TEST(Fitting, IterativeSolvesPastTheDenseLimit)
{
  const Soup t = torus(1.0, 0.35, 64, 32);
  VI::Fitting_report r;
  const Function f = fit(t, VI::Fitting_options().tolerance(2e-3).dense_limit(600), r);
  EXPECT_TRUE(r.converged) << r.stop_reason << " max error " << r.max_error;
  EXPECT_GT(r.centers, 600u);
  std::size_t iterative = 0;
  for(const auto& it : r.iterations) {
    EXPECT_EQ(it.solver_iterations > 0, it.centers > 600) << "iteration " << it.iteration;
    if(it.solver_iterations > 0) ++iterative;
    EXPECT_LT(it.interpolation_residual, 1e-7);
  }
  EXPECT_GE(iterative, 1u);
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(euler(m), 0) << "genus 1 expected";
  const Oracle truth(t);
  for(auto v : m.vertices()) ASSERT_LT(truth.distance(m.point(v)), 3e-3 * r.diagonal);
}

TEST(Fitting, SeparateComponentsAreAllFoundAndMeshed)
{
  const Soup two = merged(sphere(1.0, 24), sphere(0.6, 20, Kernel::Point_3(3.5, 0.5, 0)));
  VI::Fitting_report r;
  const Function f = fit(two, VI::Fitting_options().tolerance(2e-3), r);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_EQ(f.inner_points().size(), 2u);
  for(const auto& p : f.inner_points()) EXPECT_LT(f(p), 0);
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_EQ(components(m), 2u);
  EXPECT_EQ(euler(m), 4);
}

// Two closed spheres that overlap, as a soup: the caps inside the other sphere bound nothing (the
// inside on both sides). The fit follows the union's boundary and leaves them out, so the result is
// one closed surface with no wall or bubble inside.
TEST(Fitting, OverlappingPartsGiveTheUnionWithoutInnerWalls)
{
  const Soup s = merged(sphere(1.0, 32), sphere(0.8, 28, Kernel::Point_3(1.1, 0, 0)));
  VI::Fitting_report r;
  // (The union's concave crease where the spheres meet cannot be followed to a tight tolerance by a
  // smooth function: convergence is not what is tested.)
  const Function f = fit(s, VI::Fitting_options().tolerance(5e-3).max_iterations(12), r);
  EXPECT_GT(r.inner_triangles, s.triangles.size() / 10);  // the caps
  EXPECT_LT(r.inner_triangles, s.triangles.size() / 2);
  // Where the inner caps cross the x axis (0.3 and 1.0) f is clearly negative, not zero (measured
  // about -0.05: f is smooth, not a distance, deep inside; constraints on the caps would pin it to 0).
  for(double x : {0.25, 0.3, 1.0, 1.05}) EXPECT_LT(f(Kernel::Point_3(x, 0, 0)), -0.02) << x;
  // One closed surface: no bubble or wall inside. Its genus is not asserted: the concave crease
  // where the spheres meet is where the zero set can pinch into a handle (Euler 0 on some machines'
  // rounding, and at 7e-3 even in a converged fit), which a check of distances does not see; the
  // topology check of the thin-walls issue is what must catch it.
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(components(m), 1u);
  const Oracle truth(s);
  for(auto v : m.vertices()) ASSERT_LT(truth.distance(m.point(v)), 0.03 * r.diagonal) << m.point(v);
}

// Two spheres half a tolerance apart. A fit that followed only distances merged them across the
// gap (one component with handles, Euler -8 at 1e-3, every vertex within the tolerance); the
// topology check sees the mesh's topology differ from the input's, finds the merged patches at the
// midpoints of the gap and opens it.
TEST(Fitting, ThinGapBetweenTwoPartsStaysOpen)
{
  const double tol = 2e-3, diagonal = std::sqrt(24.0);  // the two spheres' box: 4 x 2 x 2
  const double gap = 0.5 * tol * diagonal;
  const Soup two = merged(sphere(1.0, 32), sphere(1.0, 32, Kernel::Point_3(2 + gap, 0, 0)));
  VI::Fitting_report r;
  const Function f = fit(two, VI::Fitting_options().tolerance(tol), r);
  EXPECT_TRUE(r.converged) << r.stop_reason << " max error " << r.max_error;
  EXPECT_EQ(r.topology.input_euler, 4);
  EXPECT_EQ(r.topology.input_components, 2u);
  ASSERT_TRUE(r.topology.kept.has_value());
  EXPECT_TRUE(*r.topology.kept) << "Euler " << r.topology.result_euler << ", components " << r.topology.result_components;
  EXPECT_TRUE(r.topology.places.empty());
  EXPECT_GT(f(Kernel::Point_3(1 + gap / 2, 0, 0)), 0);  // the gap is open between the spheres' nearest points
  ASSERT_FALSE(r.iterations.empty());
  for(const auto& it : r.iterations) EXPECT_EQ(it.topology_kept.has_value(), it.mesh_checked) << "iteration " << it.iteration;
  EXPECT_EQ(r.iterations.back().topology_kept, std::optional<bool>(true));
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_EQ(components(m), 2u);
  EXPECT_EQ(euler(m), 4);
}

// A torus and a ball through its tube: a closed manifold whose sheets cross. As a surface it has two
// components and Euler characteristic 2 (0 + 2); the solid it bounds is one ring (0, one
// component), whose topology the checked meshes keep: the autorefined union's, not the sheets'.
// Without it, such inputs kept no topology at all (CGAL's camel converged with 11 stray handles).
// The tolerance is coarse because the crossings are concave creases, which an r^3 sum rounds.
TEST(Fitting, CrossingSheetsKeepTheTopologyOfTheirUnion)
{
  const Soup ring = merged(torus(1.0, 0.3, 48, 16), sphere(0.5, 24, Kernel::Point_3(1, 0, 0)));
  VI::Fitting_report r;
  const Function f = fit(ring, VI::Fitting_options().tolerance(1e-2), r);
  EXPECT_TRUE(r.converged) << r.stop_reason << " max error " << r.max_error;
  EXPECT_GT(r.inner_triangles, 0u);  // the torus inside the ball and the ball inside the torus
  EXPECT_EQ(r.topology.input_euler, 2);
  EXPECT_EQ(r.topology.input_components, 2u);
  ASSERT_TRUE(r.topology.union_euler.has_value());
  EXPECT_EQ(*r.topology.union_euler, 0);
  EXPECT_EQ(r.topology.union_components, std::optional<std::size_t>(1));
  EXPECT_TRUE(r.topology.to_keep);
  ASSERT_TRUE(r.topology.kept.has_value());
  EXPECT_TRUE(*r.topology.kept) << "Euler " << r.topology.result_euler << ", components " << r.topology.result_components;
  EXPECT_FALSE(r.topology.keeps(2, 2));  // the sheets' own topology is not the solid's
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_EQ(components(m), 1u);
  EXPECT_EQ(long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces()), 0);
  EXPECT_LT(f(Kernel::Point_3(1, 0, 0.45)), 0);  // inside the ball, outside the torus's tube
}

// Three bars of one width crossing (a jack): where they cross, faces of two bars lie in one plane,
// which CGAL 5.5's autorefinement does not resolve (nor triple crossings: beast). The union's
// topology is then unknown, and the fit keeps none rather than a wrong one.
TEST(Fitting, SheetsTheAutorefinementCannotResolveKeepNoTopology)
{
  const Soup jack = merged(merged(box(Kernel::Point_3(-1, -0.2, -0.2), Kernel::Point_3(1, 0.2, 0.2), 4),
                                  box(Kernel::Point_3(-0.2, -1, -0.2), Kernel::Point_3(0.2, 1, 0.2), 4)),
                           box(Kernel::Point_3(-0.2, -0.2, -1), Kernel::Point_3(0.2, 0.2, 1), 4));
  VI::Fitting_report r;
  fit(jack, VI::Fitting_options().tolerance(2e-2).max_iterations(2), r);
  EXPECT_GT(r.inner_triangles, 0u);
  EXPECT_FALSE(r.topology.union_euler.has_value());
  EXPECT_FALSE(r.topology.to_keep);
  EXPECT_FALSE(r.topology.kept.has_value());
}

// Two spheres a hundredth of a tolerance apart: constraints cannot keep a gap that thin open, and
// the fit must say so rather than converge: the topology not kept, the fit not converged, and a
// place at the gap.
TEST(Fitting, HandleThatCannotBeRemovedIsReportedAtItsPlace)
{
  const double tol = 2e-3, diagonal = std::sqrt(24.0);
  const double gap = 1e-5 * diagonal;
  const Soup two = merged(sphere(1.0, 32), sphere(1.0, 32, Kernel::Point_3(2 + gap, 0, 0)));
  VI::Fitting_report r;
  fit(two, VI::Fitting_options().tolerance(tol), r);
  EXPECT_FALSE(r.converged) << r.stop_reason;
  ASSERT_TRUE(r.topology.kept.has_value());
  EXPECT_FALSE(*r.topology.kept);
  ASSERT_FALSE(r.topology.places.empty());
  EXPECT_LE(r.topology.places.size(), 10u);
  double nearest = std::numeric_limits<double>::infinity();
  for(const auto& p : r.topology.places)
    nearest = (std::min)(nearest, std::sqrt(CGAL::squared_distance(Kernel::Point_3(p[0], p[1], p[2]), Kernel::Point_3(1 + gap / 2, 0, 0))));
  EXPECT_LT(nearest, 0.02 * r.diagonal);
}

// The seed's constraints, as the solver gets them (internal: the selection alone, no solve), in
// the input's units.
struct Constraints_recorder
{
  std::vector<VI::internal::Vec3> points;
  std::vector<double> values;
  void add_constraints(const std::vector<VI::internal::Vec3>& p, const std::vector<double>& v)
  {
    points.insert(points.end(), p.begin(), p.end());
    values.insert(values.end(), v.begin(), v.end());
  }
};

Constraints_recorder seed_constraints(const Oracle& oracle, const VI::Fitting_options& o, VI::Fitting_report& r)
{
  VI::internal::Fitting_context<Oracle> c(oracle, o, r);
  const VI::internal::Surface_sampler sampler(c.points, oracle.triangles(), oracle.triangle_signs());
  c.set_sampler(sampler, true);
  VI::internal::Constraint_selection<Oracle> selection(c);
  selection.seed();
  Constraints_recorder out;
  selection.take_pending(out);
  for(auto& p : out.points) p = VI::internal::Fitting_context<Oracle>::to_array(c.user(p));
  for(double& v : out.values) v *= c.diagonal;
  return out;
}

// A plate a thousandth of its diagonal thick is too thin for an inward offset (the smallest tried,
// 0.00125 of the diagonal at the default offset, crosses its other sheet): its surface points get
// a pair on their normal, and the inner point of each pair lies inside the plate, no deeper than
// its midplane, valued by its exact signed distance. A box as thick as it is wide gets none: near
// its edges an inward offset comes near the other face, but crosses no sheet (a version that paired
// every offset which never fitted gave it one, and pulled f towards 0 inside overlapping parts).
TEST(ConstraintSelection, WallsTooThinForAnOffsetGetPairsBesideTheSurface)
{
  const double tol = 2e-3, diagonal = std::sqrt(8.0);  // the plate's box: 2 x 2 x (thin)
  const double t = 1e-3 * diagonal;
  const Oracle plate(box(Kernel::Point_3(-1, -1, -t / 2), Kernel::Point_3(1, 1, t / 2), 12));
  VI::Fitting_report r;
  const Constraints_recorder c = seed_constraints(plate, VI::Fitting_options().tolerance(tol).thickening(0), r);
  EXPECT_GT(r.thin_pairs, 100u);  // most of the seed's 300 points lie on the plate's faces
  EXPECT_EQ(r.thickened, 0u);
  std::size_t inside = 0;
  for(std::size_t i = 0; i < c.points.size(); ++i) {
    const Kernel::Point_3 p(c.points[i][0], c.points[i][1], c.points[i][2]);
    if(std::abs(p.x()) > 1 - t || std::abs(p.y()) > 1 - t) continue;  // the rim: its distances are the sides'
    const double exact = CGAL::to_double(plate.signed_distance(p));
    EXPECT_NEAR(c.values[i], exact, 1e-9 * diagonal) << "constraint " << i;
    if(c.values[i] < 0) {
      ++inside;
      EXPECT_GE(c.values[i], -t / 2 * (1 + 1e-9)) << "constraint " << i << " beyond the midplane";
    }
  }
  EXPECT_GT(inside, 100u);
  // A pair takes two centres where an offset took one: under a low centre cap the seed's 20 points
  // with their offsets and pairs made 64 constraints (measured) before pairs kept to the cap.
  VI::Fitting_report capped;
  EXPECT_LE(seed_constraints(plate, VI::Fitting_options().tolerance(tol).max_centers(60), capped).points.size(), 60u);
  EXPECT_GT(capped.thin_pairs, 0u);
  VI::Fitting_report thick;
  seed_constraints(Oracle(box(Kernel::Point_3(-1, -1, -1), Kernel::Point_3(1, 1, 1), 12)), VI::Fitting_options().tolerance(tol), thick);
  EXPECT_EQ(thick.thin_pairs, 0u);
  EXPECT_EQ(thick.thickened, 0u);
}

// Thickening (the default): the wall's sheets move apart, so every constraint near the plate's
// faces is valued as if the plate were thicker, by the same amount (the plate is as thin
// everywhere), within `thickening()` tolerances and half its thickness. A gap as thin between two
// slabs gets its pairs but stays as wide: nothing there moves.
TEST(ConstraintSelection, ThinWallsAreThickenedAndThinGapsLeftAsWide)
{
  const double tol = 2e-3, diagonal = std::sqrt(8.0);
  const double t = 1e-3 * diagonal, most = 0.4 * tol * diagonal;
  // Each constraint's value less the exact signed distance, over the plate's faces (away from the rim).
  const auto moves = [&](const Oracle& o, const Constraints_recorder& c, double z) {
    std::vector<double> out;
    for(std::size_t i = 0; i < c.points.size(); ++i) {
      const Kernel::Point_3 p(c.points[i][0], c.points[i][1], c.points[i][2]);
      if(std::abs(p.x()) > 1 - 2 * t || std::abs(p.y()) > 1 - 2 * t || std::abs(p.z() - z) > 2 * t) continue;
      out.push_back(c.values[i] - CGAL::to_double(o.signed_distance(p)));
    }
    return out;
  };
  const Oracle plate(box(Kernel::Point_3(-1, -1, -t / 2), Kernel::Point_3(1, 1, t / 2), 12));
  VI::Fitting_report r;
  const std::vector<double> wall = moves(plate, seed_constraints(plate, VI::Fitting_options().tolerance(tol), r), 0);
  EXPECT_GT(r.thickened, 100u);
  EXPECT_LE(r.thickened, r.thin_pairs);
  EXPECT_GT(r.max_thickening, 0);
  EXPECT_LE(r.max_thickening * r.diagonal, most * (1 + 1e-9));
  EXPECT_FALSE(r.thickened_places.empty());
  ASSERT_GT(wall.size(), 100u);
  const double shift = *std::min_element(wall.begin(), wall.end());
  EXPECT_LT(shift, -0.25 * t) << "the wall is made thicker";
  EXPECT_GE(shift, -(std::min)(most, t / 2) * (1 + 1e-9));
  std::size_t moved = 0;
  for(double m : wall) {
    EXPECT_TRUE(std::abs(m) < 1e-9 * diagonal || std::abs(m - shift) < 1e-9 * diagonal) << m;
    moved += std::abs(m - shift) < 1e-9 * diagonal;
  }
  EXPECT_GT(moved, 100u);
  // Two slabs a plate's thickness apart: the gap between them.
  const Soup lower = box(Kernel::Point_3(-1, -1, -0.5 - t / 2), Kernel::Point_3(1, 1, -t / 2), 12);
  const Soup upper = box(Kernel::Point_3(-1, -1, t / 2), Kernel::Point_3(1, 1, 0.5 + t / 2), 12);
  const Oracle slabs(merged(lower, upper));
  VI::Fitting_report g;
  const std::vector<double> gap = moves(slabs, seed_constraints(slabs, VI::Fitting_options().tolerance(tol), g), 0);
  EXPECT_GT(g.thin_pairs, 20u);
  EXPECT_EQ(g.thickened, 0u);
  ASSERT_FALSE(gap.empty());
  for(double m : gap) EXPECT_NEAR(m, 0, 1e-9 * diagonal) << "a constraint in the gap moved";
}

// A fit stopped short is judged on the mesh it returns, both ways: its error is at least every
// input vertex's distance to that mesh, whatever its samples' first-order distances say. A plate
// thinner than the tolerance, after one round, has a zero set of a small part of it: its samples
// said 22% where the plate lay up to 93% of the diagonal from the mesh (measured).
TEST(Fitting, StoppedShortReportsTheInputsDistanceToItsMesh)
{
  const double thickness = 0.5e-3 * std::sqrt(8.0);  // half a tolerance of its diagonal
  const Soup s = box(Kernel::Point_3(-1, -1, -thickness / 2), Kernel::Point_3(1, 1, thickness / 2), 12);
  VI::Fitting_report r;
  fit(s, VI::Fitting_options().max_iterations(1), r);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.stop_reason, "max_iterations");
  ASSERT_FALSE(r.surface_triangles.empty());
  Soup mesh;
  for(const auto& p : r.surface_points) mesh.points.push_back(Kernel::Point_3(p[0], p[1], p[2]));
  mesh.triangles = r.surface_triangles;
  const Oracle returned(mesh);
  double farthest = 0;
  for(const auto& p : s.points) farthest = (std::max)(farthest, CGAL::to_double(returned.distance(p)) / r.diagonal);
  EXPECT_GE(r.input_to_mesh, farthest * (1 - 1e-9));
  EXPECT_GE(r.max_error, r.input_to_mesh);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_DOUBLE_EQ(r.worst.front().error, r.max_error);  // the farthest point, first
}

// `triangles` without those with a vertex beyond x = cut (a cap of a closed surface), the hole
// closed by a fan over its rim: a closed mesh of the same topology whose every vertex is one of the
// given ones, which misses the cap. The rim, and so the fan, lies nowhere beyond the cut, whatever
// the mesher's vertices.
void replace_cap_by_fan(const std::vector<std::array<double, 3>>& points, std::vector<std::array<std::size_t, 3>>& triangles, double cut)
{
  auto beyond = [&](const std::array<std::size_t, 3>& t) { return points[t[0]][0] > cut || points[t[1]][0] > cut || points[t[2]][0] > cut; };
  triangles.erase(std::remove_if(triangles.begin(), triangles.end(), beyond), triangles.end());
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(const auto& t : triangles)
    for(int k = 0; k < 3; ++k) edges.insert({t[k], t[(k + 1) % 3]});
  std::map<std::size_t, std::size_t> next;  // along the rim: the directed edges without a twin
  for(const auto& [a, b] : edges)
    if(!edges.count({b, a})) next[a] = b;
  ASSERT_GE(next.size(), 3u);
  std::vector<std::size_t> rim{next.begin()->first};
  while(next.at(rim.back()) != rim.front()) rim.push_back(next.at(rim.back()));
  ASSERT_EQ(rim.size(), next.size());  // one loop
  for(std::size_t i = 1; i + 1 < rim.size(); ++i) triangles.push_back({{rim[0], rim[i + 1], rim[i]}});
}

// The mesh check measures the input against the mesh too: a mesh whose every vertex lies on the
// input can still miss part of it (horse: fins every mesh missed, 0.27% from a converged fit's
// mesh). Here the check's mesher replaces the far cap of the second of two balls by a fan over its
// rim: the same topology, every vertex on the zero set. Each checked iteration counts the cap's
// distance, the fit does not converge, and the report's worst place and its input_to_mesh say where
// and how far.
TEST(Fitting, MeshThatMissesInputFailsTheCheck)
{
  const Soup two = merged(sphere(1.0, 24), sphere(1.0, 24, Kernel::Point_3(4, 0, 0)));
  const Oracle oracle(two);
  const VI::internal::Zero_set_mesher without_cap = [](const VI::Cubic_rbf_model& model, std::vector<std::array<double, 3>>& points,
                                                      std::vector<std::array<std::size_t, 3>>& triangles,
                                                      const std::atomic<bool>* cancel, double max_facets) {
    VI::internal::mesh_zero_set_for_check(model, points, triangles, cancel, max_facets);
    replace_cap_by_fan(points, triangles, 4.5);
  };
  VI::Fitting_report r;
  VI::internal::fit_cubic_rbf(oracle, VI::Fitting_options().tolerance(2e-3), r, without_cap);
  EXPECT_FALSE(r.converged) << r.stop_reason;
  const double missed = 0.4 / r.diagonal;  // the cap's pole is 0.5 from the fan
  std::size_t checked = 0;
  for(const VI::Fitting_iteration& it : r.iterations)
    if(it.mesh_checked) {
      ++checked;
      EXPECT_EQ(it.topology_kept, std::optional<bool>(true)) << "iteration " << it.iteration;
      EXPECT_GE(it.max_error, missed) << "iteration " << it.iteration;
    }
  EXPECT_GE(checked, 2u);
  EXPECT_GE(r.input_to_mesh, missed);
  EXPECT_GE(r.max_error, r.input_to_mesh);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_GT(r.worst.front().point[0], 4.5);  // on the cap
}

// A closed lens over [x0, x0 + 2] x [-1, 1], its two sheets joined at the rim, thickness h at the
// centre: nowhere does it enclose a solid thicker than h, not even at its rim, which is a fold of
// no thickness (as a fin of the input is).
Soup lens(double x0, double h, int n)
{
  Soup s;
  auto bulge = [&](int i, int j) {
    const double u = 2.0 * i / n - 1, v = 2.0 * j / n - 1;
    return 0.5 * h * (1 - u * u) * (1 - v * v);
  };
  std::vector<std::size_t> top((n + 1) * (n + 1)), bottom(top.size());
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j) {
      const std::size_t k = std::size_t(i * (n + 1) + j);
      const double x = x0 + 2.0 * i / n, y = 2.0 * j / n - 1;
      top[k] = s.points.size();
      s.points.push_back(Kernel::Point_3(x, y, bulge(i, j)));
      const bool rim = i == 0 || j == 0 || i == n || j == n;
      bottom[k] = rim ? top[k] : s.points.size();
      if(!rim) s.points.push_back(Kernel::Point_3(x, y, -bulge(i, j)));
    }
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      const std::size_t a = std::size_t(i * (n + 1) + j), b = a + std::size_t(n + 1), c = b + 1, d = a + 1;
      s.triangles.push_back({{top[a], top[b], top[c]}});
      s.triangles.push_back({{top[a], top[c], top[d]}});
      s.triangles.push_back({{bottom[a], bottom[c], bottom[b]}});
      s.triangles.push_back({{bottom[a], bottom[d], bottom[c]}});
    }
  return s;
}

// Which input a checked mesh may miss: none that a solid can follow. The check's mesher here keeps
// the first ball of three parts: a lens a fifth of a tolerance thick, which encloses no solid a
// third of a tolerance thick anywhere (as a fold or a fin of no volume), and a second ball, which
// does. The ball's samples fail the check, and the probes beside them become constraints; the
// lens's are only reported.
TEST(ZeroSetCheck, InputMissedWhereASolidCanFollowItFailsTheCheck)
{
  typedef VI::internal::Fitting_context<Oracle> Context;
  const double tol = 2e-3, diagonal = std::sqrt(64.0 + 4 + 4);
  const Soup first = sphere(1.0, 24);
  const Soup parts = merged(merged(first, lens(2, 0.2 * tol * diagonal, 16)), sphere(1.0, 24, Kernel::Point_3(6, 0, 0)));
  const Oracle oracle(parts);
  ASSERT_NEAR(std::sqrt(CGAL::squared_distance(Kernel::Point_3(oracle.bbox().xmin(), oracle.bbox().ymin(), oracle.bbox().zmin()),
                                               Kernel::Point_3(oracle.bbox().xmax(), oracle.bbox().ymax(), oracle.bbox().zmax()))),
              diagonal, 0.01 * diagonal);
  const VI::internal::Zero_set_mesher first_ball = [&](const VI::Cubic_rbf_model&, std::vector<std::array<double, 3>>& points,
                                                      std::vector<std::array<std::size_t, 3>>& triangles, const std::atomic<bool>*, double) {
    points.clear();
    for(const auto& p : first.points) points.push_back({{p.x(), p.y(), p.z()}});
    triangles = first.triangles;
  };
  const VI::Fitting_options o = VI::Fitting_options().tolerance(tol);
  VI::Fitting_report r;
  Context c(oracle, o, r);
  const VI::internal::Surface_sampler sampler(c.points, oracle.triangles(), oracle.triangle_signs());
  c.set_sampler(sampler, false);
  VI::internal::Fitting_measure<Oracle> measure(c);
  VI::internal::Zero_set_check<Oracle> check(c, measure, first_ball, VI::internal::Topology_to_keep());
  VI::Cubic_rbf_model model;  // f = 0: the probes go along the input's normals only
  model.tolerance = tol;
  VI::internal::Measurement m;
  ASSERT_TRUE(check.mesh_and_measure(model, m));
  check.measure_input(VI::internal::Current_function::of(model), check.points(), check.triangles(), m);
  auto x = [&](const VI::internal::Vec3& u) { return c.user(u).x(); };
  EXPECT_NEAR(m.max_input_to_mesh, 6.0 / diagonal, 0.01);  // the second ball's far pole, 6 from the first ball
  ASSERT_FALSE(m.missed_input.empty());
  for(const auto& [p, d] : m.missed_input) {
    EXPECT_GT(x(p), 4.9);  // on the second ball
    EXPECT_GT(d, 1.25 * tol);
  }
  EXPECT_GE(m.max_error, m.missed_input.front().second);
  ASSERT_FALSE(m.unfollowable_input.empty());
  for(const auto& [p, d] : m.unfollowable_input) {
    EXPECT_GT(x(p), 1.99);  // on the lens
    EXPECT_LT(x(p), 4.01);
  }
  ASSERT_FALSE(m.topology_errors.empty());
  for(const auto& [p, d] : m.topology_errors) {
    EXPECT_GT(x(p), 4.9);
    EXPECT_LE(std::abs(d), tol);  // a probe's exact distance: within two thirds of a tolerance
  }
}

// A hollow ball (outer sphere outward, inner one inward: a solid with a cavity) and the same with a
// ball loose in the cavity: the fit keeps the cavity and the ball, every part meshed.
TEST(Fitting, HollowSolidsKeepTheirCavitiesAndLooseParts)
{
  const Soup hollow = merged(sphere(1.0, 24), reversed(sphere(0.7, 20)));
  const Soup with_ball = merged(hollow, sphere(0.3, 12));
  for(const Soup* s : {&hollow, &with_ball}) {
    const bool ball = s == &with_ball;
    VI::Fitting_report r;
    const Function f = fit(*s, VI::Fitting_options().tolerance(3e-3), r);
    EXPECT_TRUE(r.converged) << r.stop_reason << " max error " << r.max_error;
    EXPECT_EQ(r.inner_triangles, 0u);  // the cavity's sheet separates: it is followed
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    EXPECT_EQ(r.input.orientation, VI::Mesh_orientation::with_cavities);
    EXPECT_EQ(r.input.cavities, 1u);
    ASSERT_EQ(r.parts.size(), ball ? 3u : 2u);
    EXPECT_EQ(f.inner_points().size(), r.parts.size());
    for(const auto& p : f.inner_points()) EXPECT_LT(f(p), 0);
    EXPECT_GT(f(Kernel::Point_3(0.4, 0, 0)), 0.05);  // in the cavity
    EXPECT_LT(f(Kernel::Point_3(0.85, 0, 0)), -0.05); // in the wall
    EXPECT_EQ(f(Kernel::Point_3(0, 0, 0)) < 0, ball);
    Mesh m;
    VI::mesh_implicit_surface(f, m);
    EXPECT_TRUE(CGAL::is_closed(m));
    EXPECT_EQ(components(m), r.parts.size());
    EXPECT_EQ(euler(m), ball ? 6 : 4);
    const Oracle truth(*s);
    for(auto v : m.vertices()) ASSERT_LT(truth.distance(m.point(v)), 4e-3 * r.diagonal) << m.point(v);
  }
}

// Under the per-component rule the cavity is an orientation mistake: filled, and the fit warns that
// the inner shell, now with the inside on both sides, bounds nothing.
TEST(Fitting, ShellThatBoundsNothingIsWarnedAbout)
{
  const Soup hollow = merged(sphere(1.0, 24), reversed(sphere(0.7, 20)));
  VI::Fitting_report r;
  fit(hollow, VI::Fitting_options().tolerance(5e-3).mesh_check(false).max_iterations(3), r);
  EXPECT_TRUE(r.warnings.empty());
  const Oracle per(hollow, VI::Mesh_oracle_options().orientation(VI::Orientation_handling::per_component));
  VI::Fitting_report q;
  CGAL::make_variational_implicit(per, VI::Fitting_options().tolerance(5e-3).mesh_check(false).max_iterations(3), &q);
  ASSERT_EQ(q.warnings.size(), 1u);
  EXPECT_NE(q.warnings[0].find("closed shell 1"), std::string::npos) << q.warnings[0];
  EXPECT_EQ(q.orientation, VI::Orientation_handling::per_component);
  EXPECT_GT(q.inner_triangles, 0u);
}

TEST(Fitting, InsideOutInputGivesTheSameInside)
{
  const Soup s = reversed(sphere(1.0, 24));
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options().tolerance(2e-3), r);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(f(Kernel::Point_3(0, 0, 0)), -0.5);
  EXPECT_GT(f(Kernel::Point_3(0, 0, 1.5)), 0.3);
}

TEST(Fitting, OpenInputGivesAClosedSurfaceThatFollowsItAwayFromTheHole)
{
  Soup s = sphere(1.0, 24);
  // Punch a hole: drop the triangles around the north pole.
  std::vector<std::array<std::size_t, 3>> kept;
  for(const auto& t : s.triangles) {
    double z = 0;
    for(std::size_t v : t) z += s.points[v].z() / 3;
    if(z < 0.93) kept.push_back(t);
  }
  s.triangles = kept;
  std::vector<Kernel::Point_3> used;  // drop unreferenced points as the reader would
  std::vector<std::size_t> remap(s.points.size(), std::size_t(-1));
  for(auto& t : s.triangles)
    for(auto& v : t) {
      if(remap[v] == std::size_t(-1)) { remap[v] = used.size(); used.push_back(s.points[v]); }
      v = remap[v];
    }
  s.points = used;
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options().tolerance(2e-3), r);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_FALSE(r.input.closed);
  EXPECT_EQ(r.topology.input_euler, 1);  // a disc
  ASSERT_TRUE(r.topology.result_meshed);
  EXPECT_EQ(r.topology.result_euler, 2);  // the sphere that caps the hole
  EXPECT_EQ(r.topology.input_holes, 1u);
  EXPECT_EQ(r.topology.kept, std::optional<bool>(true));  // the disc closed by a disc
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(components(m), 1u);
  const Oracle truth(s);
  for(auto v : m.vertices())
    if(m.point(v).z() < 0.8) ASSERT_LT(truth.distance(m.point(v)), 3e-3 * r.diagonal) << m.point(v);
}

namespace {
// The distances from the vertices of `s` to the mesh of f (closed), as fractions of `diagonal`.
std::vector<double> vertex_distances_to_mesh(const Soup& s, const Function& f, double diagonal)
{
  Mesh m;
  VI::mesh_implicit_surface(f, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  const VI::Mesh_oracle_3<Mesh> result(m);
  std::vector<double> d;
  for(const auto& p : s.points) d.push_back(CGAL::to_double(result.distance(p)) / diagonal);
  return d;
}

// The largest distances from the vertices of an open tube of height 2 (open_tube) to the mesh of f,
// as fractions of `diagonal`: at its ends' rims, and elsewhere.
std::pair<double, double> tube_rim_and_wall_distances(const Soup& tube, const Function& f, double diagonal)
{
  const std::vector<double> d = vertex_distances_to_mesh(tube, f, diagonal);
  double rim = 0, wall = 0;
  for(std::size_t i = 0; i < d.size(); ++i) {
    double& worst = std::abs(std::abs(tube.points[i].z()) - 1.0) < 1e-9 ? rim : wall;
    worst = (std::max)(worst, d[i]);
  }
  return {rim, wall};
}
} // namespace

// The input's own surface is followed up to its holes' rims, where it must turn into the caps: an
// open tube's ends. Before, samples within 1% of the diagonal of a rim did not count, and the tube's
// rims lay 2.7 tolerances from the result.
TEST(Fitting, OpenInputIsFollowedUpToItsHolesRims)
{
  const Soup s = open_tube(1.0, 2.0, 32, 16);
  const double tol = 2e-3;
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options().tolerance(tol), r);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_EQ(r.input.boundary_loops, 2u);
  EXPECT_EQ(r.topology.input_euler, 0);  // an annulus
  EXPECT_EQ(r.topology.input_holes, 2u);
  EXPECT_EQ(r.topology.result_euler, 2);  // capped at both ends: a sphere
  EXPECT_EQ(r.topology.kept, std::optional<bool>(true));
  const auto [rim, wall] = tube_rim_and_wall_distances(s, f, r.diagonal);
  EXPECT_LT(wall, 1.5 * tol);
  EXPECT_LT(rim, 1.5 * tol);
  RecordProperty("rim_in_tolerances", std::to_string(rim / tol));
}

// A pinched vertex changes nothing there: the same tube with two triangles of its middle row taken
// out, which meet at one vertex only (two fans of faces around it: not manifold, so there is no
// topology to keep), is still followed up to its ends' rims. Before, a non-manifold input's samples
// within 1% of the diagonal of a rim did not count.
TEST(Fitting, PinchedOpenInputIsFollowedUpToItsHolesRims)
{
  const int n = 32, m = 16;
  Soup s = open_tube(1.0, 2.0, n, m);
  // Quad (i, j) holds triangles 2 (i n + j) and 2 (i n + j) + 1; the first of quad (i, j) has
  // corners (i, j), (i, j + 1), (i + 1, j + 1): those of quads (m/2 - 1, n - 1) and (m/2, 0) share
  // the vertex (m/2, 0).
  s.triangles.erase(s.triangles.begin() + 2 * ((m / 2 - 1) * n + n - 1));
  s.triangles.erase(s.triangles.begin() + 2 * (m / 2) * n);
  const double tol = 2e-3;
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options().tolerance(tol), r);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_GE(r.input.non_manifold_vertices, 1u);
  EXPECT_FALSE(r.topology.kept.has_value());
  const auto [rim, wall] = tube_rim_and_wall_distances(s, f, r.diagonal);
  EXPECT_LT(wall, 1.5 * tol);
  EXPECT_LT(rim, 1.5 * tol);
  RecordProperty("rim_in_tolerances", std::to_string(rim / tol));
}

// A hole as wide as the input: a roof (half an open tube) spans one rim, its lower edges and arched
// ends, and the cap over it is the fit's own. The middle of that cap lies closer to the roof than
// to the rim, with an ambiguous winding number, and beyond the open ends f is small where the
// input is far: before, both counted, and the fit stalled at 21% of the diagonal after 8 rounds.
TEST(Fitting, AHoleAsWideAsTheInputIsCappedFreely)
{
  const Soup s = half_tube(1.0, 3.0, 24, 24);
  const double tol = 2e-3;
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options().tolerance(tol), r);
  EXPECT_TRUE(r.converged) << r.stop_reason;
  EXPECT_EQ(r.input.boundary_loops, 1u);
  EXPECT_EQ(r.topology.input_euler, 1);   // a disc
  EXPECT_EQ(r.topology.result_euler, 2);  // closed by its cap
  EXPECT_EQ(r.topology.kept, std::optional<bool>(true));
  const std::vector<double> d = vertex_distances_to_mesh(s, f, r.diagonal);
  const double farthest = *std::max_element(d.begin(), d.end());
  EXPECT_LT(farthest, 1.5 * tol);
  RecordProperty("input_to_mesh_in_tolerances", std::to_string(farthest / tol));
}

TEST(Fitting, SameSeedSameBitsAndThreadCountsAgree)
{
  const Soup t = torus(1.0, 0.4, 40, 20);
  VI::Fitting_report r1, r2, r3;
  const auto o = VI::Fitting_options().tolerance(5e-3).seed(7).max_iterations(4);
  const Function a = fit(t, VI::Fitting_options(o).threads(1), r1);
  const Function b = fit(t, VI::Fitting_options(o).threads(1), r2);
  const Function c = fit(t, VI::Fitting_options(o).threads(2), r3);
  ASSERT_EQ(a.number_of_centers(), b.number_of_centers());
  EXPECT_EQ(std::memcmp(a.model().weights.data(), b.model().weights.data(), a.number_of_centers() * sizeof(double)), 0);
  EXPECT_EQ(a.model().cx, b.model().cx);
  ASSERT_EQ(a.number_of_centers(), c.number_of_centers());
  for(const auto& p : t.points) EXPECT_NEAR(a(p), c(p), 1e-9 * r1.diagonal);
}

// Convergence is confirmed on the mesh users get: the passing check's mesh comes back in the report,
// every vertex within the tolerance of the input; the fit stays reproducible with the check (the
// mesher's output depends on f alone), and the check can be switched off.
TEST(Fitting, MeshCheckConfirmsConvergenceOnTheMesh)
{
  const Soup t = torus(1.0, 0.35, 48, 24);
  const auto o = VI::Fitting_options().tolerance(3e-3).seed(3).threads(1);
  VI::Fitting_report r, again, off;
  const Function f = fit(t, o, r);
  ASSERT_TRUE(r.converged) << r.stop_reason;
  EXPECT_GE(r.mesh_checks, 1u);
  EXPECT_TRUE(r.iterations.back().mesh_checked);
  expect_zero_set_measured_when_it_counts(r, 3e-3);
  // The torus and its checked mesh: Euler characteristic 0, one component.
  EXPECT_EQ(r.topology.input_euler, 0);
  EXPECT_EQ(r.topology.input_components, 1u);
  ASSERT_TRUE(r.topology.result_meshed);
  EXPECT_EQ(r.topology.result_euler, 0);
  EXPECT_EQ(r.topology.result_components, 1u);
  ASSERT_TRUE(r.topology.kept.has_value());
  EXPECT_TRUE(*r.topology.kept);
  ASSERT_FALSE(r.surface_points.empty());
  EXPECT_GE(r.surface_triangles.size(), r.surface_points.size());
  const Oracle truth(t);
  double worst = 0;
  for(const auto& p : r.surface_points)
    worst = (std::max)(worst, CGAL::to_double(truth.distance(Kernel::Point_3(p[0], p[1], p[2]))) / r.diagonal);
  EXPECT_LE(worst, 3e-3);
  EXPECT_GE(r.max_error, worst);  // the reported error includes the mesh's
  for(const auto& tri : r.surface_triangles)
    for(std::size_t k : tri) ASSERT_LT(k, r.surface_points.size());

  const Function g = fit(t, o, again);  // same process, another heap: same bits
  ASSERT_EQ(f.number_of_centers(), g.number_of_centers());
  EXPECT_EQ(std::memcmp(f.model().weights.data(), g.model().weights.data(), f.number_of_centers() * sizeof(double)), 0);
  EXPECT_EQ(r.surface_points, again.surface_points);

  fit(t, VI::Fitting_options(o).mesh_check(false), off);
  EXPECT_TRUE(off.converged);
  EXPECT_EQ(off.mesh_checks, 0u);
  EXPECT_TRUE(off.surface_points.empty());
  EXPECT_EQ(off.topology.input_euler, 0);
  EXPECT_FALSE(off.topology.result_meshed);
  EXPECT_FALSE(off.topology.kept.has_value());  // no mesh, no verdict
}

// Progress stays alive between iterations: every phase is announced as it starts, the seconds-long
// mesh checks included.
TEST(Fitting, PhasesAreAnnouncedAsTheyStart)
{
  const Soup t = torus(1.0, 0.35, 48, 24);
  std::vector<std::string> phases;
  std::vector<std::size_t> told;  // the iterations the per-iteration callback saw
  VI::Fitting_report r;
  fit(t,
      VI::Fitting_options()
          .tolerance(3e-3)
          .phase_callback([&](const char* p) { phases.emplace_back(p); })
          .callback([&](const VI::Fitting_iteration& it) {
            told.push_back(it.iteration);
            return true;
          }),
      r);
  ASSERT_TRUE(r.converged) << r.stop_reason;
  // Every iteration reaches the callback, the converging one included.
  ASSERT_EQ(told.size(), r.iterations.size());
  for(std::size_t i = 0; i < told.size(); ++i) EXPECT_EQ(told[i], i + 1);
  ASSERT_FALSE(phases.empty());
  EXPECT_EQ(phases.front(), "solve");
  auto count = [&](const char* p) { return std::size_t(std::count(phases.begin(), phases.end(), std::string(p))); };
  EXPECT_EQ(count("solve"), r.iterations.size());
  EXPECT_EQ(count("measure"), r.iterations.size());
  EXPECT_EQ(count("mesh check"), r.mesh_checks);
  EXPECT_GE(r.mesh_checks, 1u);
  EXPECT_EQ(count("solve") + count("measure") + count("mesh check"), phases.size());
}

TEST(Fitting, CapsStopHonestly)
{
  const Soup t = torus(1.0, 0.2, 64, 24);
  VI::Fitting_report r;
  const Function f = fit(t, VI::Fitting_options().tolerance(1e-4).max_centers(200), r);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.stop_reason, "max_centers");
  EXPECT_LE(f.number_of_centers(), 200u);
  EXPECT_GT(r.max_error, 1e-4);
  EXPECT_DOUBLE_EQ(f.tolerance(), r.max_error);
  // Stopped short, it is judged on its mesh once: the reported error covers every vertex.
  EXPECT_EQ(r.mesh_checks, 1u);
  ASSERT_FALSE(r.surface_points.empty());
  const Oracle truth(t);
  double worst = 0;
  for(const auto& p : r.surface_points)
    worst = (std::max)(worst, CGAL::to_double(truth.distance(Kernel::Point_3(p[0], p[1], p[2]))) / r.diagonal);
  EXPECT_GE(r.max_error, worst);
  // Where it is off: worst first, at most 10, 2% of the diagonal apart, the largest being the error.
  ASSERT_FALSE(r.worst.empty());
  EXPECT_LE(r.worst.size(), 10u);
  EXPECT_DOUBLE_EQ(r.worst.front().error, r.max_error);
  for(std::size_t i = 0; i < r.worst.size(); ++i)
    for(std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(r.worst[j].error, r.worst[i].error);
      const auto &a = r.worst[i].point, &b = r.worst[j].point;
      EXPECT_GT(std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]), 0.02 * r.diagonal);
    }

  std::size_t calls = 0;
  VI::Fitting_report rc;
  fit(t, VI::Fitting_options().tolerance(1e-4).callback([&](const VI::Fitting_iteration& it) {
        ++calls;
        EXPECT_EQ(it.iteration, calls);
        return calls < 2;
      }), rc);
  EXPECT_EQ(calls, 2u);
  EXPECT_EQ(rc.stop_reason, "callback");
  EXPECT_EQ(rc.iterations.size(), 2u);
  EXPECT_EQ(rc.mesh_checks, 0u);  // the caller stopped it: no meshing behind its back
  EXPECT_TRUE(rc.surface_points.empty());
}

// A caller's cancel flag, raised here by the callback of the second iteration (deterministic: no
// timing), stops the fit before it selects more constraints; the result is the better of the two
// finished functions, and the report's figures are that function's.
TEST(Fitting, CancelFlagStopsWithTheBestFunctionSoFar)
{
  const Soup t = torus(1.0, 0.2, 64, 24);
  std::atomic<bool> stop{false};
  std::vector<VI::Cubic_rbf_model> models;
  VI::Fitting_report r;
  const Function f = fit(t,
                         VI::Fitting_options()
                             .tolerance(1e-4)
                             .cancel_flag(&stop)
                             .model_callback([&](const VI::Fitting_iteration&, const VI::Cubic_rbf_model& m) { models.push_back(m); })
                             .callback([&](const VI::Fitting_iteration& it) {
                               if(it.iteration == 2) stop = true;
                               return true;
                             }),
                         r);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.encloses_volume);
  ASSERT_EQ(r.iterations.size(), 2u);
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(r.mesh_checks, 0u);  // stopped: no final meshing behind the caller's back
  // The better one: the nearer to the input by its largest error or its farthest sign error.
  const auto key = [](const VI::Fitting_iteration& it) { return (std::max)(it.max_error, it.farthest_sign_error); };
  for(const auto& it : r.iterations) EXPECT_EQ(it.farthest_sign_error > 0, it.sign_errors > 0) << it.iteration;
  const std::size_t k = key(r.iterations[1]) < key(r.iterations[0]) ? 1 : 0;  // a tie keeps the first
  EXPECT_EQ(r.centers, r.iterations[k].centers);
  EXPECT_DOUBLE_EQ(r.max_error, r.iterations[k].max_error);
  EXPECT_EQ(r.sign_errors, r.iterations[k].sign_errors);
  EXPECT_DOUBLE_EQ(r.farthest_sign_error, r.iterations[k].farthest_sign_error);
  EXPECT_EQ(f.number_of_centers(), r.centers);
  EXPECT_EQ(f.model().weights, models[k].weights);
  EXPECT_DOUBLE_EQ(f.tolerance(), r.max_error);
}

// The meshers poll the flag at every evaluation: raised midway, the meshing stops at the next one
// and leaves its output as it was.
TEST(Fitting, CancelFlagStopsTheMesherMidway)
{
  std::atomic<bool> stop{false};
  std::size_t calls = 0, raise_at = 2000;
  const auto ball = [&](const Kernel::Point_3& p) {
    if(++calls == raise_at) stop = true;
    return std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z()) - 1.0;
  };
  Mesh m;
  m.add_vertex(Kernel::Point_3(5, 5, 5));
  const auto options = VI::Surface_meshing_options().facet_distance(1e-3).cancel_flag(&stop);
  EXPECT_THROW(VI::mesh_implicit_surface(ball, {{0, 0, 0}}, 1.5, {{{0, 0, 0}}}, m, options), VI::Interrupted_error);
  EXPECT_EQ(calls, raise_at);
  EXPECT_EQ(m.number_of_vertices(), 1u);
  stop = false;
  raise_at = 0;  // never again
  VI::mesh_implicit_surface(ball, {{0, 0, 0}}, 1.5, {{{0, 0, 0}}}, m, options);
  EXPECT_GT(calls, 2 * 2000u);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(euler(m), 2);
}

// Raised before the first iteration finished, there is no function to return.
TEST(Fitting, CancelFlagBeforeTheFirstIterationThrows)
{
  std::atomic<bool> stop{true};
  VI::Fitting_report r;
  EXPECT_THROW(fit(torus(1.0, 0.35, 32, 16), VI::Fitting_options().cancel_flag(&stop), r), VI::Interrupted_error);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_TRUE(r.iterations.empty());
  EXPECT_GT(r.input.faces, 0u);  // the report still tells what the input was
}

// The time budget stops a phase under way, not only between iterations: here the second
// iteration's measurement, entered (through the phase callback) after the budget has passed. The
// result is the first iteration's function. Without the deadline's flag the measurement ran to its
// end and the budget stopped the fit after two iterations.
TEST(Fitting, TimeBudgetStopsThePhaseUnderWay)
{
  typedef std::chrono::steady_clock Clock;
  const double budget = 2;  // the first iteration of this torus takes a fraction of it
  std::optional<Clock::time_point> first_phase;
  int measurements = 0;
  std::vector<VI::Cubic_rbf_model> models;
  VI::Fitting_report r;
  const Function f = fit(torus(1.0, 0.35, 32, 16),
                         VI::Fitting_options()
                             .tolerance(1e-4)
                             .time_budget(budget)
                             .mesh_check(false)
                             .model_callback([&](const VI::Fitting_iteration&, const VI::Cubic_rbf_model& m) { models.push_back(m); })
                             .phase_callback([&](const char* phase) {
                               if(!first_phase) first_phase = Clock::now();  // not before the fit's start
                               if(std::strcmp(phase, "measure") == 0 && ++measurements == 2)
                                 std::this_thread::sleep_until(*first_phase + std::chrono::duration<double>(budget + 0.5));
                             }),
                         r);
  ASSERT_EQ(measurements, 2) << "the first iteration took the whole budget: the test needs a larger one";
  EXPECT_EQ(r.stop_reason, "time_budget");
  ASSERT_EQ(r.iterations.size(), 1u);
  ASSERT_EQ(models.size(), 1u);
  EXPECT_EQ(f.model().weights, models[0].weights);
  EXPECT_EQ(r.centers, r.iterations[0].centers);
}

// The deadline's flag: it forwards the caller's flag at once, and rises at the deadline only once
// armed (a fit arms it when its first iteration has a function to return).
TEST(DeadlineFlag, RisesAtTheDeadlineOnlyOnceArmed)
{
  typedef VI::internal::Deadline_flag Flag;
  const auto wait_for = [](const std::atomic<bool>* f) {
    const auto until = Flag::Clock::now() + std::chrono::seconds(20);
    while(!f->load() && Flag::Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return f->load();
  };
  {
    Flag past(nullptr, true, Flag::Clock::now());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_FALSE(past.flag()->load()) << "raised before it was armed";
    past.arm();
    EXPECT_TRUE(wait_for(past.flag()));
    EXPECT_TRUE(past.deadline_passed());
  }
  {
    std::atomic<bool> caller{false};
    Flag later(&caller, true, Flag::Clock::now() + std::chrono::hours(1));
    later.arm();
    EXPECT_NE(later.flag(), &caller);
    EXPECT_FALSE(later.flag()->load());
    caller = true;
    EXPECT_TRUE(wait_for(later.flag()));
    EXPECT_FALSE(later.deadline_passed()) << "the caller's stop is not the budget's";
  }
  {
    std::atomic<bool> caller{false};
    const Flag none(&caller, false, Flag::Clock::now());
    EXPECT_EQ(none.flag(), &caller);  // no deadline: the caller's flag itself, no thread
  }
}

// Every feature below the tolerance and the offset: the function encloses nothing, and the report
// says so instead of a small error.
TEST(Fitting, ResultThatEnclosesNothingIsReportedEmpty)
{
  Soup s = sphere(1.0, 12, Kernel::Point_3(0, 0, 0));
  const Soup far = sphere(1.0, 12, Kernel::Point_3(1e5, 0, 0));
  const std::size_t n = s.points.size();
  s.points.insert(s.points.end(), far.points.begin(), far.points.end());
  for(const auto& t : far.triangles) s.triangles.push_back({{t[0] + n, t[1] + n, t[2] + n}});
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options(), r);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.encloses_volume);
  EXPECT_TRUE(std::isinf(r.max_error)) << r.max_error;
  Mesh m;
  EXPECT_THROW(VI::mesh_implicit_surface(f, m), VI::Invalid_input_error);
}

TEST(Fitting, FaceGraphInputs)
{
  const Soup s = sphere(2.0, 16, Kernel::Point_3(10, 0, 0));
  Mesh m;
  std::vector<std::vector<std::size_t>> polygons;
  for(const auto& t : s.triangles) polygons.push_back({t[0], t[1], t[2]});
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, polygons, m);
  VI::Fitting_report r;
  const Function f = CGAL::make_variational_implicit(m, VI::Fitting_options().tolerance(3e-3), &r);
  EXPECT_EQ(r.orientation, VI::Orientation_handling::nesting);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.input.faces, s.triangles.size());
  EXPECT_LT(f(Kernel::Point_3(10, 0, 0)), -1.0);  // deep inside f is smooth, not a distance
  EXPECT_GT(r.seconds_total, 0);
}

TEST(FittingBadInput, OptionsOutOfRange)
{
  const Soup s = sphere(1.0, 8);
  VI::Fitting_report r;
  EXPECT_THROW(fit(s, VI::Fitting_options().tolerance(0), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().tolerance(-1), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().offset(0), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().thickening(-0.1), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().thickening(1), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().thickening(std::nan("")), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().time_budget(-1), r), VI::Invalid_input_error);
  EXPECT_THROW(fit(s, VI::Fitting_options().max_centers(3), r), VI::Invalid_input_error);
  try {
    fit(s, VI::Fitting_options().max_centers(10000000), r);
    FAIL() << "a 10-million centre cap was accepted";
  } catch(const VI::Resource_error& e) {
    EXPECT_NE(std::string(e.what()).find("GB"), std::string::npos) << e.what();
  }
  // An input too large for the machine is refused with the estimate, before its oracle is built.
  const double memory = VI::internal::physical_memory_bytes();
  ASSERT_GT(memory, 0);
  try {
    VI::internal::check_fitting_options(VI::Fitting_options(), std::size_t(memory / 700));
    FAIL() << "an input the memory cannot hold was accepted";
  } catch(const VI::Resource_error& e) {
    EXPECT_NE(std::string(e.what()).find("faces"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("simplify the mesh"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(VI::internal::check_fitting_options(VI::Fitting_options(), std::size_t(memory / 7200)));
}

// The fit's default dense limit follows the machine's memory: its factor's bound is at most two
// fifths of it, within [16,000, 32,000], and the memory check accepts the default fit.
TEST(Fitting, DefaultDenseLimitFollowsTheMemory)
{
  using VI::internal::dense_limit_for_memory;
  EXPECT_EQ(dense_limit_for_memory(0), 16000u);  // unknown
  EXPECT_EQ(dense_limit_for_memory(8e9), 16000u);
  EXPECT_EQ(dense_limit_for_memory(25.28e9), 28100u);
  EXPECT_EQ(dense_limit_for_memory(1e15), 32000u);
  std::size_t last = 0;
  for(double gb = 8.5; gb <= 32.5; gb += 0.5) {
    const std::size_t n = dense_limit_for_memory(gb * 1e9);
    EXPECT_GE(n, last) << gb << " GB";
    EXPECT_LE(VI::internal::Cubic_rbf_solver::bytes_for(n, n), 0.4 * gb * 1e9) << gb << " GB";
    EXPECT_GT(VI::internal::Cubic_rbf_solver::bytes_for(n + 100, n + 100), 0.4 * gb * 1e9) << gb << " GB";
    last = n;
  }
  const double memory = VI::internal::physical_memory_bytes();
  EXPECT_EQ(VI::Fitting_options().dense_limit(), dense_limit_for_memory(memory));
  EXPECT_NO_THROW(VI::internal::check_fitting_options(VI::Fitting_options()));
}

// A failed mesher (Surface_mesher raised an assertion on a mesh far from the origin, which
// mesh_implicit_surface() turns into Numerical_error, and the fit ended with neither model nor
// report) ends the fit with its best function and says why, once.
TEST(Fitting, MesherFailureEndsTheFitWithItsBestFunction)
{
  const Oracle oracle(sphere(1.0, 16));
  VI::Fitting_report r;
  std::size_t calls = 0;
  const VI::internal::Zero_set_mesher failing = [&](const VI::Cubic_rbf_model&, std::vector<std::array<double, 3>>&,
                                                    std::vector<std::array<std::size_t, 3>>&, const std::atomic<bool>*, double) {
    ++calls;
    throw VI::Numerical_error("Surface_mesher failed: CGAL ERROR: assertion violation! "
                              "Explanation: A facet is not in conflict with its refinement point!");
  };
  const VI::Cubic_rbf_model m = VI::internal::fit_cubic_rbf(oracle, VI::Fitting_options(), r, failing);
  EXPECT_GE(calls, 2u);  // the loop's check, then the final one of the function kept
  EXPECT_EQ(r.stop_reason, "mesh_check_failed");
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.encloses_volume);
  EXPECT_GT(m.size(), 0u);
  EXPECT_FALSE(m.inner_points.empty());
  EXPECT_TRUE(std::isfinite(r.max_error));
  EXPECT_LT(r.max_error, 0.01);
  std::size_t said = 0;
  for(const std::string& w : r.warnings)
    if(w.find("a mesh check failed") != std::string::npos) {
      ++said;
      EXPECT_NE(w.find("A facet is not in conflict"), std::string::npos) << w;
      EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    }
  EXPECT_EQ(said, 1u);
}

// Where a mesh lies far from the origin for its size, doubles cannot place the meshers' points at
// the tolerance (a copy of spot 1e10 away stopped with a Surface_mesher assertion), nor where it is
// tiny: refused before any work, with what to do; nearer, or larger, the same shape is accepted.
TEST(FittingBadInput, InputTooFarFromTheOriginOrTooSmallForDoubles)
{
  const Soup far = sphere(1.0, 8, Kernel::Point_3(1e12, 0, 0));
  VI::Fitting_report r;
  try {
    fit(far, VI::Fitting_options(), r);
    FAIL() << "a unit sphere 1e12 from the origin was fitted";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("translate the mesh nearer the origin"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(r.iterations.empty());
  // 1e6 away, doubles are 1.2e-10 apart against a tolerance of 3.5e-3 (the diagonal is 3.46); a
  // looser tolerance moves the bound out (1e-4 of 0.35 is 3.5e-5: doubles 1.5e-5 apart at 1e11 pass).
  EXPECT_NO_THROW(VI::internal::check_input_precision(Oracle(sphere(1.0, 8, Kernel::Point_3(1e6, 0, 0))), VI::Fitting_options()));
  EXPECT_NO_THROW(VI::internal::check_input_precision(Oracle(sphere(1.0, 8, Kernel::Point_3(1e11, 0, 0))),
                                                      VI::Fitting_options().tolerance(0.1)));
  EXPECT_THROW(VI::internal::check_input_precision(Oracle(sphere(1.0, 8, Kernel::Point_3(1e11, 0, 0))), VI::Fitting_options()),
               VI::Invalid_input_error);
  // Tiny: the meshers' predicates would underflow at the tolerance (a tetrahedron 1e-160 across
  // crashed in GMP); a sphere of radius 1e-45 (tolerance 3.5e-48) passes.
  try {
    fit(sphere(1e-60, 8), VI::Fitting_options(), r);
    FAIL() << "a sphere 1e-60 across was fitted";
  } catch(const VI::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("rescale the mesh"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(VI::internal::check_input_precision(Oracle(sphere(1e-45, 8)), VI::Fitting_options()));
}

// A real scanned mesh: spot (CC0), closed, genus 0.
TEST(FittingRealMesh, SpotConvergesAndKeepsItsTopology)
{
  const std::string path = shared_mesh("spot.obj");
  if(const std::string why = skip_reason(path, nullptr); !why.empty()) GTEST_SKIP() << why;
  const bool quick = std::getenv("VARIMP_TEST_QUICK") != nullptr;
  const Soup s = VI::read_triangle_soup<Kernel>(path);
  VI::Fitting_report r;
  const double tol = quick ? 5e-3 : 2e-3;
  const Function f = fit(s, VI::Fitting_options().tolerance(tol), r);
  EXPECT_TRUE(r.converged) << r.stop_reason << " " << r.max_error;
  const Mesh m = expect_one_closed_sphere(f);
  const Oracle truth(s);
  double worst = 0;
  for(auto v : m.vertices()) worst = std::max(worst, CGAL::to_double(truth.distance(m.point(v))) / r.diagonal);
  EXPECT_LT(worst, 1.5 * tol);
}

// What the mesh check finds and samples miss: at the default tolerance cheburashka's fit without the
// check claims convergence and meshes with extra handles (measured on the session's Zen 3 machine:
// Euler -16, 0.205% from the input; on the Zen 5 of earlier sessions Euler -2, 0.153%). With the
// check the mesh it returns has the input's genus and is within the tolerance both ways. A new check
// must keep this test passing on the mesh users get: the checked mesh is Surface_mesher's default
// mesh today; a check that meshes otherwise must mesh f here with mesh_implicit_surface() (a grid
// check at 4x the tolerance passed its own mesh while Surface_mesher's had Euler -12, measured).
// A fit's path depends on its random draws and on the CPU's SIMD width (the rounding of its sums,
// which 40 rounds later changes a selection), and where the checks keep finding handles it stops
// short: two of the seeds 0, 1, 2 must converge, and every converged fit must return what
// convergence promises (its mesh closed, of the input's genus, within the tolerance). Measured on
// Zen 3 before thin pairs: one seed of three converged (the others stopped at Euler 0); with them,
// three of three.
TEST(FittingRealMesh, CheburashkaMeshCheckKeepsTheGenus)
{
  const std::string path = shared_mesh("cheburashka.obj");
  if(const std::string why = skip_reason(path, "two or three 40-second fits"); !why.empty()) GTEST_SKIP() << why;
  const Soup s = VI::read_triangle_soup<Kernel>(path);
  const Oracle truth(s);
  const unsigned long seeds = 3;
  std::size_t converged = 0;
  for(unsigned long seed = 0; seed < seeds && converged < 2 && converged + (seeds - seed) >= 2; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    VI::Fitting_report r;
    fit(s, VI::Fitting_options().seed(seed), r);
    if(!r.converged) {
      std::cout << "[   INFO   ] seed " << seed << " stopped short: " << r.stop_reason << ", " << r.max_error
                << ", Euler " << r.topology.result_euler << "\n";
      continue;
    }
    ++converged;
    expect_zero_set_measured_when_it_counts(r, 1e-3);  // its long tail leaves them out (2026-12: 16 of 42 iterations)
    ASSERT_FALSE(r.surface_points.empty());
    Mesh m;  // the checked mesh, as `varimp fit --mesh` writes it
    std::vector<Mesh::Vertex_index> v;
    for(const auto& p : r.surface_points) v.push_back(m.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
    for(const auto& t : r.surface_triangles) m.add_face(v[t[0]], v[t[1]], v[t[2]]);
    EXPECT_TRUE(CGAL::is_closed(m));
    EXPECT_EQ(components(m), 1u);
    EXPECT_EQ(euler(m), 2) << "cheburashka has genus 0";
    double worst = 0;
    for(auto x : m.vertices()) worst = std::max(worst, CGAL::to_double(truth.distance(m.point(x))) / r.diagonal);
    EXPECT_LE(worst, 1e-3 * 1.0001);  // mesh -> input; input -> zero set is in r.max_error (converged)
  }
  EXPECT_GE(converged, 2u) << "of seeds 0, 1, 2";
}

// A fit that needs more centres than the dense solver's limit (16,000 here, whatever the machine's
// default): spot at 4e-4 of the diagonal took about 20,000 (measured), the last iterations solved
// iteratively.
TEST(FittingRealMesh, SpotBeyondTheDenseLimitConverges)
{
  const std::string path = shared_mesh("spot.obj");
  if(const std::string why = skip_reason(path, "a three-minute fit"); !why.empty()) GTEST_SKIP() << why;
  const Soup s = VI::read_triangle_soup<Kernel>(path);
  VI::Fitting_report r;
  const double tol = 4e-4;
  // The solver is under test here: without the mesh check (tested above), which at this tolerance
  // meshes 20,000 centres finely (measured: 232 s with it, 74 s without).
  const Function f = fit(s, VI::Fitting_options().tolerance(tol).mesh_check(false).dense_limit(16000), r);
  EXPECT_TRUE(r.converged) << r.stop_reason << " " << r.max_error;
  EXPECT_GT(r.centers, 16000u);
  ASSERT_FALSE(r.iterations.empty());
  EXPECT_GT(r.iterations.back().solver_iterations, 0u);
  EXPECT_LT(r.iterations.back().interpolation_residual, 1e-7);
  // The function itself, not just the report: mesh vertices sit within the tolerance of spot.
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::size_t> pick(0, s.points.size() - 1);
  for(int k = 0; k < 2000; ++k) {
    const Kernel::Point_3& p = s.points[pick(rng)];
    ASSERT_LT(std::abs(f(p)), 2 * tol * r.diagonal) << "at vertex " << p;
  }
}

// A broken mesh that stops short (teapot: 4 unwelded parts, 10 holes, self-intersections): the
// result is no worse on its mesh than any function whose mesh was checked along the way. Before this
// was enforced, the function with the lowest sample error (0.10%) was kept and its final mesh check
// found 0.90%, against 0.35% for the function checked at iteration 22 (measured). The result's
// max_error also holds the input's distance to its mesh (input_to_mesh), which the checks along the
// way count only beyond 1.25 tolerances.
TEST(FittingRealMesh, StoppedShortKeepsTheBestCheckedFunction)
{
  const std::string path = shared_mesh("teapot.obj");
  if(const std::string why = skip_reason(path, "a one-minute fit"); !why.empty()) GTEST_SKIP() << why;
  const Soup s = VI::read_triangle_soup<Kernel>(path);
  VI::Fitting_report r;
  const Function f = fit(s, VI::Fitting_options(), r);
  ASSERT_FALSE(r.converged) << "teapot was expected to stop short of 0.1%";
  std::size_t checked = 0;
  for(const VI::Fitting_iteration& it : r.iterations)
    if(it.mesh_checked) {
      ++checked;
      EXPECT_LE(r.max_error, (std::max)(it.max_error, r.input_to_mesh)) << "iteration " << it.iteration;
    }
  EXPECT_GE(checked, 1u);
  EXPECT_DOUBLE_EQ(f.tolerance(), r.max_error);
  EXPECT_EQ(f.number_of_centers(), r.centers);
  // The mesh handed out is the result's: its vertices lie on f's zero set, within the reported error
  // of the input away from its holes (where the zero set must close them).
  ASSERT_FALSE(r.surface_points.empty());
  double largest_value = 0;
  for(const auto& p : r.surface_points) largest_value = (std::max)(largest_value, std::abs(f(Kernel::Point_3(p[0], p[1], p[2]))));
  EXPECT_LT(largest_value, 1e-3 * r.diagonal);
}
