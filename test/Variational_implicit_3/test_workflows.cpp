// Copyright (c) 2026 The Variational_implicit_3 developers.
// SPDX-License-Identifier: GPL-3.0-or-later
// Into CGAL workflows: meshing with Surface_mesher and Mesh_3 (surfaces and volumes, every component
// seeded), CSG against analytic answers and against PMP corefinement, morphing.
#include "shapes.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/exceptions.h>
#include <CGAL/Variational_implicit_3/Implicit_csg.h>
#include <CGAL/Variational_implicit_3/mesh_implicit.h>
#include <CGAL/make_variational_implicit.h>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace varimp_test;
namespace VI = CGAL::Variational_implicit_3;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef Kernel::Point_3 Point;
typedef Kernel::Sphere_3 Sphere;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace {

struct Ball
{
  Point c;
  double r;
  double operator()(const Point& p) const { return std::sqrt(CGAL::squared_distance(p, c)) - r; }
};

struct Box  // axis-aligned, half sides h
{
  Point c;
  double h;
  double operator()(const Point& p) const
  {
    return (std::max)({std::abs(p.x() - c.x()) - h, std::abs(p.y() - c.y()) - h, std::abs(p.z() - c.z()) - h});
  }
};

VI::Bounded_implicit_function_3<Ball> ball(Point c, double r)
{
  return VI::make_bounded_implicit(Ball{c, r}, Sphere(c, 1.5 * r * 1.5 * r), {c});
}

VI::Bounded_implicit_function_3<Box> box(Point c, double h)
{
  return VI::make_bounded_implicit(Box{c, h}, Sphere(c, 3.1 * h * h * 1.1), {c});
}

std::size_t components(Mesh m)  // a copy: the count needs a property map
{
  auto fcc = m.add_property_map<Mesh::Face_index, std::size_t>("f:cc_test", 0).first;
  return PMP::connected_components(m, fcc);
}

// Meshed closed, outward, valid; every vertex on the zero set (bisection precision); every facet's
// centroid within the facet-distance bound (plus the chord error of a facet) of it.
template <class F>
void expect_good_surface(const F& f, const Mesh& m, double facet_distance, const std::string& what)
{
  ASSERT_GT(m.number_of_faces(), 0u) << what;
  EXPECT_TRUE(CGAL::is_closed(m)) << what;
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m)) << what;
  EXPECT_TRUE(PMP::is_outward_oriented(m)) << what;
  double worst_vertex = 0;
  for(auto v : m.vertices()) worst_vertex = (std::max)(worst_vertex, std::abs(f(m.point(v))));
  EXPECT_LT(worst_vertex, 0.15 * facet_distance + 1e-9) << what;
  double worst_centroid = 0;
  for(auto fc : m.faces()) {
    auto h = m.halfedge(fc);
    const Point c = CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
    worst_centroid = (std::max)(worst_centroid, std::abs(f(c)));
  }
  // The criterion bounds the distance of each facet's surface Delaunay ball centre; the centroid of
  // a facet is within a few times that of the surface (f is a distance function here).
  EXPECT_LT(worst_centroid, 3 * facet_distance) << what;
}

const double pi = 3.14159265358979323846;
double ball_volume(double r) { return 4.0 / 3.0 * pi * r * r * r; }
double lens_volume(double r, double d) { return pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12; }  // equal balls

VI::Surface_meshing_options fine() { return VI::Surface_meshing_options().facet_size(0.05).facet_distance(1e-3); }

} // namespace

// --------------------------------------------------------------------------------------- CSG, analytic

TEST(Csg, SpheresMatchTheAnalyticVolumes)
{
  const auto a = ball(Point(0, 0, 0), 1), b = ball(Point(1, 0, 0), 1);
  const double lens = lens_volume(1, 1);
  struct Case
  {
    const char* name;
    double volume;
  };
  Mesh m;
  VI::mesh_implicit_surface(VI::make_implicit_union(a, b), m, fine());
  expect_good_surface(VI::make_implicit_union(a, b), m, 1e-3, "union");
  EXPECT_NEAR(PMP::volume(m), 2 * ball_volume(1) - lens, 0.01 * (2 * ball_volume(1) - lens));
  EXPECT_EQ(components(m), 1u);

  const auto i = VI::make_implicit_intersection(a, b);
  VI::mesh_implicit_surface(i, m, fine());
  expect_good_surface(i, m, 1e-3, "intersection");
  EXPECT_NEAR(PMP::volume(m), lens, 0.015 * lens);

  const auto d = VI::make_implicit_difference(a, b);
  VI::mesh_implicit_surface(d, m, fine());
  expect_good_surface(d, m, 1e-3, "difference");
  EXPECT_NEAR(PMP::volume(m), ball_volume(1) - lens, 0.015 * (ball_volume(1) - lens));
  // Values: the analytic min / max.
  const Point q(0.3, 0.2, -0.1);
  EXPECT_DOUBLE_EQ(VI::make_implicit_union(a, b)(q), (std::min)(a(q), b(q)));
  EXPECT_DOUBLE_EQ(i(q), (std::max)(a(q), b(q)));
  EXPECT_DOUBLE_EQ(d(q), (std::max)(a(q), -b(q)));
}

TEST(Csg, BoxesAndSpheresComposeAndMatchTheAnalyticVolumes)
{
  // (box minus a ball at a corner) intersected with a ball that cuts six caps: composition.
  const auto cube = box(Point(0, 0, 0), 1);
  const auto corner = ball(Point(1, 1, 1), 0.5);
  const auto big = ball(Point(0, 0, 0), 1.2);
  const auto f = VI::make_implicit_intersection(VI::make_implicit_difference(cube, corner), big);
  // Ball of 1.2 minus six caps of height 0.2, minus the corner ball's part inside both (an eighth
  // of it lies in the cube, and all of that in the ball of 1.2? its nearest point to the origin is
  // at sqrt(3) - 0.5 = 1.23 > 1.2, so nothing of it is inside the big ball).
  const double cap = pi * 0.2 * 0.2 * (3 * 1.2 - 0.2) / 3;
  const double expected = ball_volume(1.2) - 6 * cap;
  Mesh m;
  VI::mesh_implicit_surface(f, m, fine());
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_NEAR(PMP::volume(m), expected, 0.01 * expected);
  EXPECT_EQ(components(m), 1u);
  // The box minus the corner ball alone.
  const auto g = VI::make_implicit_difference(cube, corner);
  VI::mesh_implicit_surface(g, m, fine());
  EXPECT_NEAR(PMP::volume(m), 8 - ball_volume(0.5) / 8, 0.01 * 8);
  EXPECT_GT(8 - PMP::volume(m), 0.5 * ball_volume(0.5) / 8);  // the notch is there
}

TEST(Csg, IntersectionInPiecesSeedsEveryPiece)
{
  // A thin slab through two balls: the intersection has two parts that neither operand's inner
  // point reaches (both balls' centres are inside it, but the slab's is not in either ball).
  const auto balls = VI::make_implicit_union(ball(Point(-2, 0, 0), 1), ball(Point(2, 0, 0), 1));
  const auto slab = VI::make_bounded_implicit([](const Point& p) { return std::abs(p.z() - 0.5) - 0.2; },
                                              Sphere(Point(0, 0, 0), 16), {Point(0, 0, 0.5)});
  const auto f = VI::make_implicit_intersection(slab, balls);
  Mesh m;
  VI::mesh_implicit_surface(f, m, VI::Surface_meshing_options().facet_size(0.1).facet_distance(2e-3));
  EXPECT_EQ(components(m), 2u);
  EXPECT_TRUE(CGAL::is_closed(m));
}

TEST(Csg, BlendIsASmoothUnion)
{
  const auto a = ball(Point(0, 0, 0), 1), b = ball(Point(1.5, 0, 0), 1);
  const auto u = VI::make_implicit_union(a, b);
  const auto s = VI::make_implicit_blend(a, b, 0.4);
  CGAL::Random rng(3);
  for(int k = 0; k < 1000; ++k) {
    const Point p(rng.get_double(-2, 3), rng.get_double(-2, 2), rng.get_double(-2, 2));
    EXPECT_LE(s(p), u(p));
    if(std::abs(a(p) - b(p)) >= 0.4) EXPECT_DOUBLE_EQ(s(p), u(p));
  }
  Mesh mu, ms;
  VI::mesh_implicit_surface(u, mu, fine());
  VI::mesh_implicit_surface(s, ms, fine());
  EXPECT_TRUE(CGAL::is_closed(ms));
  EXPECT_GT(PMP::volume(ms), PMP::volume(mu) * 1.005);  // the crease is filled
  EXPECT_THROW(VI::make_implicit_blend(a, b, 0), VI::Invalid_input_error);
}

TEST(Csg, MorphEqualsItsEndsAndMeshesBetween)
{
  const auto a = ball(Point(0, 0, 0), 1);
  const auto b = box(Point(0.5, 0, 0), 0.8);
  const auto m0 = VI::make_implicit_morph(a, b, 0), m1 = VI::make_implicit_morph(a, b, 1);
  CGAL::Random rng(4);
  for(int k = 0; k < 1000; ++k) {
    const Point p(rng.get_double(-2, 2), rng.get_double(-2, 2), rng.get_double(-2, 2));
    EXPECT_EQ(m0(p), a(p));
    EXPECT_EQ(m1(p), b(p));
  }
  const auto half = VI::make_implicit_morph(a, b, 0.5);
  const Sphere s = half.bounding_sphere();
  for(const Sphere& t : {a.bounding_sphere(), b.bounding_sphere()})  // holds both ends
    EXPECT_LE(std::sqrt(CGAL::squared_distance(s.center(), t.center())) + std::sqrt(t.squared_radius()),
              std::sqrt(s.squared_radius()) + 1e-9);
  Mesh m;
  VI::mesh_implicit_surface(half, m, fine());
  EXPECT_TRUE(CGAL::is_closed(m));
  const double v = PMP::volume(m);
  EXPECT_GT(v, (std::min)(ball_volume(1), 8 * 0.512) * 0.9);
  EXPECT_LT(v, (std::max)(ball_volume(1), 8 * 0.512) * 1.1);
}

// --------------------------------------------------------------------------------------- Surface_mesher

// The mesh is a function of f and the criteria, not of the heap: Surface_mesher orders vertices and
// cells by their handles, which (without time stamps) compare by address.
TEST(SurfaceMesher, SameFunctionSameMeshWhateverTheHeapHeld)
{
  struct Bumpy  // a ball with bumps: the refinement meets many ties and non-manifold vertices
  {
    double operator()(const Point& p) const
    {
      const double r = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
      return r - 1 - 0.15 * std::sin(7 * p.x()) * std::sin(6 * p.y()) * std::sin(5 * p.z());
    }
  };
  const auto f = VI::make_bounded_implicit(Bumpy{}, Sphere(Point(0, 0, 0), 2.5 * 2.5), {Point(0, 0, 0)});
  // Measured with address-ordered handles: 420,220 vs 430,930 bytes of OFF for these criteria.
  const VI::Surface_meshing_options o = VI::Surface_meshing_options().facet_size(0.1).facet_distance(3e-3);
  auto mesh_text = [&] {
    Mesh m;
    VI::mesh_implicit_surface(f, m, o);
    std::ostringstream os;
    os.precision(17);
    os << m;
    return os.str();
  };
  const std::string first = mesh_text();
  std::vector<std::unique_ptr<std::vector<char>>> held;  // leave the heap full of holes
  for(std::size_t i = 0; i < 20000; ++i) held.emplace_back(new std::vector<char>(16 + (i * 7919) % 2000));
  for(std::size_t i = 0; i < held.size(); i += 2) held[i].reset();
  const std::string second = mesh_text();
  EXPECT_GT(first.size(), 10000u);
  EXPECT_TRUE(first == second) << "two meshes of one function differ (" << first.size() << " vs " << second.size() << " bytes)";
}

// A zero set more detailed than its bounding sphere suggests passes the estimate of max_facets() but
// stops once the mesh outgrows it, leaving the output as it was; with room, the same mesh comes out.
TEST(SurfaceMesher, StopsOnceTheMeshOutgrowsItsBound)
{
  struct Bumpy
  {
    double operator()(const Point& p) const
    {
      const double r = std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
      return r - 1 - 0.15 * std::sin(7 * p.x()) * std::sin(6 * p.y()) * std::sin(5 * p.z());
    }
  };
  const auto f = VI::make_bounded_implicit(Bumpy{}, Sphere(Point(0, 0, 0), 1.3 * 1.3), {Point(0, 0, 0)});
  const VI::Surface_meshing_options o = VI::Surface_meshing_options().facet_size(0.1).facet_distance(1e-3);
  Mesh full;
  VI::mesh_implicit_surface(f, full, o);
  const double facets = double(full.number_of_faces());
  // The estimate for a sphere of radius 1.3 at facet size 0.1: about 5,300 facets.
  ASSERT_GT(facets, 2 * 6000.0);

  Mesh kept = full;
  try {
    VI::mesh_implicit_surface(f, kept, VI::Surface_meshing_options(o).max_facets(facets / 2));
    ADD_FAILURE() << "a mesh of " << facets << " facets was made under a bound of half as many";
  } catch(const VI::Resource_error& e) {
    EXPECT_NE(std::string(e.what()).find("grew beyond"), std::string::npos) << e.what();
  }
  EXPECT_EQ(kept.number_of_faces(), full.number_of_faces());
  Mesh again;
  VI::mesh_implicit_surface(f, again, VI::Surface_meshing_options(o).max_facets(2 * facets));
  EXPECT_EQ(again.number_of_faces(), full.number_of_faces());
}

// An assertion of Surface_mesher's (here raised by the function itself, midway) comes out as the
// package's Numerical_error on one line, the output untouched.
TEST(SurfaceMesher, ItsAssertionsBecomeANumericalError)
{
  std::size_t calls = 0, limit = std::size_t(-1);
  auto failing = [&calls, &limit](const Point& p) {
    if(++calls > limit)
      throw CGAL::Assertion_exception("Surface_mesher", "false", "test", 1, "raised by the test\nsecond line");
    return std::sqrt(CGAL::squared_distance(p, Point(0, 0, 0))) - 1;
  };
  const auto f = VI::make_bounded_implicit(failing, Sphere(Point(0, 0, 0), 1.5 * 1.5), {Point(0, 0, 0)});
  Mesh kept;
  calls = 0;
  VI::mesh_implicit_surface(f, kept, fine());
  const std::size_t faces = kept.number_of_faces();
  ASSERT_GT(calls, 1000u);
  limit = calls / 2;  // past the seeding, inside the refinement
  calls = 0;
  try {
    VI::mesh_implicit_surface(f, kept, fine());
    ADD_FAILURE() << "the meshing went through " << calls << " calls";
  } catch(const VI::Numerical_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("Surface_mesher failed"), std::string::npos) << what;
    EXPECT_NE(what.find("raised by the test"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
  EXPECT_EQ(kept.number_of_faces(), faces);
}

// The zero set inside the given sphere only, closed by the sphere where f < 0 on it, with both
// meshers: Implicit_surface_3's own sphere is centred on a seed and reaches beyond the given one, and
// a zero set cut by it has a boundary that the manifold refinement never finishes (a fitted bowl's
// mesh check ran 927 s); Labeled_mesh_domain_3 labels points beyond its sphere by f, so that the
// domain had no bound (22 GB and no end).
namespace {
struct Cylinder  // infinite, radius 0.5 around the z axis: it leaves every sphere
{
  double operator()(const Point& p) const { return std::sqrt(p.x() * p.x() + p.y() * p.y()) - 0.5; }
};

void expect_ball_inside_cylinder(const Mesh& m, const std::string& what)
{
  ASSERT_GT(m.number_of_faces(), 1000u) << what;
  EXPECT_TRUE(CGAL::is_closed(m)) << what;
  EXPECT_EQ(components(m), 1u) << what;
  double farthest = 0;
  for(auto v : m.vertices()) farthest = (std::max)(farthest, std::sqrt(CGAL::squared_distance(m.point(v), Point(0, 0, 0))));
  EXPECT_LT(farthest, 1 + 1e-3) << what;
  const double expected = 4.0 / 3.0 * pi * (1 - std::pow(1 - 0.25, 1.5));  // the ball's part inside the cylinder
  EXPECT_NEAR(PMP::volume(m), expected, 0.01 * expected) << what;
}
} // namespace

TEST(SurfaceMesher, MeshesInsideItsSphereOnly)
{
  // The seed off the centre: Implicit_surface_3's sphere is then 1.6 around it.
  const auto f = VI::make_bounded_implicit(Cylinder{}, Sphere(Point(0, 0, 0), 1), {Point(0, 0, 0.6)});
  Mesh m;
  VI::mesh_implicit_surface(f, m, VI::Surface_meshing_options().facet_size(0.1).facet_distance(2e-3));
  expect_ball_inside_cylinder(m, "Surface_mesher");
}

// --------------------------------------------------------------------------------------- Mesh_3

TEST(Mesh3, NestedComponentsComeOutWholeWithBothMeshers)
{
  // A hollow ball (cavity of radius 1.5 in a ball of 2) with a small ball floating in the cavity,
  // and a separate ball far away: four closed sheets, three solids.
  const auto shell = VI::make_implicit_difference(ball(Point(0, 0, 0), 2), ball(Point(0, 0, 0), 1.5));
  const auto inner = ball(Point(0.3, 0, 0), 0.5);
  const auto far = ball(Point(4, 0, 0), 0.6);
  const auto f = VI::make_implicit_union(VI::make_implicit_union(shell, inner), far);
  const VI::Surface_meshing_options o = VI::Surface_meshing_options().facet_size(0.12).facet_distance(3e-3);
  Mesh s, t;
  VI::mesh_implicit_surface(f, s, o);
  VI::mesh_implicit_surface_with_mesh_3(f, t, o);
  for(const Mesh* m : {&s, &t}) {
    const std::string what = m == &s ? "Surface_mesher" : "Mesh_3";
    expect_good_surface(f, *m, 3e-3, what);
    EXPECT_EQ(components(*m), 4u) << what;
    const double expected = ball_volume(2) - ball_volume(1.5) + ball_volume(0.5) + ball_volume(0.6);
    EXPECT_NEAR(PMP::volume(*m), expected, 0.02 * expected) << what;
  }
}

TEST(Mesh3, MeshesInsideItsSphereOnly)
{
  const auto f = VI::make_bounded_implicit(Cylinder{}, Sphere(Point(0, 0, 0), 1), {Point(0, 0, 0.6)});
  Mesh m;
  VI::mesh_implicit_surface_with_mesh_3(f, m, VI::Surface_meshing_options().facet_size(0.1).facet_distance(2e-3));
  expect_ball_inside_cylinder(m, "Mesh_3");
}

TEST(Mesh3, VolumeMeshHasTetrahedraInside)
{
  const auto f = VI::make_implicit_union(ball(Point(0, 0, 0), 1), ball(Point(3, 0, 0), 0.5));
  const VI::Implicit_c3t3 c3t3 =
      VI::make_implicit_mesh_3(f, VI::Surface_meshing_options().facet_size(0.15).facet_distance(5e-3).cell_size(0.2));
  ASSERT_GT(c3t3.number_of_cells_in_complex(), 200u);
  double volume = 0;
  std::size_t bad_vertices = 0, bad_centroids = 0;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    Point p[4];
    for(int k = 0; k < 4; ++k) {
      const auto& w = c3t3.triangulation().point(c, k);
      p[k] = Point(w.x(), w.y(), w.z());
      if(f(p[k]) > 5e-3 * 0.05) ++bad_vertices;
    }
    if(!(f(CGAL::centroid(p[0], p[1], p[2], p[3])) < 0)) ++bad_centroids;
    volume += std::abs(CGAL::volume(p[0], p[1], p[2], p[3]));
  }
  EXPECT_EQ(bad_vertices, 0u);
  EXPECT_EQ(bad_centroids, 0u);
  const double expected = ball_volume(1) + ball_volume(0.5);
  EXPECT_NEAR(volume, expected, 0.05 * expected);  // both balls filled
  Mesh boundary;
  VI::boundary_of_mesh_3(c3t3, boundary);
  EXPECT_EQ(components(boundary), 2u);
  EXPECT_TRUE(CGAL::is_closed(boundary));
  // Reproducible: the same criteria give the same mesh.
  const VI::Implicit_c3t3 again =
      VI::make_implicit_mesh_3(f, VI::Surface_meshing_options().facet_size(0.15).facet_distance(5e-3).cell_size(0.2));
  EXPECT_EQ(again.number_of_cells_in_complex(), c3t3.number_of_cells_in_complex());
}

TEST(Mesh3, BadInputIsRefusedQuickly)
{
  const auto f = ball(Point(0, 0, 0), 1);
  Mesh m;
  // Criteria that would never finish.
  EXPECT_THROW(VI::mesh_implicit_surface_with_mesh_3(f, m, VI::Surface_meshing_options().facet_size(1e-6).facet_distance(1e-8)),
               VI::Invalid_input_error);
  EXPECT_THROW(VI::make_implicit_mesh_3(f, VI::Surface_meshing_options().cell_size(1e-4)), VI::Invalid_input_error);
  EXPECT_THROW(VI::make_implicit_mesh_3(f, VI::Surface_meshing_options().cell_radius_edge_ratio(1)), VI::Invalid_input_error);
  EXPECT_THROW(VI::mesh_implicit_surface(f, m, VI::Surface_meshing_options().angle(40)), VI::Invalid_input_error);
  // An empty zero set (positive everywhere): nothing inside to seed.
  const auto empty = VI::make_bounded_implicit([](const Point&) { return 1.0; }, Sphere(Point(0, 0, 0), 1));
  EXPECT_TRUE(empty.inner_points().empty());
  EXPECT_THROW(VI::mesh_implicit_surface(empty, m), VI::Invalid_input_error);
  EXPECT_THROW(VI::mesh_implicit_surface_with_mesh_3(empty, m), VI::Invalid_input_error);
  // A bounding sphere whose centre is outside the shape: still meshed (seeded from inner points).
  const auto offset = VI::make_bounded_implicit(Ball{Point(0, 0, 0), 1}, Sphere(Point(1.2, 0, 0), 2.5 * 2.5), {});
  ASSERT_FALSE(offset.inner_points().empty());
  VI::mesh_implicit_surface(offset, m, fine());
  EXPECT_NEAR(PMP::volume(m), ball_volume(1), 0.01 * ball_volume(1));
  VI::mesh_implicit_surface_with_mesh_3(offset, m, fine());
  EXPECT_NEAR(PMP::volume(m), ball_volume(1), 0.01 * ball_volume(1));
}

// --------------------------------------------------------------------------------------- fitted shapes

TEST(FittedCsg, UnionOfTwoConvertedMeshesMatchesCorefinement)
{
  const Soup sa = sphere(1.0, 32), sb = torus(1.0, 0.3, 48, 16, Kernel::Vector_3(0.9, 0, 0));
  const double tol = 4e-3;
  VI::Fitting_report ra, rb;
  const auto fa = CGAL::make_variational_implicit(VI::Mesh_oracle_3<Soup, Kernel>(sa), VI::Fitting_options().tolerance(tol), &ra);
  const auto fb = CGAL::make_variational_implicit(VI::Mesh_oracle_3<Soup, Kernel>(sb), VI::Fitting_options().tolerance(tol), &rb);
  ASSERT_TRUE(ra.converged && rb.converged);
  Mesh ma, mb, expected;
  ASSERT_TRUE(VI::to_polygon_mesh(sa, ma));
  ASSERT_TRUE(VI::to_polygon_mesh(sb, mb));
  ASSERT_TRUE(PMP::corefine_and_compute_union(ma, mb, expected));
  Mesh got;
  const double facet_distance = 1e-3;
  VI::mesh_implicit_surface(VI::make_implicit_union(fa, fb), got,
                            VI::Surface_meshing_options().facet_size(0.04).facet_distance(facet_distance));
  EXPECT_TRUE(CGAL::is_closed(got));
  EXPECT_EQ(components(got), 1u);
  const CGAL::Bbox_3 bb = PMP::bbox(expected);
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  // Each operand is within the tolerance of its (diagonal-relative) input; min() keeps that, and the
  // mesher adds its facet distance and chord error (facet size 0.04 on curvature ~1/0.3).
  const double bound = tol * 3.5 /* the larger operand's diagonal */ + 0.04 * 0.04 / 0.3 + facet_distance;
  const double h1 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(got, expected, CGAL::parameters::number_of_points_per_area_unit(2000));
  const double h2 = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(expected, got, CGAL::parameters::number_of_points_per_area_unit(2000));
  EXPECT_LT(h1, bound) << "diag " << diag;
  EXPECT_LT(h2, bound) << "diag " << diag;
  EXPECT_NEAR(PMP::volume(got), PMP::volume(expected), 0.02 * PMP::volume(expected));
}
